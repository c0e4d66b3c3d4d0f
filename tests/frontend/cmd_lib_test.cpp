// `m44 lib` as the librarian runs it (frontend/cmd_lib.h): a pack made by `m44 pack
// init` and formatted by `m44 lib format` (the datasets of fig 3.1, R-F3), items filed through
// the Libraries API (docs/layouts.md sections 2-12), then `ls` checked against the library
// screens FMT3, FMT7, FMT11, FMT15, FMT20 (docs/layouts.md section 12) and `dump` against the byte
// offsets and decoded rows of layouts.md, exact line for line for a small UPIC and a sequence.
// The bad inputs: no pack, no volume, no libraries, an unknown library, a name not found, an
// ambiguous name, a bad item (its InputError, exit 1).
#include "animsys/core/activity_table.h"
#include "animsys/core/angle_table.h"
#include "animsys/core/array_area.h"
#include "animsys/core/control_curve.h"
#include "animsys/core/frame_set.h"
#include "animsys/core/sequence_table.h"
#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "animsys/library/libraries.h"
#include "frontend/cmd_lib.h"
#include "frontend/cmd_pack.h"
#include "frontend/cmd_tape.h"
#include "tests/support/animsys_area.h"
#include "tests/support/host_tools.h"
#include "tests/support/test_installation.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace anim {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct LibRun {
    int code = 0;
    std::string out;
    std::string err;
};

LibRun lib(std::vector<std::string> args) {
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    LibRun run;
    run.code = front::cli::lib_command(args);
    run.out = testing::internal::GetCapturedStdout();
    run.err = testing::internal::GetCapturedStderr();
    return run;
}

int pack_init(const std::string& path, const std::string& volser) {
    testing::internal::CaptureStdout();
    const int code = front::cli::pack_command(std::vector<std::string>{"init", path, volser});
    testing::internal::GetCapturedStdout();
    return code;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    return lines;
}

bool has_line(const std::string& text, const std::string& line) {
    const auto lines = lines_of(text);
    return std::find(lines.begin(), lines.end(), line) != lines.end();
}

// The lines from the one equal to `first`, `count` of them (fewer when the text ends).
std::vector<std::string> lines_from(const std::string& text, const std::string& first,
                                    std::size_t count) {
    const auto lines = lines_of(text);
    const auto at = std::find(lines.begin(), lines.end(), first);
    if (at == lines.end()) {
        return {"(no line '" + first + "')"};
    }
    const auto n = std::min<std::size_t>(count, static_cast<std::size_t>(lines.end() - at));
    return {at, at + static_cast<std::ptrdiff_t>(n)};
}

std::array<std::uint8_t, 8> halfwords(std::uint16_t a, std::uint16_t b, std::uint16_t c = 0,
                                      std::uint16_t d = 0) {
    std::array<std::uint8_t, 8> out{};
    put_h(std::span(out).subspan(0, 2), a);
    put_h(std::span(out).subspan(2, 2), b);
    put_h(std::span(out).subspan(4, 2), c);
    put_h(std::span(out).subspan(6, 2), d);
    return out;
}

// A pack ANIM01 made and formatted by the commands, and a session of the animation system on
// it (an installation with the pack on 2314 drive 0) to file items through the Libraries API.
class LibCommandTest : public ::testing::Test {
protected:
    LibCommandTest() {
        EXPECT_EQ(pack_init(pack, "ANIM01"), 0);
        const LibRun format = lib({"format", pack});
        EXPECT_EQ(format.code, 0) << format.err;
    }

    struct Session {
        explicit Session(const std::string& path) {
            t.machine->disk(0).mount(dev::CkdImage::open(path));
            services.mount(0);
            libraries.open();
        }
        emu::test::TestInstallation t{anim::test::animation_config()};
        emu::DatasetServices services{*t.machine};
        Libraries libraries{*t.machine, services, 0};
        ArrayArea area{t.machine->supervisor()};
    };

    // MAN1.LEG: the pivot (0, 0), one attachment hinge (0, -2) shown, one free hinge slot,
    // and three flesh points (R-U1-R-U3). HA 3, NA 7.
    static void store_leg(Session& s) {
        UpicArray leg = UpicArray::create(s.area, "MAN1", "LEG", 3, 3);
        leg.add_hinge(UpicPoint{.x = 0.0, .y = -2.0, .intensity = 1});
        leg.add_point(UpicPoint{.x = -0.5, .y = 0.0, .intensity = 1});
        leg.add_point(UpicPoint{.x = 0.5, .y = -4.0, .intensity = 1});
        leg.add_point(UpicPoint{.x = 0.1, .y = 0.25, .intensity = 0});
        s.libraries.store(
            StoreRequest{.index = IndexId::upic,
                         .kind = 0x01,
                         .name = "MAN1",
                         .name2 = "LEG",
                         .specific = halfwords(leg.rows_used(), leg.hinges_used(),
                                               leg.rows_allowed(), leg.hinges_allowed())},
            leg.item_bytes());
    }

