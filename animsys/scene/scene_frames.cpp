// The activity interpreter: thesis chapter 3 section D, l. 3340-3714 (R-T1-R-T3, R-C1-R-C3);
// see scene_frames.h and docs/scenes.md. The
// activities are decoded from the table in core, every one checked, the envelopes computed;
// only names, handles and row numbers are kept on the host: E, the pivots and the tie-down
// points are in the work array *SCEN, E0 and Ef are read from the table's rows in core, the
// curves are arrays in core.
#include "animsys/scene/scene_frames.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/work_array.h"
#include "animsys/picture/geometry_cost.h"
#include "animsys/scene/scene_cost.h"
#include "animsys/scene/table_columns.h"
#include "emulator/core/error.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <tuple>

namespace anim::scene {

namespace {

using emu::Operand;

// The work array *SCEN: E of each sequence (XMIN, YMIN, XMAX, YMAX), then for each activity its
// pivot (CX, CY) and its tie-down point at rest (TDX, TDY); E each.
constexpr std::uint32_t slot_bytes = 16;

struct Used {
    std::string name;
    std::unique_ptr<SequenceFrames> frames;
    std::uint32_t slot = 0;
};

struct Act {
    Activity a;
    int row = 0; // the main row; the continuation row is row + 1
    std::size_t sequence = 0;
    std::optional<ArrayHandle> tcc, rcc, scc, acc;
    bool tied = false;
    std::uint32_t slot = 0;
};

std::string number(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

std::uint8_t cc_kind(ArrayKind kind) {
    switch (kind) {
    case ArrayKind::tcc:
        return 0x01;
    case ArrayKind::acc:
        return 0x02;
    case ArrayKind::rcc:
        return 0x03;
    default:
        return 0x04;
    }
}

const char* cc_word(std::uint8_t kind) {
    static constexpr std::array<const char*, 5> words{"?", "TCC", "ACC", "RCC", "SCC"};
    return kind <= 4 ? words[kind] : "?";
}

} // namespace

struct SceneFrames::State {
    State(ArrayArea& a, Libraries& l, ArrayHandle t) : area(a), libraries(l), table(t) {}
    ~State() {
        work.reset();
        sequences.clear();
        free_owned(area, owned);
    }
    State(const State&) = delete;
    State& operator=(const State&) = delete;

    ArrayArea& area;
    Libraries& libraries;
    ArrayHandle table;
    std::string scene;
    std::vector<Used> sequences;
    std::vector<Act> acts;
    std::vector<ArrayHandle> owned; // curves read from the library for this scene
    std::optional<WorkArray> work;

