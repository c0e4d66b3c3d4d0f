// The camera: thesis chapter 3 section E, l. 3748-4034 (R-K1-R-K4) and fig 2.1 (R-D1-R-D3); see
// camera.h and docs/scenes.md, "The camera". The instructions are decoded from the table in core
// and checked; only names, handles and row numbers are kept on the host: E0 and Ef are read from
// the table's rows each time, the lens window is in the work array *CAMR, the curves and masks
// are arrays in core.
#include "animsys/scene/camera.h"

#include "animsys/core/routines.h"
#include "animsys/core/work_array.h"
#include "animsys/scene/mask.h"
#include "animsys/scene/placement.h"
#include "animsys/scene/scene_cost.h"
#include "animsys/scene/table_columns.h"
#include "emulator/core/error.h"

#include <algorithm>

namespace anim::scene {

namespace {

using emu::Operand;
namespace gfx = emu::graphics;

// The apertures' width and height (docs/plotter-835.md): the 835's masks, in inches of film.
struct Aperture {
    double width, height;
};
Aperture aperture(Lens lens) {
    switch (lens) {
    case Lens::mm16:
        return {0.404, 0.295};
    case Lens::mm35:
        return {0.864, 0.630};
    case Lens::tv:
        break;
    }
    return {4.0, 3.0};
}

struct Instruction {
    CameraInstruction c;
    int row = 0;
    std::optional<ArrayHandle> tcc, rcc, scc, mask;
};

std::string frames_text(int f0, int ff) {
    return f0 == ff ? "FRAME " + std::to_string(f0)
                    : "FRAMES " + std::to_string(f0) + "-" + std::to_string(ff);
}

} // namespace

std::string_view lens_name(Lens lens) {
    switch (lens) {
    case Lens::mm16:
        return "16mm";
    case Lens::mm35:
        return "35mm";
    case Lens::tv:
        break;
    }
    return "TV";
}

std::optional<Lens> lens_from_name(std::string_view name) {
    for (const Lens l : {Lens::mm16, Lens::mm35, Lens::tv}) {
        if (lens_name(l) == name) {
            return l;
        }
    }
    return std::nullopt;
}

LensWindow lens_window(ArrayArea& area, Lens lens) {
    const Entry called(area, Group::scene);
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    const Aperture a = aperture(lens);
    const Real4 six = Real4::from_bits(0x4160'0000);
    // HH = 6 * H / W: LE, ME, DE, STE (the apertures the compiler's rounded constants).
    const Real4 hh = fpu.store(
        fpu.divide(fpu.multiply(fpu.load(six), Real4::constant(a.height), Operand::storage),
                   Real4::constant(a.width), Operand::storage));
    return {fpu.store(fpu.load(six)), hh};
}

gfx::Viewport lens_viewport(const LensWindow& lens) {
    const gfx::Rect r{.left = -lens.half_width.to_double(),
                      .bottom = -lens.half_height.to_double(),
                      .right = lens.half_width.to_double(),
                      .top = lens.half_height.to_double()};
    return {.window = r, .screen = r};
}

Affine view_map(ArrayArea& area, const CameraWindow& w) {
    const Entry called(area, Group::scene);
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    const geometry::SinCos sc = math.sin_cos_degrees(w.dtheta);
    // A = COS / S, B = SIN / S (LE, DE, STE each), C = -B (LCER, STE).
    const Real4 a = fpu.store(fpu.divide(fpu.load(sc.cos), w.scale, Operand::storage));
    const Real4 b = fpu.store(fpu.divide(fpu.load(sc.sin), w.scale, Operand::storage));
    const Real4 c = fpu.store(fpu.negate(b));
    return {.a = a,
            .b = b,
            .c = c,
            .d = a,
            .u = w.dx,
            .v = w.dy,
            .e = geometry::short_zero,
            .f = geometry::short_zero};
}

CameraView free_view(ArrayArea& area, const CameraWindow& window) {
    CameraView v;
    v.kind = ViewKind::free;
    v.window = window;
    v.map = view_map(area, window);
    return v;
}

struct CameraFrames::State {
    State(ArrayArea& a, Libraries& l, ArrayHandle t, SceneFrames& s)
        : area(a), libraries(l), table(t), scene(s) {}
    ~State() {
        work.reset();
        free_owned(area, owned);
    }
    State(const State&) = delete;
    State& operator=(const State&) = delete;

    ArrayArea& area;
    Libraries& libraries;
    ArrayHandle table;
    SceneFrames& scene;
    std::vector<Instruction> list;
    std::vector<CameraGap> gaps;
    std::vector<ArrayHandle> owned;
    std::optional<WorkArray> work; // *CAMR: HW, HH of the lens

    std::string at(const Instruction& i, int row, const Column& c) const {
        return "SCENE " + scene.scene() + ", CAMERA INSTRUCTION " + i.c.name + " (ROW " +
               std::to_string(row) + ", COLUMN " + std::to_string(c.number) + ", " + c.name + "): ";
    }
    void check(Instruction& i);
    ArrayHandle mask(const Instruction& i, const PicName& name);
    Real4 row_e(const Instruction& i, std::uint32_t offset) const {
        const CameraTable t(area, table);
        return Real4::from_bits(area.storage().load_u32(t.row_address(i.row) + offset));
    }
    CameraWindow window(const Instruction& i, int f);
};

// A mask in core (a UPIC of that name), or read from UPIC.LIB.
ArrayHandle CameraFrames::State::mask(const Instruction& i, const PicName& name) {
    const std::string where = at(i, i.row + 1, mask_column);
    const std::string text = name.b.empty() ? name.a : name.a + "." + name.b;
    std::uint64_t walked = 0;
    std::uint64_t candidates = 0;
    for (const BlockInfo& b : area.blocks()) {
        ++walked;
        if (b.kind != ArrayKind::upic) {
            continue;
        }
        ++candidates;
        if (b.name == text) {
            area.supervisor().charge(geometry::lookup_profile(walked, candidates));
            return *area.handle_at(b.origin + block_header_bytes);
        }
    }
    area.supervisor().charge(geometry::lookup_profile(walked, candidates));
    if (!libraries.find(IndexId::upic, name.a, name.b)) {
        throw emu::InputError(where + "MASK " + text + " IS NOT IN CORE NOR IN THE LIBRARY");
    }
    try {
        const Bytes bytes = libraries.fetch(IndexId::upic, name.a, name.b);
        const ArrayHandle h = UpicArray::load(area, name.a, name.b, bytes).handle();
        owned.push_back(h);
        return h;
    } catch (const std::exception& e) {
        throw emu::InputError(where + e.what());
    }
}

void CameraFrames::State::check(Instruction& i) {
    emu::Supervisor& supervisor = area.supervisor();
    supervisor.charge(activity_test_profile());
    if (!i.c.tracked.empty()) {
        if (scene.activity_row(i.c.tracked) == 0) {
            throw emu::InputError(at(i, i.row, tracked_column) + "ACTIVITY " + i.c.tracked +
                                  " IS NOT IN THE SCENE'S ACTIVITY TABLE");
        }
    }
    if (!i.c.cont) {
        return;
    }
    const Continuation& c = *i.c.cont;
    const int cont = i.row + 1;
    // L, LTR, BC for each of columns 6-12.
    supervisor.charge(
        std::vector<emu::OpCount>{{emu::Op::L, 5}, {emu::Op::LTR, 5}, {emu::Op::BC_not_taken, 5}});
    if (c.tie_down_x != 0.0 || c.tie_down_y != 0.0) {
        throw emu::InputError(at(i, cont, td_column) +
                              "A CAMERA'S WINDOW HAS NO TIE-DOWN POINT (IT KEEPS AN ACTIVITY ON "
                              "ITS TCC)");
    }
    if (!c.acc.empty()) {
        throw emu::InputError(at(i, cont, acc_column) + "ACC " + c.acc +
                              " STEERS A TIE-DOWN POINT; A CAMERA'S WINDOW HAS NONE");
    }
    auto points = [&](const Column& col, const std::string& name, int n) {
        supervisor.charge(std::vector<emu::OpCount>{
            {emu::Op::LH, 1}, {emu::Op::CH, 1}, {emu::Op::BC_not_taken, 1}});
        if (n < 2) {
            throw emu::InputError(at(i, cont, col) + col.name + " " + name + " HAS " +
                                  std::to_string(std::max(n, 0)) + (n == 1 ? " POINT" : " POINTS") +
                                  "; A CONTROL CURVE NEEDS 2 OR MORE");
        }
    };
    if (!c.tcc.empty()) {
        i.tcc = scene_curve(area, libraries, c.tcc, ArrayKind::tcc, at(i, cont, tcc_column), owned);
        points(tcc_column, c.tcc, ControlPathCurve(area, *i.tcc).point_count());
    }
    if (!c.rcc.empty()) {
        i.rcc = scene_curve(area, libraries, c.rcc, ArrayKind::rcc, at(i, cont, rcc_column), owned);
        points(rcc_column, c.rcc, RotationScaleCurve(area, *i.rcc).rows_used() + 1);
    }
    if (!c.scc.empty()) {
        i.scc = scene_curve(area, libraries, c.scc, ArrayKind::scc, at(i, cont, scc_column), owned);
        points(scc_column, c.scc, RotationScaleCurve(area, *i.scc).rows_used() + 1);
    }
    if (!c.mask.a.empty() || !c.mask.b.empty()) {
        i.mask = mask(i, c.mask);
        check_mask(area, *i.mask, at(i, cont, mask_column));
    }
}

CameraWindow CameraFrames::State::window(const Instruction& i, int f) {
    geometry::ShortMath math(area.supervisor());
    emu::Fpu& fpu = math.fpu();
    if (!i.c.tracked.empty()) {
        // R-K1, column 2: the activity's Ei at this frame, computed now (the last-minute
        // update), its range held at its ends; the window its centre, its turn, and S times the
        // factor by which the rest window holds E exactly in its tighter dimension,
        // K = MAX((XMAX - XMIN) / (2 HW), (YMAX - YMIN) / (2 HH)).
        const auto [f0, ff] = scene.frames(i.c.tracked);
        area.supervisor().charge(std::vector<emu::OpCount>{
            {emu::Op::LH, 2}, {emu::Op::CH, 2}, {emu::Op::BC_not_taken, 2}});
        const Placement p = scene.placement(i.c.tracked, std::clamp(f, f0, ff));
        const Rectangle e = scene.envelope(i.c.tracked);
        const UpicArray::PointE c = p.map.apply(fpu, {p.pivot.x, p.pivot.y});
        const Real4 theta =
            p.tied ? fpu.store(fpu.add(fpu.load(p.dtheta), p.phi, Operand::storage)) : p.dtheta;
        const Real4 hw2 = fpu.store(fpu.add(fpu.load(work->get_e(0)), work->get_e(0)));
        const Real4 hh2 = fpu.store(fpu.add(fpu.load(work->get_e(4)), work->get_e(4)));
        const Real4 kx = fpu.store(fpu.divide(
            fpu.subtract(fpu.load(e.xmax), e.xmin, Operand::storage), hw2, Operand::storage));
        const Real4 ky = fpu.store(fpu.divide(
            fpu.subtract(fpu.load(e.ymax), e.ymin, Operand::storage), hh2, Operand::storage));
        const bool wider = fpu.compare(fpu.load(kx), ky, Operand::storage) != emu::HfpCompare::low;
        area.supervisor().charge(wider ? emu::Op::BC_taken : emu::Op::BC_not_taken);
        const Real4 s =
            fpu.store(fpu.multiply(fpu.load(p.scale), wider ? kx : ky, Operand::storage));
        return {c.x, c.y, theta, s};
    }
    // An empty activity (R-K1): E the rest window, its centre the origin; linear from E0 to Ef
    // or by the continuation row's curves, as an activity's (placement.h).
    std::optional<ControlPathCurve> tcc;
    std::optional<RotationScaleCurve> rcc, scc;
    ActivityPlan plan;
    for (std::uint32_t j = 0; j < 4; ++j) {
        plan.e0[j] = row_e(i, 16 + 4 * j);
        plan.ef[j] = row_e(i, 32 + 4 * j);
    }
    plan.centre = {geometry::short_zero, geometry::short_zero};
    if (i.tcc) {
        tcc.emplace(area, *i.tcc);
        plan.tcc = &*tcc;
    }
    if (i.rcc) {
        rcc.emplace(area, *i.rcc);
        plan.rcc = &*rcc;
    }
    if (i.scc) {
        scc.emplace(area, *i.scc);
        plan.scc = &*scc;
    }
    const Placement p = place(area, plan, f - i.c.f0, i.c.ff - i.c.f0 + 1);
    return {p.dx, p.dy, p.dtheta, p.scale};
}

CameraFrames::CameraFrames(ArrayArea& area, Libraries& libraries, const CameraTable& table,
                           SceneFrames& scene, Lens lens)
    : m_state(std::make_unique<State>(area, libraries, table.handle(), scene)) {
    const Entry called(area, Group::scene);
    State& s = *m_state;
    std::vector<CameraInstruction> list;
    try {
        list = table.instructions();
    } catch (const emu::InputError& e) {
        throw emu::InputError("SCENE " + scene.scene() + ": " + e.what());
    }
    // The rows as the table lays them out (docs/layouts.md section 8): two vacant rows before an
    // instruction whose range does not follow the last one's.
    int row = 1;
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (k > 0 && list[k].f0 != list[k - 1].ff + 1) {
            s.gaps.push_back(
                {list[k - 1].ff + 1, list[k].f0 - 1, row, list[k - 1].name, list[k].name});
            row += 2;
        }
        Instruction i;
        i.c = list[k];
        i.row = row;
        row += list[k].cont ? 2 : 1;
        s.list.push_back(std::move(i));
    }
    s.work.emplace(area, "*CAMR", 8);
    const LensWindow w = lens_window(area, lens);
    s.work->put_e(0, w.half_width);
    s.work->put_e(4, w.half_height);
    for (Instruction& i : s.list) {
        s.check(i);
    }
}

CameraFrames::~CameraFrames() = default;

const std::vector<CameraGap>& CameraFrames::gaps() const {
    return m_state->gaps;
}

std::string CameraFrames::gap_warning() const {
    const State& s = *m_state;
    if (s.gaps.empty()) {
        return "";
    }
    std::string text = "SCENE " + s.scene.scene() + ": THE CAMERA TABLE HAS " +
                       std::to_string(s.gaps.size()) + (s.gaps.size() == 1 ? " GAP: " : " GAPS: ");
    for (std::size_t k = 0; k < s.gaps.size(); ++k) {
        const CameraGap& g = s.gaps[k];
        text += (k > 0 ? "; " : "") + frames_text(g.f0, g.ff) + " (VACANT ROWS " +
                std::to_string(g.row) + "-" + std::to_string(g.row + 1) + ", BETWEEN " + g.before +
                " AND " + g.after + ")";
    }
    return text + ". GOING ON FILLS THEM BY LINEAR INTERPOLATION";
}

CameraWindow CameraFrames::window(std::string_view instruction, int f) {
    State& s = *m_state;
    const Entry called(s.area, Group::scene);
    for (const Instruction& i : s.list) {
        if (i.c.name == instruction) {
            if (f < i.c.f0 || f > i.c.ff) {
                throw ArrayError("SCENE " + s.scene.scene() + ", CAMERA INSTRUCTION " + i.c.name +
                                 ": FRAME " + std::to_string(f) + " IS NOT IN ITS " +
                                 frames_text(i.c.f0, i.c.ff));
            }
            return s.window(i, f);
        }
    }
    throw ArrayError("SCENE " + s.scene.scene() + " HAS NO CAMERA INSTRUCTION " +
                     std::string(instruction));
}

CameraView CameraFrames::view(int f, bool fill_gaps) {
    State& s = *m_state;
    const Entry called(s.area, Group::scene);
    emu::Supervisor& supervisor = s.area.supervisor();
    CameraView v;
    v.frame = f;
    if (s.list.empty()) {
        // No instruction at all: the camera at rest over the central area (R-D3).
        v.window = CameraWindow{geometry::short_zero, geometry::short_zero, geometry::short_zero,
                                geometry::short_one};
        v.map = view_map(s.area, *v.window);
        return v;
    }
    const Instruction* before = nullptr;
    const Instruction* after = nullptr;
    for (const Instruction& i : s.list) {
        // Ordered by frame range (l. 4030): F0 and FF against the frame, LH, CH, BC twice.
        supervisor.charge(activity_test_profile());
        if (f >= i.c.f0 && f <= i.c.ff) {
            v.kind = i.c.tracked.empty() ? ViewKind::instruction : ViewKind::tracked;
            v.instruction = i.c.name;
            v.row = i.row;
            v.mask = i.mask;
            v.window = s.window(i, f);
            v.map = view_map(s.area, *v.window);
            return v;
        }
        if (i.c.ff < f) {
            before = &i;
        } else if (after == nullptr) {
            after = &i;
            break;
        }
    }
    // R-K3: no instruction holds the frame.
    v.kind = ViewKind::gap;
    const std::string scene = "SCENE " + s.scene.scene() + ": ";
    if (before != nullptr && after != nullptr) {
        v.instruction = before->c.name;
        v.row = before->row + (before->c.cont ? 2 : 1);
        v.warning = scene + frames_text(before->c.ff + 1, after->c.f0 - 1) +
                    " HAVE NO CAMERA INSTRUCTION (VACANT ROWS " + std::to_string(v.row) + "-" +
                    std::to_string(v.row + 1) + ", BETWEEN " + before->c.name + " AND " +
                    after->c.name + ")";
    } else if (after != nullptr) {
        v.warning = scene + "FRAME " + std::to_string(f) +
                    " IS BEFORE THE FIRST CAMERA INSTRUCTION " + after->c.name + " (" +
                    frames_text(after->c.f0, after->c.ff) + ")";
    } else {
        v.instruction = before->c.name;
        v.warning = scene + "FRAME " + std::to_string(f) +
                    " IS AFTER THE LAST CAMERA INSTRUCTION " + before->c.name + " (" +
                    frames_text(before->c.f0, before->c.ff) + ")";
    }
    if (!fill_gaps) {
        return v;
    }
    if (before == nullptr || after == nullptr) {
        // Before the first or after the last: the nearest instruction's window held.
        v.window =
            before != nullptr ? s.window(*before, before->c.ff) : s.window(*after, after->c.f0);
    } else {
        // "linear interpolation activities will be generated to fill in from Ef(CIi) to
        // E0(CIi+1)": the windows the two give at their frames next to the gap, T = (F - FFi) /
        // (F0i+1 - FFi), each of DX, DY, DTHETA, S = Ai + T (Bi+1 - Ai).
        const CameraWindow a = s.window(*before, before->c.ff);
        const CameraWindow b = s.window(*after, after->c.f0);
        geometry::ShortMath math(supervisor);
        emu::Fpu& fpu = math.fpu();
        const Real4 t = fpu.store(
            fpu.divide(fpu.float_of(f - before->c.ff), fpu.float_of(after->c.f0 - before->c.ff)));
        auto lerp = [&](Real4 x, Real4 y) {
            return fpu.store(fpu.add(
                fpu.multiply(fpu.subtract(fpu.load(y), x, Operand::storage), t, Operand::storage),
                x, Operand::storage));
        };
        v.window = CameraWindow{lerp(a.dx, b.dx), lerp(a.dy, b.dy), lerp(a.dtheta, b.dtheta),
                                lerp(a.scale, b.scale)};
    }
    v.map = view_map(s.area, *v.window);
    return v;
}

Picture view_pictures(ArrayArea& area, std::vector<PlacedPicture>& placed, const CameraView& view,
                      const LensWindow& lens, const std::string& name) {
    const Entry called(area, Group::scene);
    if (!view.window) {
        throw ArrayError("SCENE FRAME " + std::to_string(view.frame) +
                         " HAS NO CAMERA: " + view.warning);
    }
    // Back to front: the highest cel first (a stable sort of the table's order by CEL, LH, CH,
    // BC a comparison).
    std::vector<std::size_t> order(placed.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        order[k] = k;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return placed[x].cel > placed[y].cel; });
    area.supervisor().charge(std::vector<emu::OpCount>{{emu::Op::LH, 2 * order.size()},
                                                       {emu::Op::CH, order.size()},
                                                       {emu::Op::BC_not_taken, order.size()}});
    std::optional<MaskOutline> mask;
    if (view.mask) {
        mask = read_mask(area, *view.mask);
    }
    Picture out;
    out.name = name;
    out.options = PictureOptions{.skeleton = false,
                                 .flesh = true,
                                 .hinge_markers = false,
                                 .title = "",
                                 .viewport = lens_viewport(lens)};
    for (const std::size_t k : order) {
        for (const PicturePart& part : placed[k].picture.parts) {
            UpicArray upic(area, part.handle);
            upic_ops::transform(upic, view.map);
            if (mask) {
                (void)clip_upic(area, *mask, part.handle);
            }
            out.upics.push_back(part.handle);
        }
    }
    return out;
}

} // namespace anim::scene