    // RUN: an SPST of SPIC MAN and angle table WALK, IF 2 (R-Q3), 20 frames.
    static void store_run(Session& s) {
        const std::vector<std::uint8_t> row = encode(SequenceEntry::spst("RUN", "MAN", "WALK", 2));
        s.libraries.store_sequence("RUN", 0x05, {row}, 20);
    }

    // MAN: TORSO (MAN's own), LEG of MAN1 on TORSO's hinge row 3, a label ARMS (R-S1-R-S5).
    static void store_man(Session& s) {
        SpicArray man = SpicArray::create(s.area, "MAN", 6);
        man.set_principal("TORSO");
        man.add_son(SpicArray::principal_row, "LEG", "MAN1", 3);
        man.add_label(SpicArray::principal_row, "ARMS");
        const Bytes item = man.item_bytes();
        s.libraries.store(
            StoreRequest{.index = IndexId::spic,
                         .kind = 0x01,
                         .name = "MAN",
                         .specific = halfwords(get_h(std::span(item).subspan(2, 2)), 2,
                                               get_h(std::span(item).subspan(0, 2)))},
            item);
    }

    // WALK: a segment row LEG (free hinges) and a YAXIS row, two key frames (R-A1, R-A2).
    static void store_walk(Session& s) {
        AngleTable walk = AngleTable::create(s.area, "WALK", 2, 2);
        walk.add_key_frame();
        walk.add_key_frame();
        const int leg = walk.add_row("LEG", true);
        const int y = walk.add_row("YAXIS");
        walk.set_value(leg, 1, 30.0);
        walk.set_value(leg, 2, -15.5);
        walk.set_value(y, 1, 0.25);
        walk.set_value(y, 2, -0.25);
        s.libraries.store(
            StoreRequest{.index = IndexId::angt, .name = "WALK", .specific = halfwords(2, 2)},
            walk.item_bytes());
    }

    // ADDLEG: an SSAP of three rows (layouts.md section 5), 20 frames.
    static void store_addleg(Session& s) {
        const std::vector<std::uint8_t> rows =
            encode(SequenceEntry::ssap("ADDLEG", "RUN", "TORSO", PicName{"MAN1", "LEG"},
                                       SequenceRange{.n0 = 2, .nf = 0, .nc = 3}, 3));
        std::vector<Bytes> split;
        for (std::size_t at = 0; at < rows.size(); at += 20) {
            split.emplace_back(rows.begin() + static_cast<std::ptrdiff_t>(at),
                               rows.begin() + static_cast<std::ptrdiff_t>(at + 20));
        }
        s.libraries.store_sequence("ADDLEG", 0x0C, split, 20);
    }

    // SCENE1: an activity with a continuation row and two camera instructions with a gap
    // between them (R-T4, R-K3).
    static void store_scene1(Session& s) {
        ActivityTable acts = ActivityTable::create(s.area, "SCENE1", 4);
        acts.add(Activity{.name = "WALK1",
                          .cel = 1,
                          .sequence = "RUN",
                          .f0 = 1,
                          .ff = 48,
                          .e0 = {1.0, -2.0, 0.0, 1.0},
                          .ef = {4.0, -2.0, 90.0, 0.5},
                          .cont = Continuation{.mask = {},
                                               .tcc = "PATH1",
                                               .rcc = "",
                                               .scc = "",
                                               .tie_down_x = 0.5,
                                               .tie_down_y = -0.25,
                                               .acc = ""}});
        CameraTable cams = CameraTable::create(s.area, "SCENE1", 6);
        cams.add(CameraInstruction{.name = "HLD1", .f0 = 1, .ff = 24});
        cams.add(CameraInstruction{.name = "ZM1",
                                   .tracked = "WALK1",
                                   .flags = 0,
                                   .f0 = 31,
                                   .ff = 48,
                                   .e0 = {0.0, 0.0, 0.0, 1.0},
                                   .ef = {1.0, 0.5, 0.0, 0.5}});
        s.libraries.store_scene("SCENE1", SceneTables{acts.item_bytes(), cams.item_bytes(),
                                                      (31U << 20) | (3U << 16) | (2U << 13) |
                                                          (11U << 6) | (3U << 3) | 4U});
    }

    // PATH1, a TCC through (0, 0), (1, 0), (3, 1); TURN, an RCC of three steps (R-C1).
    static void store_curves(Session& s) {
        const std::vector<CurvePoint> points{{0.0, 0.0}, {1.0, 0.0}, {3.0, 1.0}};
        ControlPathCurve path = ControlPathCurve::create(s.area, ArrayKind::tcc, "PATH1", points);
        s.libraries.store(
            StoreRequest{
                .index = IndexId::cc, .kind = 0x01, .name = "PATH1", .specific = halfwords(3, 0)},
            path.upic().item_bytes());
        RotationScaleCurve turn = RotationScaleCurve::create(s.area, ArrayKind::rcc, "TURN", 3);
        turn.append(10.0);
        turn.append(15.0);
        turn.append(-5.0);
        s.libraries.store(
            StoreRequest{
                .index = IndexId::cc, .kind = 0x03, .name = "TURN", .specific = halfwords(3, 0)},
            turn.item_bytes());
    }