    std::string at(const Act& a, int row, const Column& c) const {
        return "SCENE " + scene + ", ACTIVITY " + a.a.name + " (ROW " + std::to_string(row) +
               ", COLUMN " + std::to_string(c.number) + ", " + c.name + "): ";
    }
    const Act& act(std::string_view name) const {
        for (const Act& a : acts) {
            if (a.a.name == name) {
                return a;
            }
        }
        throw ArrayError("SCENE " + scene + " HAS NO ACTIVITY " + std::string(name));
    }
    std::size_t sequence(const Act& a);
    ArrayHandle curve(const Act& a, const std::string& name, ArrayKind kind, const Column& c);
    void check_curves(Act& a);
    void envelopes();
    Rectangle rectangle(std::uint32_t slot) const {
        return {work->get_e(slot), work->get_e(slot + 4), work->get_e(slot + 8),
                work->get_e(slot + 12)};
    }
    ShortEnvelope envelope_of(const Act& a, std::uint32_t offset) const;
    Placement place_frame(const Act& a, int f);
};

std::size_t SceneFrames::State::sequence(const Act& a) {
    for (std::size_t i = 0; i < sequences.size(); ++i) {
        if (sequences[i].name == a.a.sequence) {
            charges::names_compared(area.supervisor(), i + 1);
            return i;
        }
    }
    charges::names_compared(area.supervisor(), sequences.size());
    try {
        sequences.push_back(
            {a.a.sequence, std::make_unique<SequenceFrames>(area, libraries, a.a.sequence), 0});
    } catch (const emu::InputError& e) {
        throw emu::InputError(at(a, a.row, sequence_column) + e.what());
    }
    return sequences.size() - 1;
}

ArrayHandle SceneFrames::State::curve(const Act& a, const std::string& name, ArrayKind kind,
                                      const Column& c) {
    return scene_curve(area, libraries, name, kind, at(a, a.row + 1, c), owned);
}

void free_owned(ArrayArea& area, const std::vector<ArrayHandle>& owned) noexcept {
    for (auto it = owned.rbegin(); it != owned.rend(); ++it) {
        try {
            if (area.live(*it)) {
                area.free(*it);
            }
        } catch (const std::exception&) {
            // Freeing a live block does not fail; a destructor must not throw regardless.
        }
    }
}

ArrayHandle scene_curve(ArrayArea& area, Libraries& libraries, const std::string& name,
                        ArrayKind kind, const std::string& where, std::vector<ArrayHandle>& owned) {
    std::uint64_t walked = 0;
    std::uint64_t candidates = 0;
    for (const BlockInfo& b : area.blocks()) {
        ++walked;
        if (b.kind != kind) {
            continue;
        }
        ++candidates;
        if (b.name == name) {
            area.supervisor().charge(geometry::lookup_profile(walked, candidates));
            return *area.handle_at(b.origin + block_header_bytes);
        }
    }
    area.supervisor().charge(geometry::lookup_profile(walked, candidates));
    const auto row = libraries.find(IndexId::cc, name);
    if (!row) {
        throw emu::InputError(where + "CONTROL CURVE " + name + " IS NOT IN THE LIBRARY");
    }
    if (row->kind != cc_kind(kind)) {
        // "A TCC", "AN ACC", "AN RCC", "AN SCC", as the letters are said.
        auto article = [](std::uint8_t k) { return k == 0x01 ? " A " : " AN "; };
        throw emu::InputError(where + "CONTROL CURVE " + name + " IS" + article(row->kind) +
                              cc_word(row->kind) + ", NOT" + article(cc_kind(kind)) +
                              cc_word(cc_kind(kind)));
    }
    try {
        const Bytes bytes = libraries.fetch(IndexId::cc, name);
        const ArrayHandle h = kind == ArrayKind::tcc || kind == ArrayKind::acc
                                  ? UpicArray::load(area, name, "", bytes, kind).handle()
                                  : RotationScaleCurve::load(area, kind, name, bytes).handle();
        owned.push_back(h);
        return h;
    } catch (const std::exception& e) {
        throw emu::InputError(where + e.what());
    }
}

void SceneFrames::State::check_curves(Act& a) {
    if (!a.a.cont) {
        return;
    }
    const Continuation& c = *a.a.cont;
    const int cont = a.row + 1;
    emu::Supervisor& supervisor = area.supervisor();
    auto one_point = [&](const Column& col, const std::string& name, int points) {
        throw emu::InputError(at(a, cont, col) + col.name + " " + name + " HAS " +
                              std::to_string(points) + (points == 1 ? " POINT" : " POINTS") +
                              "; A CONTROL CURVE NEEDS 2 OR MORE");
    };
    auto path = [&](const std::string& name, ArrayKind kind, const Column& col) {
        const ArrayHandle h = curve(a, name, kind, col);
        const ControlPathCurve p(area, h);
        supervisor.charge(std::vector<emu::OpCount>{
            {emu::Op::LH, 1}, {emu::Op::CH, 1}, {emu::Op::BC_not_taken, 1}});
        if (p.point_count() < 2) {
            one_point(col, name, std::max(p.point_count(), 0));
        }
        return h;
    };
    // An RCC or SCC of M values has M + 1 points: theta(0) or SIZE(0), then one a value.
    auto values = [&](const std::string& name, ArrayKind kind, const Column& col) {
        const ArrayHandle h = curve(a, name, kind, col);
        const RotationScaleCurve v(area, h);
        supervisor.charge(std::vector<emu::OpCount>{
            {emu::Op::LH, 1}, {emu::Op::LTR, 1}, {emu::Op::BC_not_taken, 1}});
        if (v.rows_used() < 1) {
            one_point(col, name, 1);
        }
        return h;
    };
    if (!c.tcc.empty()) {
        a.tcc = path(c.tcc, ArrayKind::tcc, tcc_column);
    }
    if (!c.rcc.empty()) {
        a.rcc = values(c.rcc, ArrayKind::rcc, rcc_column);
    }
    if (!c.scc.empty()) {
        a.scc = values(c.scc, ArrayKind::scc, scc_column);
        // SIZE(n) = SIZE(0) x SCALE(n): each SCALE is above 0 (LE, LTER, BC a value).
        const RotationScaleCurve v(area, *a.scc);
        geometry::ShortMath math(supervisor);
        for (int n = 1; n <= v.rows_used(); ++n) {
            const Real4 s = Real4::from_bits(area.storage().load_u32(v.row_address(n)));
            const bool above = math.fpu().test(math.fpu().load(s)).to_double() > 0.0;
            supervisor.charge(above ? emu::Op::BC_taken : emu::Op::BC_not_taken);
            if (!above) {
                throw emu::InputError(at(a, cont, scc_column) + "SCC " + c.scc + " VALUE " +
                                      std::to_string(n) + ", SCALE(" + std::to_string(n) +
                                      ") = " + number(s.to_double()) + ", IS NOT ABOVE 0");
            }
        }
        supervisor.charge(sum_loop_profile(static_cast<std::uint64_t>(v.rows_used()), 0));
    }
    if (!c.acc.empty()) {
        a.acc = path(c.acc, ArrayKind::acc, acc_column);
    }
    // A tie-down point is given when either coordinate is not zero (the row has no flag of its
    // own: docs/scenes.md).
    a.tied = c.tie_down_x != 0.0 || c.tie_down_y != 0.0;
    supervisor.charge(
        std::vector<emu::OpCount>{{emu::Op::L, 2}, {emu::Op::OR, 1}, {emu::Op::BC_not_taken, 1}});
    if (a.tied && !a.tcc) {
        throw emu::InputError(at(a, cont, td_column) +
                              "A TIE-DOWN POINT KEEPS E ON A TCC, AND COLUMN 7 NAMES NONE");
    }
    if (a.tied && a.rcc) {
        throw emu::InputError(at(a, cont, td_column) +
                              "THE TIE-DOWN POINT SETS THE ATTITUDE, AND COLUMN 8 NAMES RCC " +
                              c.rcc + " TOO");
    }
    if (a.acc && !a.tied) {
        throw emu::InputError(at(a, cont, acc_column) + "ACC " + c.acc +
                              " STEERS THE TIE-DOWN POINT, AND COLUMNS 10-11 GIVE NONE");
    }
}

ShortEnvelope SceneFrames::State::envelope_of(const Act& a, std::uint32_t offset) const {
    const ActivityTable t(area, table);
    const std::uint32_t at_row = t.row_address(a.row) + offset;
    ShortEnvelope e{};
    for (std::size_t j = 0; j < 4; ++j) {
        e[j] =
            Real4::from_bits(area.storage().load_u32(at_row + 4 * static_cast<std::uint32_t>(j)));
    }
    return e;
}

// R-T2: E of each sequence, then each activity's pivot and tie-down point (R-C3).
void SceneFrames::State::envelopes() {
    emu::Supervisor& supervisor = area.supervisor();
    geometry::ShortMath math(supervisor);
    emu::Fpu& fpu = math.fpu();
    for (Used& u : sequences) {
        const Rectangle e = sequence_envelope(area, *u.frames, "ZQENV");
        const bool flat_x =
            fpu.compare(fpu.load(e.xmin), e.xmax, Operand::storage) == emu::HfpCompare::equal;
        const bool flat_y =
            fpu.compare(fpu.load(e.ymin), e.ymax, Operand::storage) == emu::HfpCompare::equal;
        supervisor.charge(std::vector<emu::OpCount>{{emu::Op::BC_not_taken, 2}});
        if (is_empty(e) || (flat_x && flat_y)) {
            const auto first = std::find_if(acts.begin(), acts.end(),
                                            [&](const Act& a) { return a.a.sequence == u.name; });
            throw emu::InputError(at(*first, first->row, sequence_column) +
                                  "THE ENVELOPE OF SEQUENCE " + u.name + " HAS NO SIZE: " +
                                  (is_empty(e) ? std::string("ITS FRAMES HAVE NO POINTS")
                                               : "EVERY POINT OF ITS FRAMES IS (" +
                                                     number(e.xmin.to_double()) + ", " +
                                                     number(e.ymin.to_double()) + ")"));
        }
        work->put_e(u.slot, e.xmin);
        work->put_e(u.slot + 4, e.ymin);
        work->put_e(u.slot + 8, e.xmax);
        work->put_e(u.slot + 12, e.ymax);
    }
    for (const Act& a : acts) {
        const Rectangle e = rectangle(sequences[a.sequence].slot);
        const Rectangle::Centre c = e.centre(math);
        work->put_e(a.slot, c.x);
        work->put_e(a.slot + 4, c.y);
        if (!a.tied) {
            continue;
        }
        const Continuation& cont = *a.a.cont;
        const UpicArray::PointE td = tie_down_at_rest(
            area, envelope_of(a, 16), c,
            {geometry::given(cont.tie_down_x, "TDX"), geometry::given(cont.tie_down_y, "TDY")});
        work->put_e(a.slot + 8, td.x);
        work->put_e(a.slot + 12, td.y);
        // Inside E (its edges included): four CE and their branches.
        bool inside = true;
        for (const auto& [v, low, high] :
             {std::tuple{td.x, e.xmin, e.xmax}, std::tuple{td.y, e.ymin, e.ymax}}) {
            inside = inside &&
                     fpu.compare(fpu.load(v), low, Operand::storage) != emu::HfpCompare::low &&
                     fpu.compare(v, high, Operand::storage) != emu::HfpCompare::high;
            supervisor.charge(std::vector<emu::OpCount>{{emu::Op::BC_not_taken, 2}});
        }
        if (!inside) {
            throw emu::InputError(
                at(a, a.row + 1, td_column) + "(" + number(cont.tie_down_x) + ", " +
                number(cont.tie_down_y) + ") IS OUTSIDE THE ENVELOPE E0: IN E'S OWN PLACE IT IS (" +
                number(td.x.to_double()) + ", " + number(td.y.to_double()) + "), AND E IS X " +
                number(e.xmin.to_double()) + " TO " + number(e.xmax.to_double()) + ", Y " +
                number(e.ymin.to_double()) + " TO " + number(e.ymax.to_double()));
        }
    }
}

Placement SceneFrames::State::place_frame(const Act& a, int f) {
    std::optional<ControlPathCurve> tcc, acc;
    std::optional<RotationScaleCurve> rcc, scc;
    ActivityPlan plan;
    plan.e0 = envelope_of(a, 16);
    plan.ef = envelope_of(a, 32);
    plan.centre = {work->get_e(a.slot), work->get_e(a.slot + 4)};
    if (a.tcc) {
        tcc.emplace(area, *a.tcc);
        plan.tcc = &*tcc;
    }
    if (a.acc) {
        acc.emplace(area, *a.acc);
        plan.acc = &*acc;
    }
    if (a.rcc) {
        rcc.emplace(area, *a.rcc);
        plan.rcc = &*rcc;
    }
    if (a.scc) {
        scc.emplace(area, *a.scc);
        plan.scc = &*scc;
    }
    plan.tied = a.tied;
    plan.tie_down = {work->get_e(a.slot + 8), work->get_e(a.slot + 12)};
    return place(area, plan, f - a.a.f0, a.a.ff - a.a.f0 + 1);
}

void free_placed(ArrayArea& area, std::vector<PlacedPicture>& placed) {
    for (PlacedPicture& p : placed) {
        free_picture(area, p.picture);
        p.picture.parts.clear();
    }
    placed.clear();
}

Activity resolve_activity(ArrayArea& area, Libraries& libraries, const ActivityRequest& request) {
    const Entry called(area, Group::scene);
    Activity a = request.activity;
    const std::string what = "ACTIVITY " + a.name;
    area.supervisor().charge(
        std::vector<emu::OpCount>{{emu::Op::IC, 1}, {emu::Op::CLI, 2}, {emu::Op::BC_not_taken, 2}});
    switch (request.way) {
    case EnvelopeWay::initial_and_final:
        break;
    case EnvelopeWay::initial_only:
        a.ef = a.e0; // the four E words moved: L, ST each
        area.supervisor().charge(std::vector<emu::OpCount>{{emu::Op::L, 4}, {emu::Op::ST, 4}});
        break;
    case EnvelopeWay::cycles: {
        if (request.cycles < 1) {
            throw ArrayError(what + " (COLUMN 14, FF): NC " + std::to_string(request.cycles) +
                             " CYCLES; AN ACTIVITY RUNS ITS SEQUENCE 1 OR MORE TIMES");
        }
        int n = 0;
        {
            const SequenceFrames frames(area, libraries, a.sequence);
            n = frames.frame_count();
        }
        // FF = F0 + NC * N - 1: LH, LH, MR, AR, BCTR, CH, BC, STH.
        area.supervisor().charge(std::vector<emu::OpCount>{{emu::Op::LH, 2},
                                                           {emu::Op::MR, 1},
                                                           {emu::Op::AR, 1},
                                                           {emu::Op::SH, 1},
                                                           {emu::Op::CH, 1},
                                                           {emu::Op::BC_not_taken, 1},
                                                           {emu::Op::STH, 1}});
        const long ff = static_cast<long>(a.f0) + static_cast<long>(request.cycles) * n - 1;
        if (ff > 32'767) {
            throw ArrayError(what + " (COLUMN 14, FF): F0 " + std::to_string(a.f0) + " + " +
                             std::to_string(request.cycles) + " CYCLES OF " + std::to_string(n) +
                             " FRAMES ENDS AT FRAME " + std::to_string(ff) +
                             "; FRAMES ARE 1 TO 32767");
        }
        a.ff = static_cast<std::uint16_t>(ff);
        a.ef = a.e0;
        area.supervisor().charge(std::vector<emu::OpCount>{{emu::Op::L, 4}, {emu::Op::ST, 4}});
        break;
    }
    }
    if (a.f0 > a.ff) {
        throw ArrayError(what + " (COLUMN 4, F0): F0 " + std::to_string(a.f0) + " IS AFTER FF " +
                         std::to_string(a.ff));
    }
    return a;
}

SceneFrames::SceneFrames(ArrayArea& area, Libraries& libraries, const ActivityTable& table)
    : m_state(std::make_unique<State>(area, libraries, table.handle())) {
    const Entry called(area, Group::scene);
    State& s = *m_state;
    s.scene = area.name(table.handle());
    std::vector<Activity> list;
    try {
        list = table.activities();
    } catch (const emu::InputError& e) {
        throw emu::InputError("SCENE " + s.scene + ": " + e.what());
    }
    int row = 1;
    for (const Activity& a : list) {
        Act act;
        act.a = a;
        act.row = row;
        s.acts.push_back(std::move(act));
        row += a.cont ? 2 : 1;
    }
    for (Act& a : s.acts) {
        // The table's own checks hold f0 <= ff; an activity put in by other means is held to it.
        area.supervisor().charge(activity_test_profile());
        if (a.a.f0 > a.a.ff) {
            throw emu::InputError(s.at(a, a.row, f0_column) + "F0 " + std::to_string(a.a.f0) +
                                  " IS AFTER FF " + std::to_string(a.a.ff));
        }
        a.sequence = s.sequence(a);
        s.check_curves(a);
    }
    const auto bytes =
        static_cast<std::uint32_t>(slot_bytes * (s.sequences.size() + s.acts.size()));
    s.work.emplace(area, "*SCEN", std::max<std::uint32_t>(bytes, slot_bytes));
    std::uint32_t slot = 0;
    for (Used& u : s.sequences) {
        u.slot = slot;
        slot += slot_bytes;
    }
    for (Act& a : s.acts) {
        a.slot = slot;
        slot += slot_bytes;
    }
    s.envelopes();
}

SceneFrames::~SceneFrames() = default;

const std::string& SceneFrames::scene() const {
    return m_state->scene;
}

int SceneFrames::last_frame() const {
    int last = 0;
    for (const Act& a : m_state->acts) {
        last = std::max<int>(last, a.a.ff);
    }
    return last;
}

bool SceneFrames::cyclic(std::string_view activity) const {
    const State& s = *m_state;
    return s.sequences[s.act(activity).sequence].frames->cyclic();
}

int SceneFrames::activity_row(std::string_view activity) const {
    const State& s = *m_state;
    for (std::size_t i = 0; i < s.acts.size(); ++i) {
        if (s.acts[i].a.name == activity) {
            charges::names_compared(s.area.supervisor(), i + 1);
            return s.acts[i].row;
        }
    }
    charges::names_compared(s.area.supervisor(), s.acts.size());
    return 0;
}

std::pair<int, int> SceneFrames::frames(std::string_view activity) const {
    const Act& a = m_state->act(activity);
    return {a.a.f0, a.a.ff};
}

Rectangle SceneFrames::envelope(std::string_view activity) const {
    const State& s = *m_state;
    return s.rectangle(s.sequences[s.act(activity).sequence].slot);
}

Placement SceneFrames::placement(std::string_view activity, int f) {
    State& s = *m_state;
    const Entry called(s.area, Group::scene);
    const Act& a = s.act(activity);
    if (f < a.a.f0 || f > a.a.ff) {
        throw ArrayError("SCENE " + s.scene + ", ACTIVITY " + a.a.name + ": FRAME " +
                         std::to_string(f) + " IS NOT IN ITS FRAMES " + std::to_string(a.a.f0) +
                         "-" + std::to_string(a.a.ff));
    }
    return s.place_frame(a, f);
}

std::vector<PlacedPicture> SceneFrames::frame(int f) {
    State& s = *m_state;
    const Entry called(s.area, Group::scene);
    if (f < 1 || f > 32'767) {
        throw emu::InputError("SCENE " + s.scene + ": FRAME " + std::to_string(f) +
                              " IS NOT A FRAME (1 TO 32767)");
    }
    emu::Supervisor& supervisor = s.area.supervisor();
    std::vector<PlacedPicture> out;
    const Act* current = nullptr;
    try {
        for (const Act& a : s.acts) {
            supervisor.charge(activity_test_profile());
            if (f < a.a.f0 || f > a.a.ff) {
                continue;
            }
            current = &a;
            const Used& u = s.sequences[a.sequence];
            PlacedPicture p;
            p.activity = a.a.name;
            p.row = a.row;
            p.cel = a.a.cel;
            p.activity_frame = f - a.a.f0;
            p.sequence_frame = sequence_frame(supervisor, p.activity_frame, u.frames->frame_count(),
                                              u.frames->cyclic());
            p.placement = s.place_frame(a, f);
            SequenceFrame made =
                u.frames->frame(p.sequence_frame, a.a.name, static_cast<std::uint16_t>(f));
            p.picture = std::move(made.picture);
            out.push_back(std::move(p));
            // Each UPIC of the frame into Ei, in place: the general loop of R-U6.
            for (const PicturePart& part : out.back().picture.parts) {
                UpicArray upic(s.area, part.handle);
                upic_ops::transform(upic, out.back().placement.map);
            }
        }
    } catch (const std::exception& e) {
        free_placed(s.area, out);
        const std::string who = current ? ", ACTIVITY " + current->a.name + " (ROW " +
                                              std::to_string(current->row) + ")"
                                        : "";
        throw emu::InputError("SCENE " + s.scene + ", FRAME " + std::to_string(f) + who + ": " +
                              e.what());
    }
    return out;
}

} // namespace anim::scene
