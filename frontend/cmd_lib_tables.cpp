// `m44 lib dump`, the tables: the decoders of docs/layouts.md section 5 (a sequence entry: the
// code word, P and the slots, R-Q1-R-Q3), sections 7 and 8 (a scene's activity and camera
// tables: the 14 columns, `*CONT ` rows, vacant gap rows; R-T4, R-K1-R-K3), section 9 (control
// curves: a TCC's or ACC's P1 and differences, an RCC's Dtheta and an SCC's scale values; R-C1)
// and section 10 (the film table, R-F2). Each item is loaded through its view's load() into the
// scratch array area and read back from core through the view.
#include "animsys/core/activity_table.h"
#include "animsys/core/control_curve.h"
#include "animsys/core/film_table.h"
#include "animsys/core/sequence_table.h"
#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"
#include "frontend/cmd_lib_decode.h"

#include <array>

namespace front::cli::lib {

namespace {

// --- section 5: a sequence entry -------------------------------------------------------------

enum class Form : std::uint8_t { name, pic, frames, hinge, blank };

struct SlotUse {
    int slot;
    Form form;
    const char* meaning;
};

// The slots of each code, as layouts.md section 5's table of codes gives them.
std::vector<SlotUse> slot_uses(anim::SequenceCode code, int p) {
    using C = anim::SequenceCode;
    switch (code) {
    case C::SA:
        return {{1, Form::name, "FRAME SET SSET"}, {2, Form::blank, ""}};
    case C::SL:
        return {{1, Form::pic, "UPICX"},
                {3, Form::pic, "UPICY (A UPIC OR A FRAME SET)"},
                {5, Form::blank, ""}};
    case C::SM:
        return {{1, Form::pic, "THE PICTURE"}};
    case C::SPSS:
        return {{1, Form::name, "FRAME SET"}, {2, Form::name, "SPIC IT WAS MADE FROM"}};
    case C::SPST:
        return {{1, Form::name, "SPIC"}, {2, Form::name, "ANGLE TABLE"}};
    case C::SPSB:
        return {{1, Form::name, "FRAME SET"},
                {2, Form::name, "SPIC"},
                {3, Form::name, "ANGLE TABLE"},
                {4, Form::blank, ""},
                {5, Form::blank, ""}};
    case C::SSS:
        return {{1, Form::name, "SUB-SEQUENCE"}, {2, Form::frames, "FRAMES"}};
    case C::CSN:
    case C::CSC:
    case C::CSV: {
        std::vector<SlotUse> uses;
        const int slots = p <= 2 ? 2 : 5;
        for (int s = 1; s <= slots; ++s) {
            uses.push_back({s, s <= p ? Form::name : Form::blank, s <= p ? "SEQUENCE" : ""});
        }
        return uses;
    }
    case C::SSDP:
        return {{1, Form::name, "SEQ-SY"},
                {2, Form::name, "NODE WHOSE BRANCH IS DELETED"},
                {3, Form::frames, "FRAMES"},
                {4, Form::blank, ""},
                {5, Form::blank, ""}};
    case C::SSAP:
        return {{1, Form::name, "SEQUENCE"},
                {2, Form::name, "NODE X (FATHER OF THE ADDITION)"},
                {3, Form::pic, "PICTURE ADDED"},
                {5, Form::frames, "FRAMES"},
                {6, Form::hinge, "HINGE OF X'S UPIC"},
                {7, Form::blank, ""},
                {8, Form::blank, ""}};
    case C::SSRP:
        return {{1, Form::name, "SEQUENCE"},
                {2, Form::name, "NODE X"},
                {3, Form::pic, "REPLACEMENT"},
                {5, Form::frames, "FRAMES"},
                {6, Form::name, "NODE Y IN THE REPLACEMENT (BLANK = ITS ROOT)"},
                {7, Form::hinge, "HINGE (0 = KEEP X'S HFN)"},
                {8, Form::blank, ""}};
    case C::SSRS:
        return {{1, Form::name, "SEQ-SV"},   {2, Form::name, "BRANCH X"},
                {3, Form::name, "SEQ-Y"},    {4, Form::name, "BRANCH Y (BLANK = THE WHOLE SPIC)"},
                {5, Form::frames, "FRAMES"}, {6, Form::hinge, "ADJUSTED HINGE"},
                {7, Form::blank, ""},        {8, Form::blank, ""}};
    case C::SSAS:
        return {{1, Form::name, "SEQ-SV"},   {2, Form::name, "NODE X"},
                {3, Form::name, "SEQ-Y"},    {4, Form::name, "BRANCH Y"},
                {5, Form::frames, "FRAMES"}, {6, Form::hinge, "HINGE OF X'S UPIC"},
                {7, Form::blank, ""},        {8, Form::blank, ""}};
    }
    return {};
}

std::string p_text(anim::SequenceCode code, int p) {
    using C = anim::SequenceCode;
    switch (code) {
    case C::SA:
    case C::SPSS:
    case C::SPST:
    case C::SPSB:
    case C::SSS:
        // R-Q3: IF > 0 inserts IF frames between each pair; 0 or -1 none; -n every nth frame.
        if (p > 0) {
            return "IF " + num(p) + ": " + num(p) + " FRAME(S) INSERTED BETWEEN EACH PAIR";
        }
        if (p == 0 || p == -1) {
            return "IF " + num(p) + ": NO INTERPOLATION";
        }
        return "IF " + num(p) + ": EVERY " + num(-p) + "TH FRAME";
    case C::SL:
        return "J " + num(p) + ": INTERPOLATIONS FROM UPICX TO UPICY";
    case C::CSN:
    case C::CSC:
    case C::CSV:
        return num(p) + " NAMES";
    case C::SSRP:
        return "BITS " + num(p) +
               ((p & anim::ssrp_replace_branch_x) != 0 ? ": REPLACE BRANCH X"
                                                       : ": REPLACE NODE X") +
               ((p & anim::ssrp_take_branch_y) != 0 ? ", TAKE BRANCH Y" : ", TAKE NODE Y");
    default:
        return num(p);
    }
}

std::string pic_text(const anim::PicName& pic) {
    if (pic.b.empty()) {
        return pic.a.empty() ? "(blank)" : pic.a;
    }
    return pic.a + "." + pic.b;
}

std::string frames_text(const anim::SequenceRange& f) {
    // Defaults 1, MAX(n), 1 (l. 3066-3080).
    return "N0 " + (f.n0 == 0 ? std::string("0 = 1") : num(f.n0)) + ", NF " +
           (f.nf == 0 ? std::string("0 = MAX(N)") : num(f.nf)) + ", NC " +
           (f.nc == 0 ? std::string("0 = 1") : num(f.nc));
}

void decode_sequence(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    // The entry's rows go into an in-core sequence table, as reading a sequence does (R-Q2).
    const auto rows = static_cast<std::uint16_t>(item.bytes.size() / anim::sequence_row_bytes);
    std::vector<std::uint8_t> table(anim::table_header_bytes, 0);
    anim::put_u16(table, 0, rows);
    anim::put_u16(table, 2, rows);
    anim::put_u16(table, 4, anim::sequence_row_bytes);
    table.insert(table.end(), item.bytes.begin(), item.bytes.end());
    const anim::SequenceTable in_core = anim::SequenceTable::load(area, item.name, table);
    const Loaded guard(area, in_core.handle());
    const std::vector<anim::SequenceEntry> entries = in_core.entries();
    if (entries.size() != 1) {
        throw emu::InputError("sequence " + item.name + ": the rows hold " + num(entries.size()) +
                              " entries, not one");
    }
    const anim::SequenceEntry& e = entries.front();
    out << "SEQUENCE " << e.name << " (docs/layouts.md section 5)\n";
    const std::string code = emu::hex_constant(static_cast<unsigned>(e.code), 2);
    for (int r = 1; r <= in_core.rows_used(); ++r) {
        if (r == 1) {
            out << "ROW 1  PRIMARY  NAME " << e.name << "  CODE " << code << " "
                << anim::sequence_mnemonic(e.code) << "  P " << p_text(e.code, e.p)
                << "  SLOTS S1-S2\n";
        } else {
            const int ord = area.storage().load_u8(in_core.row_address(r) + 1);
            out << "ROW " << r << "  CONTINUATION  ORD " << ord << "  SLOTS S" << 3 * r - 3 << "-S"
                << 3 * r - 1 << "\n";
        }
    }
    Columns slots({"SLOT", "FORM", "MEANING", "VALUE"}, "LLLL");
    for (const SlotUse& use : slot_uses(e.code, e.p)) {
        const std::string s = "S" + num(use.slot);
        switch (use.form) {
        case Form::name: {
            const std::string name = e.name_at(use.slot);
            slots.add({s, "NAME", use.meaning, name.empty() ? "(blank)" : name});
            break;
        }
        case Form::pic:
            slots.add(
                {s + "-S" + num(use.slot + 1), "PIC", use.meaning, pic_text(e.pic_at(use.slot))});
            break;
        case Form::frames:
            slots.add({s, "FRAMES", use.meaning, frames_text(e.frames_at(use.slot))});
            break;
        case Form::hinge:
            slots.add({s, "HINGE", use.meaning, "ROW " + num(e.hinge_at(use.slot))});
            break;
        case Form::blank:
            slots.add({s, "-", "(unused)", "(blank)"});
            break;
        }
    }
    slots.print(out);
}

// --- sections 7 and 8: a scene's tables ------------------------------------------------------

std::string envelope_text(const anim::Envelope& e) {
    return "DX " + e_text(e[0]) + "  DY " + e_text(e[1]) + "  DTHETA " + e_text(e[2]) + "  S " +
           e_text(e[3]);
}

std::string name_or_dash(const std::string& name) {
    return name.empty() ? "-" : name;
}

void print_continuation(int row, const anim::Continuation& c, bool camera, std::ostream& out) {
    out << "ROW " << row << "  *CONT";
    if (camera) {
        out << "  MASK " << (c.mask.a.empty() && c.mask.b.empty() ? "-" : pic_text(c.mask));
    }
    out << "  TCC " << name_or_dash(c.tcc) << "  RCC " << name_or_dash(c.rcc) << "  SCC "
        << name_or_dash(c.scc) << "  TIE-DOWN X " << e_text(c.tie_down_x) << " Y "
        << e_text(c.tie_down_y) << "  ACC " << name_or_dash(c.acc) << "\n";
}

bool continuation_row(const anim::ArrayArea& area, std::uint32_t address) {
    const anim::C6 cont = anim::c6_name("*CONT", true);
    for (std::size_t i = 0; i < cont.size(); ++i) {
        if (area.storage().load_u8(address + static_cast<std::uint32_t>(i)) != cont[i]) {
            return false;
        }
    }
    return true;
}

void decode_activities(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    const anim::ActivityTable table = anim::ActivityTable::load(area, item.name, item.bytes);
    const Loaded guard(area, table.handle());
    out << "ACTIVITY TABLE OF SCENE " << item.name << " (docs/layouts.md section 7)\n";
    out << "HEADER  NA " << table.rows_allowed() << "  NU " << table.rows_used() << "  WIDTH "
        << table.row_width() << "\n";
    const std::vector<anim::Activity> list = table.activities();
    std::size_t next = 0;
    for (int r = 1; r <= table.rows_used(); ++r) {
        if (continuation_row(area, table.row_address(r)) || next >= list.size()) {
            continue; // printed with its main row
        }
        const anim::Activity& a = list[next++];
        out << "ROW " << r << "  ACTIVITY " << a.name << "  CEL " << a.cel << "  SEQUENCE "
            << a.sequence << "  F0 " << a.f0 << "  FF " << a.ff << "  CONT " << (a.cont ? r + 1 : 0)
            << "\n";
        out << "       E0  " << envelope_text(a.e0) << "\n";
        out << "       EF  " << envelope_text(a.ef) << "\n";
        if (a.cont) {
            print_continuation(r + 1, *a.cont, false, out);
        }
    }
}

void decode_cameras(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    const anim::CameraTable table = anim::CameraTable::load(area, item.name, item.second);
    const Loaded guard(area, table.handle());
    out << "CAMERA INSTRUCTION TABLE OF SCENE " << item.name << " (docs/layouts.md section 8)\n";
    out << "HEADER  NA " << table.rows_allowed() << "  NU " << table.rows_used() << "  WIDTH "
        << table.row_width() << "\n";
    const std::vector<anim::CameraInstruction> list = table.instructions();
    std::size_t next = 0;
    const emu::CoreStorage& core = area.storage();
    for (int r = 1; r <= table.rows_used(); ++r) {
        const std::uint32_t at = table.row_address(r);
        if (continuation_row(area, at)) {
            continue;
        }
        if ((core.load_u8(at + 12) & anim::camera_vacant) != 0) {
            // R-K3: a vacant, flagged row of a gap; f0 and ff are the gap's bounds.
            out << "ROW " << r << "  VACANT (GAP)  F0 " << core.load_u16(at + 14) << "  FF "
                << core.load_u16(at + 50) << "\n";
            continue;
        }
        if (next >= list.size()) {
            continue;
        }
        const anim::CameraInstruction& c = list[next++];
        out << "ROW " << r << "  INSTRUCTION " << c.name << "  TRACKED " << name_or_dash(c.tracked)
            << "  FLAGS " << emu::hex_constant(c.flags, 2)
            << ((c.flags & anim::camera_tracked_fill) != 0 ? " (FILLED FROM IT)" : "") << "  F0 "
            << c.f0 << "  FF " << c.ff << "  CONT " << (c.cont ? r + 1 : 0) << "\n";
        out << "       E0  " << envelope_text(c.e0) << "\n";
        out << "       EF  " << envelope_text(c.ef) << "\n";
        if (c.cont) {
            print_continuation(r + 1, *c.cont, true, out);
        }
    }
}

// --- section 9: control curves ---------------------------------------------------------------

void decode_path_curve(anim::ArrayArea& area, const RawItem& item, anim::ArrayKind kind,
                       std::ostream& out) {
    const anim::UpicArray upic = anim::UpicArray::load(area, item.name, {}, item.bytes, kind);
    const Loaded guard(area, upic.handle());
    const anim::ControlPathCurve curve(area, upic.handle());
    out << anim::array_kind_name(kind) << " " << item.name
        << " (docs/layouts.md section 9: UPIC FORM, P1 IN THE PIVOT ROW, THEN DP1..DPN-1)\n";
    out << "HEADER  NA " << upic.rows_allowed() << "  NU " << upic.rows_used() << "  HA "
        << upic.hinges_allowed() << "  HU " << upic.hinges_used() << "  POINTS "
        << curve.point_count() << "\n";
    const std::vector<anim::CurvePoint> diffs = curve.differences();
    const std::vector<anim::CurvePoint> points = curve.points();
    Columns table({"ROW", "FIELD", "X", "Y", "I", "POINT", "X", "Y"}, "RLRRRLRR");
    const anim::UpicPoint p1 = upic.point(anim::UpicArray::pivot_row);
    table.add({"2", "P1 (PIVOT)", e_text(p1.x), e_text(p1.y), num(p1.intensity), "P1",
               e_text(points.at(0).x), e_text(points.at(0).y)});
    for (std::size_t i = 0; i < diffs.size(); ++i) {
        const int row = upic.first_flesh_row() + static_cast<int>(i);
        const anim::UpicPoint d = upic.point(row);
        table.add({num(row), "DP" + num(i + 1), e_text(diffs[i].x), e_text(diffs[i].y),
                   num(d.intensity), "P" + num(i + 2), e_text(points.at(i + 1).x),
                   e_text(points.at(i + 1).y)});
    }
    table.print(out);
}

void decode_value_curve(anim::ArrayArea& area, const RawItem& item, anim::ArrayKind kind,
                        std::ostream& out) {
    const anim::RotationScaleCurve curve =
        anim::RotationScaleCurve::load(area, kind, item.name, item.bytes);
    const Loaded guard(area, curve.handle());
    const bool rcc = kind == anim::ArrayKind::rcc;
    out << anim::array_kind_name(kind) << " " << item.name << " (docs/layouts.md section 9)\n";
    out << "HEADER  NA " << curve.rows_allowed() << "  NU " << curve.rows_used() << "  KIND "
        << (rcc ? 3 : 4) << "\n";
    // Fig 3.21: theta(n) = theta(n-1) + Dtheta(n); SIZE(n) = SIZE(0) x SCALE(n).
    Columns table(rcc ? std::vector<std::string>{"N", "DTHETA(N)", "THETA(N) - THETA(0)"}
                      : std::vector<std::string>{"N", "SCALE(N)"},
                  rcc ? "RRR" : "RR");
    double sum = 0.0;
    const std::vector<double> values = curve.values();
    for (std::size_t n = 0; n < values.size(); ++n) {
        sum += values[n];
        if (rcc) {
            table.add({num(n + 1), e_text(values[n]), e_text(sum)});
        } else {
            table.add({num(n + 1), e_text(values[n])});
        }
    }
    table.print(out);
}

// --- section 10: the film table --------------------------------------------------------------

std::string address_text(const anim::LibraryAddress& at) {
    return num(at.block) + "/" + num(at.offset);
}

void decode_film(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    const anim::FilmTable film = anim::FilmTable::load(area, item.name, item.bytes);
    const Loaded guard(area, film.handle());
    out << "FILM TABLE " << item.name << " (docs/layouts.md section 10)\n";
    out << "HEADER  NA " << film.rows_allowed() << "  NU " << film.rows_used() << "  WIDTH "
        << film.row_width() << "\n";
    // FMT19: LENGTH (SECONDS) = last frame / 24, shown as whole seconds and frames.
    Columns table({"ROW", "SCENE", "LAST FRAME", "LENGTH", "ACT BLK/OFF", "CIT BLK/OFF"}, "RLRRRR");
    int row = 0;
    for (const anim::FilmScene& s : film.scenes()) {
        table.add({num(++row), s.scene, num(s.last_frame),
                   num(s.last_frame / 24) + " S " + num(s.last_frame % 24) + " FR",
                   address_text(s.act), address_text(s.cit)});
    }
    table.print(out);
    const int total = film.total_frames();
    out << "TOTAL " << total << " FRAMES, " << total / 24 << " S " << total % 24 << " FR\n";
}

} // namespace

void decode_table(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    switch (item.library) {
    case LibraryName::seq:
        decode_sequence(area, item, out);
        return;
    case LibraryName::scn:
        decode_activities(area, item, out);
        out << "\n";
        decode_cameras(area, item, out);
        return;
    case LibraryName::cc: {
        static constexpr std::array<anim::ArrayKind, 4> kinds{
            anim::ArrayKind::tcc, anim::ArrayKind::acc, anim::ArrayKind::rcc, anim::ArrayKind::scc};
        if (item.kind < 1 || item.kind > 4) {
            throw emu::InputError("ANIM.CC.INDEX: control curve " + item.name + ": KIND field " +
                                  num(item.kind) + " is not 1 TCC, 2 ACC, 3 RCC or 4 SCC");
        }
        const anim::ArrayKind kind = kinds.at(item.kind - 1U);
        if (item.kind <= 2) {
            decode_path_curve(area, item, kind, out);
        } else {
            decode_value_curve(area, item, kind, out);
        }
        return;
    }
    case LibraryName::flm:
        decode_film(area, item, out);
        return;
    default:
        throw emu::InputError("no table decoder for this library");
    }
}

std::vector<std::string> film_scene_names(anim::ArrayArea& area, const std::string& film,
                                          std::span<const std::uint8_t> bytes) {
    const anim::FilmTable table = anim::FilmTable::load(area, film, bytes);
    const Loaded guard(area, table.handle());
    std::vector<std::string> out;
    for (const anim::FilmScene& s : table.scenes()) {
        out.push_back(s.scene);
    }
    return out;
}

} // namespace front::cli::lib