    // FILM1: SCENE1 twice (the film table of section 10: header and 16-byte rows).
    static void store_film(Session& s) {
        const IndexRow scene = *s.libraries.find(IndexId::scn, "SCENE1");
        Bytes film{0, 2, 0, 2, 0, 16, 0, 0};
        for (int i = 0; i < 2; ++i) {
            Bytes row(16, 0);
            const auto name = c6_name("SCENE1");
            std::copy(name.begin(), name.end(), row.begin());
            put_h(std::span(row).subspan(6, 2), 48);
            put_f(std::span(row).subspan(8, 4), scene.addr);
            put_f(std::span(row).subspan(12, 4), scene.len);
            film.insert(film.end(), row.begin(), row.end());
        }
        s.libraries.store(
            StoreRequest{.index = IndexId::flm, .name = "FILM1", .specific = halfwords(2, 96)},
            film);
    }

    // BALL: an unstructured frame set of two frames (layouts.md section 6, R-Q3 SA).
    static void store_ball(Session& s) {
        std::vector<Bytes> frames;
        for (int k = 1; k <= 2; ++k) {
            UpicArray f = UpicArray::create(s.area, "BALL", "", 2, 1);
            f.add_point(UpicPoint{.x = 0.0, .y = 1.0 * k, .intensity = 0});
            f.add_point(UpicPoint{.x = 1.0, .y = 1.0 * k, .intensity = 1});
            frames.push_back(f.item_bytes());
            s.area.free(f.handle());
        }
        const std::vector<std::uint32_t> lengths{static_cast<std::uint32_t>(frames[0].size()),
                                                 static_cast<std::uint32_t>(frames[1].size())};
        Bytes item = FrameSetDirectory::directory_bytes(FrameSetKind::unstructured, 0, lengths);
        for (const Bytes& f : frames) {
            item.insert(item.end(), f.begin(), f.end());
        }
        s.libraries.store(
            StoreRequest{
                .index = IndexId::upic, .kind = 0x02, .name = "BALL", .specific = halfwords(2, 0)},
            item);
        s.libraries.add_frame_set("BALL", "", false);
    }

    // BMWLKF: a structured frame set (R-Q3 SPSS) of two frames, the first on the shared tree of
    // two KIND X'03' nodes C and D, the second with its own tree of one node.
    static void store_bmwlkf(Session& s) {
        auto tree = [](int nodes) {
            Bytes bytes(16U * static_cast<std::size_t>(nodes + 1), 0);
            bytes[1] = static_cast<std::uint8_t>(nodes + 1); // NA
            bytes[3] = static_cast<std::uint8_t>(nodes + 1); // NU
            for (int r = 2; r <= nodes + 1; ++r) {
                const std::size_t at = 16U * static_cast<std::size_t>(r - 1);
                std::fill_n(bytes.begin() + static_cast<std::ptrdiff_t>(at), 6, 0x40);
                bytes[at] = static_cast<std::uint8_t>(0xC1 + r);                        // C, D
                bytes[at + 7] = static_cast<std::uint8_t>(r == 2 ? 0 : 2);              // FN
                bytes[at + 9] = static_cast<std::uint8_t>(r == 2 && nodes > 1 ? 3 : 0); // SN
                bytes[at + 11] = static_cast<std::uint8_t>(r == 2 ? 0 : 2);             // HFN
                bytes[at + 14] = 0x03;
            }
            return bytes;
        };
        auto upic = [&](int points) {
            UpicArray u =
                UpicArray::create(s.area, "FS", "U", static_cast<std::uint16_t>(points), 1);
            for (int i = 0; i < points; ++i) {
                u.add_point({.x = 0.5 * i, .y = 1.0, .intensity = 1});
            }
            Bytes bytes = u.item_bytes();
            s.area.free(u.handle());
            return bytes;
        };
        auto append = [](Bytes& to, const Bytes& more) {
            to.insert(to.end(), more.begin(), more.end());
        };
        Bytes frame1{0, 0, 0, 2};
        append(frame1, upic(1));
        append(frame1, upic(2));
        Bytes frame2{0, 1, 0, 1};
        append(frame2, tree(1));
        append(frame2, upic(3));
        const std::vector<std::uint32_t> lengths{static_cast<std::uint32_t>(frame1.size()),
                                                 static_cast<std::uint32_t>(frame2.size())};
        Bytes item = FrameSetDirectory::directory_bytes(FrameSetKind::structured, 48, lengths);
        append(item, tree(2));
        append(item, frame1);
        append(item, frame2);
        s.libraries.store(StoreRequest{.index = IndexId::spic,
                                       .kind = 0x02,
                                       .name = "BMWLKF",
                                       .specific = halfwords(2, 0)},
                          item);
        s.libraries.add_frame_set("BMWLKF", "MAN", true);
    }

    // Every kind of item once.
    void store_all() {
        Session s(pack);
        store_leg(s);
        store_run(s);
        store_man(s);
        store_walk(s);
        store_addleg(s);
        store_scene1(s);
        store_curves(s);
        store_film(s);
        store_ball(s);
        store_bmwlkf(s);
    }

    emu::test::ScratchDir dir{"m44_cmd_lib_"};
    std::string pack = (dir / "anim01.2314").string();
};

// Every line but the emulated time, which the drive's timing sets; that line is checked apart.
std::vector<std::string> without_time(const std::string& text) {
    std::vector<std::string> out;
    for (const std::string& line : lines_of(text)) {
        if (line.rfind("READ IN ", 0) != 0) {
            out.push_back(line);
        }
    }
    return out;
}

std::string time_line(const std::string& text) {
    for (const std::string& line : lines_of(text)) {
        if (line.rfind("READ IN ", 0) == 0 || line.rfind("LISTED IN ", 0) == 0) {
            return line;
        }
    }
    return "(no time line)";
}

// R-F3: format allocates the datasets of fig 3.1 (and the project's ANIM.WORK and ANIM.XREF);
// a second format is refused, naming the dataset that is there.
TEST(LibCommand, RF3FormatAllocatesEveryLibraryAndRefusesASecondTime) {
    emu::test::ScratchDir dir("m44_cmd_lib_");
    const std::string pack = (dir / "a.2314").string();
    ASSERT_EQ(pack_init(pack, "ANIM02"), 0);
    const LibRun format = lib({"format", pack});
    ASSERT_EQ(format.code, 0) << format.err;
    for (const char* dsname :
         {"ANIM.UPIC.INDEX", "ANIM.SPIC.INDEX", "ANIM.SEQ.INDEX", "ANIM.ANGT.INDEX",
          "ANIM.SCN.INDEX", "ANIM.CC.INDEX", "ANIM.FLM.INDEX", "ANIM.SEQFS.INDX", "ANIM.UPIC.LIB",
          "ANIM.SPIC.LIB", "ANIM.SEQ.LIB", "ANIM.ANGT.LIB", "ANIM.ACT.LIB", "ANIM.TCC.LIB",
          "ANIM.RSCC.LIB", "ANIM.CIT.LIB", "ANIM.SCNT.LIB", "ANIM.WORK", "ANIM.XREF"}) {
        EXPECT_TRUE(has_line(format.out, std::string("  ") + dsname)) << dsname;
    }
    EXPECT_EQ(lines_of(format.out).front(),
              "m44 lib: the animation libraries formatted on volume ANIM02 (" + pack + "):");
    EXPECT_EQ(lines_of(format.out).back().rfind("FORMATTED IN ", 0), 0U);
    const LibRun again = lib({"format", pack});
    EXPECT_EQ(again.code, 1);
    EXPECT_EQ(again.err, "m44 lib format: dataset ANIM.UPIC.INDEX exists already: the libraries "
                         "are formatted\n");
    // The volume is still a good one for the strict checker.
    testing::internal::CaptureStdout();
    const int checked = front::cli::pack_command(std::vector<std::string>{"check", pack});
    const std::string report = testing::internal::GetCapturedStdout();
    EXPECT_EQ(checked, 0) << report;
}

// R-U1-R-U3 and FMT3: the UPIC's index row field by field, its 70 bytes at the offsets of
// docs/layouts.md section 2, and every row with its role: pivot, hinge, free hinge slot, flesh.
TEST_F(LibCommandTest, RU2DumpOfAUpicShowsTheRowTheBytesAndEveryRowsRole) {
    {
        Session s(pack);
        store_leg(s);
    }
    const LibRun d = lib({"dump", pack, "UPIC", "MAN1.LEG"});
    ASSERT_EQ(d.code, 0) << d.err;
    const std::vector<std::string> expected{
        "ANIM.UPIC.INDEX ROW 1: UPIC MAN1.LEG",
        "  NAME      MAN1",
        "  NAME2     LEG",
        "  KIND      X'01' UPIC",
        "  FLAGS     X'00'",
        "  REFS      0",
        "  ADDR      X'00000000' BLOCK 0 OFFSET 0 OF ANIM.UPIC.LIB (BLOCK 0)",
        "  LEN       70 BYTES",
        "  BYTES 24-31 X'0007000200070003' NU 7, HU 2, NA 7, HA 3",
        "",
        "ITEM: 70 BYTES AT BLOCK 0 OFFSET 0 OF ANIM.UPIC.LIB (BLOCK 0)",
        // Row 1 NA NU HA HU 0; row 2 the pivot (0, 0) I 0; row 3 the hinge (0, -2) I 1 ...
        "000000  00070007 00030002 00000000 00000000  *................*",
        // ... row 4 the free slot; row 5 (-0.5, 0) = X'C0800000', 0 ...
        "000016  00000000 00000000 C1200000 00010000  *........A.......*",
        "000032  00000000 00000000 C0800000 00000000  *........{.......*",
        // ... row 6 (0.5, -4) I 1, row 7 (0.1 rounded = X'4019999A', 0.25) I 0.
        "000048  00014080 0000C140 00000001 4019999A  *.. ...A .... .r.*",
        "000064  40400000 0000                        *  ....*",
        "",
        "UPIC MAN1.LEG (docs/layouts.md section 2)",
        "HEADER  NA 7  NU 7  HA 3  HU 2  HALFWORD 5 0",
        "POINTS 5 OF 5 ALLOWED, HINGES 2 OF 3, FLESH POINTS 3",
        "ROW  ROLE                   X     Y  I  MEANING",
        "  2  PIVOT                  0     0  0  NOT SHOWN",
        "  3  HINGE (ATTACHMENT)     0    -2  1  SHOWN",
        "  4  FREE HINGE SLOT        0     0  0  NOT DRAWN",
        "  5  FLESH               -0.5     0  1  BEAM OFF (FIRST FLESH POINT)",
        "  6  FLESH                0.5    -4  1  BEAM ON",
        "  7  FLESH                0.1  0.25  0  BEAM OFF",
    };
    EXPECT_EQ(without_time(d.out), expected);
    // R-Q2: one index search (block 0, read again by the fetch) and the one block of the item.
    EXPECT_EQ(time_line(d.out).find("2 INDEX BLOCK(S), 1 LIBRARY BLOCK(S)") != std::string::npos,
              true)
        << time_line(d.out);
    // The A part alone finds the only UPIC of MAN1.
    const LibRun bare = lib({"dump", pack, "UPIC", "MAN1"});
    EXPECT_EQ(bare.code, 0) << bare.err;
    EXPECT_EQ(without_time(bare.out), expected);
}

// R-Q2, R-Q3: a one-row SPST entry and a three-row SSAP entry: the row read from ANIM.SEQ.LIB
// (one block), the code word, P and each slot by the form its code gives it (section 5).
TEST_F(LibCommandTest, RQ3DumpOfASequenceShowsCodePAndSlots) {
    {
        Session s(pack);
        store_run(s);
        store_addleg(s);
    }
    const LibRun run = lib({"dump", pack, "SEQ", "RUN"});
    ASSERT_EQ(run.code, 0) << run.err;
    const std::vector<std::string> expected{
        "ANIM.SEQ.INDEX ROW 1: SEQUENCE RUN",
        "  NAME      RUN",
        "  NAME2     (blank)",
        "  KIND      X'05' SPST",
        "  FLAGS     X'00'",
        "  REFS      0",
        "  ADDR      X'00000000' ROW 0 OF ANIM.SEQ.LIB (BLOCK 0, ROW 0 IN IT)",
        "  LEN       1 ROW(S)",
        "  BYTES 24-31 X'0014000000000000' FRAMES 20",
        "",
        "ENTRY: 1 ROW(S) OF 20 BYTES FROM ANIM.SEQ.LIB BLOCK 0",
        // NAME RUN, CODE X'05', P 2, S1 MAN, S2 WALK.
        "000000  D9E4D540 40400502 D4C1D540 4040E6C1  *RUN   ..MAN   WA*",
        "000016  D3D24040                             *LK  *",
        "",
        "SEQUENCE RUN (docs/layouts.md section 5)",
        "ROW 1  PRIMARY  NAME RUN  CODE X'05' SPST  P IF 2: 2 FRAME(S) INSERTED BETWEEN EACH PAIR"
        "  SLOTS S1-S2",
        "SLOT  FORM  MEANING      VALUE",
        "S1    NAME  SPIC         MAN",
        "S2    NAME  ANGLE TABLE  WALK",
    };
    EXPECT_EQ(without_time(run.out), expected);
    EXPECT_NE(time_line(run.out).find(" 1 LIBRARY BLOCK(S)"), std::string::npos)
        << time_line(run.out);
    const LibRun addleg = lib({"dump", pack, "SEQ", "ADDLEG"});
    ASSERT_EQ(addleg.code, 0) << addleg.err;
    const std::vector<std::string> decoded{
        "SEQUENCE ADDLEG (docs/layouts.md section 5)",
        "ROW 1  PRIMARY  NAME ADDLEG  CODE X'0C' SSAP  P 0  SLOTS S1-S2",
        "ROW 2  CONTINUATION  ORD 1  SLOTS S3-S5",
        "ROW 3  CONTINUATION  ORD 2  SLOTS S6-S8",
        "SLOT   FORM    MEANING                          VALUE",
        "S1     NAME    SEQUENCE                         RUN",
        "S2     NAME    NODE X (FATHER OF THE ADDITION)  TORSO",
        "S3-S4  PIC     PICTURE ADDED                    MAN1.LEG",
        "S5     FRAMES  FRAMES                           N0 2, NF 0 = MAX(N), NC 3",
        "S6     HINGE   HINGE OF X'S UPIC                ROW 3",
        "S7     -       (unused)                         (blank)",
        "S8     -       (unused)                         (blank)",
    };
    EXPECT_EQ(lines_from(addleg.out, decoded.front(), decoded.size()), decoded);
    // The continuation rows: X'FF', ORD, then the slots (section 5).
    EXPECT_TRUE(
        has_line(addleg.out, "000016  D9E2D640 FF01D4C1 D5F14040 D3C5C740  *RSO ..MAN1  LEG *"))
        << addleg.out;
}

// FMT3, FMT7, FMT11, FMT15, FMT20 and the frame sets: each index listed with its screen's
// columns, REFS (R-S7, R-F4), LEN and ADDR; the listing ends with its emulated time.
TEST_F(LibCommandTest, RF4LsListsEveryIndexAsItsScreenDoes) {
    store_all();
    const LibRun ls = lib({"ls", pack});
    ASSERT_EQ(ls.code, 0) << ls.err;
    const std::vector<std::string> upic{
        "UPIC.LIB LIST (FMT3), ANIM.UPIC.INDEX",
        "ROW  NAME      KIND       #PTS  #HINGES  #FRAMES  REFS  LEN  ADDR BLK/OFF  FLAGS",
        "  1  MAN1.LEG  UPIC          5        2        -     0   70           0/0  -",
        "  2  BALL      FRAME SET     -        -        2     1   96          0/70  -",
        "2 ITEM(S)",
    };
    EXPECT_EQ(lines_from(ls.out, upic.front(), upic.size()), upic);
    const std::vector<std::string> seq{
        "SEQ.LIB LIST (FMT11), ANIM.SEQ.INDEX",
        "ROW  NAME    TYPE  #FRAMES  REFS  ROWS  ADDR BLK/ROW  FLAGS",
        "  1  RUN     SPST       20     0     1           0/0  -",
        "  2  ADDLEG  SSAP       20     0     3           0/1  -",
        "2 ITEM(S)",
    };
    EXPECT_EQ(lines_from(ls.out, seq.front(), seq.size()), seq);
    const std::vector<std::string> spic{
        "SPIC.LIB LIST (FMT7), ANIM.SPIC.INDEX",
        "ROW  NAME    KIND       #ROWS  #NODES  #FRAMES  REFS  LEN  ADDR BLK/OFF  FLAGS",
        "  1  MAN     SPIC           5       2        -     0   80           0/0  -",
        "  2  BMWLKF  FRAME SET      -       -        2     1  224          0/80  -",
    };
    EXPECT_EQ(lines_from(ls.out, spic.front(), spic.size()), spic);
    EXPECT_TRUE(has_line(ls.out, "  1  WALK      2      2     0   40           0/0  -"));
    EXPECT_TRUE(has_line(ls.out, "  1  PATH1  TCC      3  TCC.LIB      0   40           0/0  -"));
    EXPECT_TRUE(has_line(ls.out, "  2  TURN   RCC      3  RSCC.LIB     0   20           0/0  -"));
    // FMT15 with the fullword of codes decoded (section 11): July 1972, tape ANIM03, two copies,
    // 55 s (code 11), output under 5 min, creation under 2 h.
    EXPECT_TRUE(has_line(ls.out,
                         "  1  SCENE1      2      4          0/0          0/0     0  -      "
                         "DONE 1972-07 TAPE ANIM03 COPIES 2 LENGTH <=55S CPU OUT <5M CPU ALL <2H"))
        << ls.out;
    // FMT20: FLM.LIB NAMES with the SCENES CONTAINED, read from the film table.
    const std::vector<std::string> flm{
        "ROW  NAME   #SCENES  #FRAMES  REFS  LEN  ADDR BLK/OFF  FLAGS  CODES",
        "  1  FILM1        2       96     0   40           0/0  -      -",
        "      SCENES CONTAINED: SCENE1 SCENE1",
    };
    EXPECT_EQ(lines_from(ls.out, flm.front(), flm.size()), flm);
    const std::vector<std::string> seqfs{
        "ROW  NAME    BASE SPIC  KIND  #FRAMES  REFS  LEN  ITEM              FLAGS",
        "  1  BALL    -          U           2     0   96  UPIC.INDEX ROW 2  -",
        "  2  BMWLKF  MAN        S           2     0  224  SPIC.INDEX ROW 2  -",
    };
    EXPECT_EQ(lines_from(ls.out, seqfs.front(), seqfs.size()), seqfs);
    const std::string time = lines_of(ls.out).back();
    EXPECT_EQ(time.rfind("LISTED IN ", 0), 0U) << time;
    // Eight indexes of one block each, then for FMT20's scene names one search of FLM.INDEX and
    // the one SCNT.LIB block of the film table (R-Q2).
    EXPECT_NE(time.find("OF EMULATED TIME: 9 INDEX BLOCK(S) READ, 1 LIBRARY BLOCK(S) READ"),
              std::string::npos)
        << time;
    // One library alone, named in any case.
    const LibRun one = lib({"ls", pack, "seq"});
    ASSERT_EQ(one.code, 0) << one.err;
    EXPECT_EQ(lines_from(one.out, seq.front(), seq.size()), seq);
    EXPECT_EQ(one.out.find("UPIC.LIB LIST"), std::string::npos);
}

// Sections 3, 4, 6-10: the other items decoded row by row from core.
TEST_F(LibCommandTest, RS3DumpDecodesEveryKindOfItem) {
    store_all();
    auto dump = [&](const std::string& library, const std::string& name) {
        const LibRun d = lib({"dump", pack, library, name});
        EXPECT_EQ(d.code, 0) << library << " " << name << ": " << d.err;
        return d.out;
    };
    // R-S3: N FN SN HFN BN, KIND and AREF; the prefix row holding MAN1 (section 3).
    const std::string man = dump("SPIC", "MAN");
    const std::vector<std::string> spic_rows{
        "ROW  KIND    N      FN  SN  HFN  BN  AREF  UPIC A.B",
        "  2  UPIC    TORSO   0   4    0   0     0  MAN.TORSO",
        "  3  PREFIX  MAN1    0   0    0   0     0  -",
        "  4  UPIC    LEG     2   0    3   5     3  MAN1.LEG",
        "  5  LABEL   ARMS    2   0    0   0     0  -",
        "TREE (PRINCIPAL NODE FIRST; HFN IS THE FATHER'S HINGE ROW)",
        "  MAN.TORSO",
        "    MAN1.LEG (HFN 3)",
        "    *ARMS",
    };
    EXPECT_EQ(lines_from(man, spic_rows.front(), spic_rows.size()), spic_rows);
    // R-A1, R-A2: a segment row with its hinge state, a reserved row, a value per key frame.
    const std::string walk = dump("ANGT", "WALK");
    EXPECT_TRUE(has_line(walk, "  1  LEG    SEGMENT     FREE     30  -15.5")) << walk;
    EXPECT_TRUE(has_line(walk, "  2  YAXIS  YAXIS (DY)  -      0.25  -0.25")) << walk;
    // R-T4, R-K3: the activity's continuation row, the camera table's two vacant gap rows.
    const std::string scene = dump("SCN", "SCENE1");
    EXPECT_TRUE(has_line(scene, "ROW 1  ACTIVITY WALK1  CEL 1  SEQUENCE RUN  F0 1  FF 48  CONT 2"));
    EXPECT_TRUE(has_line(scene, "       EF  DX 4  DY -2  DTHETA 90  S 0.5"));
    EXPECT_TRUE(
        has_line(scene, "ROW 2  *CONT  TCC PATH1  RCC -  SCC -  TIE-DOWN X 0.5 Y -0.25  ACC -"));
    EXPECT_TRUE(has_line(scene, "ROW 2  VACANT (GAP)  F0 25  FF 30"));
    EXPECT_TRUE(has_line(scene, "ROW 3  VACANT (GAP)  F0 25  FF 30"));
    EXPECT_TRUE(
        has_line(scene, "ROW 4  INSTRUCTION ZM1  TRACKED WALK1  FLAGS X'00'  F0 31  FF 48  CONT 0"))
        << scene;
    // R-C1: P1 in the pivot row, then the differences and the points they sum to.
    const std::string path = dump("CC", "PATH1");
    EXPECT_TRUE(has_line(path, "  4  DP2         2  1  1  P3     3  1")) << path;
    const std::string turn = dump("CC", "TURN");
    EXPECT_TRUE(has_line(turn, "3         -5                   20")) << turn;
    // R-F2: the film table's rows.
    const std::string film = dump("FLM", "FILM1");
    EXPECT_TRUE(has_line(film, "  2  SCENE1          48  2 S 0 FR          0/0          0/0"));
    EXPECT_TRUE(has_line(film, "TOTAL 96 FRAMES, 4 S 0 FR")) << film;
    // Section 6: an unstructured set through SEQFS.INDX and its UPIC.INDEX row; a structured
    // set's shared tree, and a frame with a tree of its own.
    const std::string ball = dump("SEQFS", "BALL");
    EXPECT_TRUE(has_line(ball, "ANIM.UPIC.INDEX ROW 2: FRAME SET BALL"));
    // R-S7: the item's REFS and who they are, from ANIM.XREF.
    EXPECT_TRUE(has_line(ball, "  REFS      1, USED BY FRAME SET BALL")) << ball;
    EXPECT_TRUE(has_line(ball, "DIRECTORY  NF 2  KIND 1 UNSTRUCTURED  LEN 96"));
    EXPECT_TRUE(has_line(ball, "  3  FLESH  0  2  0  BEAM OFF (FIRST FLESH POINT)")) << ball;
    const std::string bmwlkf = dump("SEQFS", "BMWLKF.MAN");
    EXPECT_TRUE(has_line(bmwlkf, "FRAME HEADER  TREE 1 (ITS OWN TREE FOLLOWS)  NUP 1"));
    EXPECT_TRUE(has_line(bmwlkf, "UPIC 2 OF 2: BMWLKF.D"));
    EXPECT_TRUE(has_line(bmwlkf, "  5  FLESH    1  1  1  BEAM ON")) << bmwlkf;
    // The only frame set of that name (found by a scan of the index: one block more).
    EXPECT_EQ(without_time(dump("SEQFS", "BMWLKF")), without_time(bmwlkf));
}

// A bad item is refused with the view's own InputError (exit 1) after its row and its bytes;
// nothing of a decoding is printed.
TEST_F(LibCommandTest, ABadItemIsRefusedWithTheViewsMessage) {
    {
        Session s(pack);
        UpicArray bad = UpicArray::create(s.area, "MAN1", "BAD", 1, 1);
        Bytes bytes = bad.item_bytes();
        bytes[9] = 7; // the fifth halfword of the header, "not used", must be zero
        s.libraries.store(StoreRequest{.index = IndexId::upic, .name = "MAN1", .name2 = "BAD"},
                          bytes);
    }
    const LibRun d = lib({"dump", pack, "UPIC", "MAN1.BAD"});
    EXPECT_EQ(d.code, 1);
    EXPECT_EQ(d.err, "m44 lib dump: UPIC MAN1.BAD: header, halfword 5: not zero\n");
    EXPECT_TRUE(has_line(d.out, "000000  00030002 00010001 00070000 00000000  *................*"))
        << d.out;
    EXPECT_EQ(d.out.find("ROW  ROLE"), std::string::npos);
}

// R-S7, "items can be put on tape": the row stays, flagged X'40' with the tape and file in
// ADDR; ls shows it, dump shows the row and then refuses, naming the tape.
TEST_F(LibCommandTest, RS7AnItemOnTapeIsListedAndItsDumpNamesTheTape) {
    const std::string reel = (dir / "anim03.aws").string();
    testing::internal::CaptureStdout();
    ASSERT_EQ(front::cli::tape_command(std::vector<std::string>{"init", reel, "ANIM03"}), 0);
    testing::internal::GetCapturedStdout();
    {
        Session s(pack);
        store_walk(s);
        s.t.machine->tape(0).mount(reel, true);
        s.libraries.put_on_tape(ItemRef{IndexId::angt, "WALK", ""}, 0);
    }
    const LibRun ls = lib({"ls", pack, "ANGT"});
    ASSERT_EQ(ls.code, 0) << ls.err;
    EXPECT_TRUE(has_line(ls.out, "  1  WALK      2      2     0   40          TAPE  ON TAPE ANIM03 "
                                 "FILE 1"))
        << ls.out;
    const LibRun d = lib({"dump", pack, "ANGT", "WALK"});
    EXPECT_EQ(d.code, 1);
    EXPECT_TRUE(has_line(d.out, "  FLAGS     X'40' ON TAPE ANIM03 FILE 1")) << d.out;
    EXPECT_TRUE(has_line(d.out, "  ADDR      X'00030001' TAPE ANIM03 FILE 1")) << d.out;
    EXPECT_EQ(d.err, "m44 lib dump: ANGLE TABLE WALK IS ON TAPE ANIM03 (FILE 1) ONLY: READ IT "
                     "BACK FROM TAPE FIRST\n");
}

// The bad inputs of the command line: one line naming the thing, exit 1; usage errors exit 2.
TEST_F(LibCommandTest, BadInputsAreOneLineNamingTheThing) {
    {
        Session s(pack);
        store_leg(s);
        UpicArray arm = UpicArray::create(s.area, "MAN1", "ARM", 1, 1);
        s.libraries.store(StoreRequest{.index = IndexId::upic, .name = "MAN1", .name2 = "ARM"},
                          arm.item_bytes());
    }
    const std::string missing = (dir / "none.2314").string();
    LibRun r = lib({"ls", missing});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "m44 lib ls: 2314 pack '" + missing + "': no such file\n");
    const std::string blank = (dir / "blank.2314").string();
    { (void)dev::CkdImage::create(blank); }
    r = lib({"ls", blank});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("pack " + blank + " holds no OS/360 volume"), std::string::npos) << r.err;
    const std::string bare = (dir / "bare.2314").string();
    ASSERT_EQ(pack_init(bare, "BARE01"), 0);
    r = lib({"dump", bare, "UPIC", "MAN1.LEG"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err,
              "m44 lib dump: PACK " + bare + " HOLDS NO ANIMATION LIBRARIES: RUN m44 lib format\n");
    r = lib({"ls", pack, "PICS"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "m44 lib ls: unknown library 'PICS': give UPIC, SPIC, SEQ, ANGT, CC, SCN, "
                     "FLM or SEQFS\n");
    r = lib({"dump", pack, "UPIC", "MAN1.HEAD"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "m44 lib dump: UPIC MAN1.HEAD is not in ANIM.UPIC.INDEX\n");
    r = lib({"dump", pack, "SEQ", "RUN"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "m44 lib dump: SEQUENCE RUN is not in ANIM.SEQ.INDEX\n");
    r = lib({"dump", pack, "UPIC", "MAN1"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "m44 lib dump: UPIC MAN1 is ambiguous in ANIM.UPIC.INDEX: give one of "
                     "MAN1.LEG, MAN1.ARM\n");
    r = lib({"dump", pack, "SEQ", "RUN.X"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "m44 lib dump: 'RUN.X': a SEQ name has no .B part\n");
    r = lib({"dump", pack, "UPIC", "MAN1.LONGNAME"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("LONGNAME IS LONGER THAN 6 CHARACTERS"), std::string::npos) << r.err;
    for (const std::vector<std::string>& usage : {std::vector<std::string>{},
                                                  {"ls"},
                                                  {"dump", pack, "UPIC"},
                                                  {"format"},
                                                  {"erase", pack},
                                                  {"ls", pack, "--all"}}) {
        r = lib(usage);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find("usage: m44 lib format PACK"), std::string::npos) << r.err;
    }
}

} // namespace
} // namespace anim
