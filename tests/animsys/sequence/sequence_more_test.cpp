// More tests of the sequence interpreter (animsys/sequence/sequence_frames.h), the paths the
// first tests left out: thesis chapter 3 section C (R-Q3 SPSS, SPSB, SSAP, SSRP; R-A6) and
// docs/layouts.md sections 5 and 6. Structured frame sets are made by converting sequences
// (R-Q4, animsys/sequence/convert.h). The shipped deck tapes/decks/manwoman.deck is loaded onto
// a formatted 2314 pack; every point is read back from emulated core.
#include "animsys/batch/deck_loader.h"
#include "animsys/batch/deck_sequences.h"
#include "animsys/core/angle_table.h"
#include "animsys/core/upic_array.h"
#include "animsys/library/libraries.h"
#include "animsys/sequence/convert.h"
#include "animsys/sequence/sequence_frames.h"
#include "animsys/sequence/sequence_kinds.h"
#include "emulator/core/error.h"
#include "emulator/dasd/image_volume_store.h"
#include "tests/support/animsys_area.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/shipped_deck.h"
#include "tests/support/test_installation.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace anim {
namespace {

class MoreFramesTest : public ::testing::Test {
protected:
    MoreFramesTest() {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        lib.format(LibrarySpace{.library_tracks = 20, .library_secondary = 20});
        (void)batch::load_deck(*t.machine, area, lib, test::shipped_deck());
    }

    void store(const SequenceEntry& e) {
        const std::vector<std::uint8_t> bytes = encode(e);
        std::vector<Bytes> rows;
        for (std::size_t at = 0; at < bytes.size(); at += sequence_row_bytes) {
            rows.emplace_back(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                              bytes.begin() + static_cast<std::ptrdiff_t>(at + sequence_row_bytes));
        }
        lib.store_sequence(e.name, static_cast<std::uint8_t>(e.code), rows, 0);
    }
    UpicPoint point(const SequenceFrame& f, const std::string& b, int row) {
        for (const PicturePart& p : f.picture.parts) {
            if (p.b == b) {
                return UpicArray(area, p.handle).point(row);
            }
        }
        ADD_FAILURE() << "no part " << b;
        return {};
    }
    bool has_part(const SequenceFrame& f, const std::string& b) {
        for (const PicturePart& p : f.picture.parts) {
            if (p.b == b) {
                return true;
            }
        }
        return false;
    }
    std::string error_of(const std::string& sequence, int k = 0) {
        try {
            SequenceFrames s(area, lib, sequence);
            if (k > 0) {
                free_picture(area, s.frame(k, "F").picture);
            }
        } catch (const emu::InputError& e) {
            return e.what();
        }
        return "(nothing thrown)";
    }
    // A coordinate read from core: every short HFP value converts to a double exactly, so two
    // equal doubles are the same short HFP bits.
    static double bits(double v) { return v; }

    emu::test::ScratchDir dir{"m44_more_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries lib{*t.machine, services, 0};
    ArrayArea area{t.machine->supervisor()};
};

constexpr double hfp = 1e-5; // short HFP precision, inches

// R-Q3 SPSS on a structured frame set (a converted SSS of RUN), with IF 1: the in-between of
// two stored frames is their mid-point, and a stored frame comes back as stored.
TEST_F(MoreFramesTest, RQ3SpssOnAStructuredFrameSetWithAnInterpolationFactor) {
    store(SequenceEntry::sss("SR", "RUN", {.n0 = 1, .nf = 5, .nc = 1}, 0));
    (void)convert_to_primary(area, lib, "SR", "SRF");
    store(SequenceEntry::spss("SPI", "SRF", "MAN", 1));
    SequenceFrames spi(area, lib, "SPI");
    EXPECT_EQ(spi.code(), SequenceCode::SPSS);
    EXPECT_TRUE(spi.structured());
    ASSERT_EQ(spi.frame_count(), 9); // 5 frames, one in-between in each of the 4 gaps
    SequenceFrames sr(area, lib, "SR");
    const SequenceFrame a = sr.frame(2, "A");
    const SequenceFrame b = sr.frame(3, "B");
    const SequenceFrame m = spi.frame(4, "M"); // between stored frames 2 and 3
    EXPECT_EQ(m.how, "IN-BETWEEN 1 OF 1, FRAMES 2-3");
    EXPECT_EQ(m.picture.parts.size(), 16U);
    for (const std::string part : {"TRUNK", "LHAND", "RFOOT"}) {
        const UpicPoint p = point(a, part, 5);
        const UpicPoint q = point(b, part, 5);
        EXPECT_NEAR(point(m, part, 5).x, (p.x + q.x) / 2, hfp) << part;
        EXPECT_NEAR(point(m, part, 5).y, (p.y + q.y) / 2, hfp) << part;
    }
    const SequenceFrame s = spi.frame(5, "S"); // stored frame 3 itself
    EXPECT_EQ(s.how.rfind("FRAME 3", 0), 0U) << s.how;
    EXPECT_EQ(bits(point(s, "LFOOT", 4).x), bits(point(b, "LFOOT", 4).x));
    EXPECT_EQ(bits(point(s, "LFOOT", 4).y), bits(point(b, "LFOOT", 4).y));
    for (const SequenceFrame* f : {&a, &b, &m, &s}) {
        free_picture(area, f->picture);
    }
}

// R-Q3 SPSS over frames with their own tree (an SSDP over frames 2-3 converted): frames of two
// structures; an in-between across the change of structure is refused, naming the frame.
TEST_F(MoreFramesTest, RQ3SpssFramesOfTwoStructures) {
    store(SequenceEntry::ssdp("DP", "RUN", "LUPARM", {.n0 = 2, .nf = 3, .nc = 1}));
    (void)convert_to_primary(area, lib, "DP");
    SequenceFrames dp(area, lib, "DP");
    const SequenceFrame f1 = dp.frame(1, "F");
    const SequenceFrame f2 = dp.frame(2, "G");
    EXPECT_EQ(f1.picture.parts.size(), 16U);
    EXPECT_EQ(f2.picture.parts.size(), 13U);
    EXPECT_TRUE(has_part(f1, "LLOARM"));
    EXPECT_FALSE(has_part(f2, "LLOARM"));
    // The frame's own tree is read with it: its parts are numbered by that tree's rows.
    EXPECT_EQ(f2.picture.parts[3].b, "RUPARM");
    EXPECT_EQ(f2.picture.parts[3].node_row, 5);
    EXPECT_EQ(f1.picture.parts[3].node_row, 5); // LUPARM in the shared tree
    EXPECT_EQ(f1.picture.parts[3].b, "LUPARM");
    free_picture(area, f1.picture);
    free_picture(area, f2.picture);
    store(SequenceEntry::spss("DPI", "DP", "MAN", 1));
    const std::string e = error_of("DPI", 2);
    EXPECT_EQ(e.rfind("SEQUENCE DPI (SEQ.LIB ROW ", 0), 0U) << e;
    EXPECT_NE(e.find("FRAME 2: "), std::string::npos) << e;
    SequenceFrames dpi(area, lib, "DPI");
    const SequenceFrame g = dpi.frame(4, "F"); // between frames 2 and 3: one structure
    EXPECT_EQ(g.picture.parts.size(), 13U);
    free_picture(area, g.picture);
}

// R-Q3 SPSB on a structured frame set (RUN converted): key frames from the set, in-betweens by
// points from them and by angles from the table, each the same as the SPST's.
TEST_F(MoreFramesTest, RQ3SpsbOnAStructuredFrameSetMatchesTheSpst) {
    store(SequenceEntry::spst("RUN2", "MAN", "RUNA", 3));
    (void)convert_to_primary(area, lib, "RUN", "RUNF");
    for (const InbetweenMethod method : {InbetweenMethod::points, InbetweenMethod::angles}) {
        SequenceFrames spsb(area, lib, "RUN", method);
        SequenceFrames spst(area, lib, "RUN2", method);
        EXPECT_EQ(spsb.code(), SequenceCode::SPSB);
        ASSERT_EQ(spsb.frame_count(), 21);
        for (const int k : {1, 3, 9, 20}) {
            const SequenceFrame a = spsb.frame(k, "A");
            const SequenceFrame b = spst.frame(k, "B");
            ASSERT_EQ(a.picture.parts.size(), b.picture.parts.size());
            for (std::size_t p = 0; p < a.picture.parts.size(); ++p) {
                const UpicArray ua(area, a.picture.parts[p].handle);
                const UpicArray ub(area, b.picture.parts[p].handle);
                for (int r = 2; r <= ua.rows_used(); ++r) {
                    EXPECT_EQ(bits(ua.point(r).x), bits(ub.point(r).x)) << k << " " << r;
                    EXPECT_EQ(bits(ua.point(r).y), bits(ub.point(r).y)) << k << " " << r;
                }
            }
            if (k == 9) {
                EXPECT_EQ(a.how.rfind("KEY FRAME 3", 0), 0U) << a.how;
            }
            free_picture(area, a.picture);
            free_picture(area, b.picture);
        }
    }
}

// R-A6: a table none of whose rows names a sub-picture of the SPIC is refused.
TEST_F(MoreFramesTest, RA6NoRowOfTheAngleTableMatchesTheSpic) {
    AngleTable odd = AngleTable::create(area, "ODD", 2, 2);
    (void)odd.add_key_frame();
    (void)odd.add_key_frame();
    const int tail = odd.add_row("TAIL");
    odd.set_value(tail, 2, 30.0);
    const int fin = odd.add_row("FIN");
    odd.set_value(fin, 1, 10.0);
    lib.store({.index = IndexId::angt, .kind = 0x01, .name = "ODD"}, odd.item_bytes());
    area.free(odd.handle());
    store(SequenceEntry::spst("ODDS", "MAN", "ODD", 0));
    const AreaUsage before = area.usage();
    const std::string e = error_of("ODDS");
    EXPECT_NE(e.find("SEQUENCE ODDS (SEQ.LIB ROW "), std::string::npos) << e;
    EXPECT_NE(e.find("NO ROW OF ANGLE TABLE ODD NAMES A SUB-PICTURE OF SPIC MAN"),
              std::string::npos)
        << e;
    EXPECT_EQ(area.usage().in_use, before.in_use);
}

// R-Q3 SSRP, fig 3.16: RUN's LUPARM branch replaced by WOMAN's LUPARM, node alone (bits X'01')
// or with its branch (X'01' + X'02', "take the branch Y"); a SPIC as the replacement.
TEST_F(MoreFramesTest, RQ3SsrpTakeBranchYBit) {
    store(SequenceEntry::ssrp("RPN", "RUN", "LUPARM", {"WOMAN", ""}, {}, "LUPARM", 0,
                              ssrp_replace_branch_x));
    store(SequenceEntry::ssrp("RPB", "RUN", "LUPARM", {"WOMAN", ""}, {}, "LUPARM", 0,
                              ssrp_replace_branch_x | ssrp_take_branch_y));
    SequenceFrames rpn(area, lib, "RPN");
    SequenceFrames rpb(area, lib, "RPB");
    SequenceFrames run(area, lib, "RUN");
    const SequenceFrame n = rpn.frame(5, "N");
    const SequenceFrame b = rpb.frame(5, "B");
    const SequenceFrame r = run.frame(5, "R");
    EXPECT_EQ(n.picture.parts.size(), 14U); // LUPARM alone for the branch of 3
    EXPECT_FALSE(has_part(n, "LLOARM"));
    EXPECT_EQ(b.picture.parts.size(), 16U); // WOMAN's LUPARM, LLOARM, LHAND
    EXPECT_TRUE(has_part(b, "LLOARM"));
    EXPECT_TRUE(has_part(b, "LHAND"));
    // The replacement's pivot lies on the hinge LUPARM hung on (TRUNK row 4; X's HFN kept).
    for (const SequenceFrame* f : {&n, &b}) {
        EXPECT_NEAR(point(*f, "LUPARM", 2).x, point(*f, "TRUNK", 4).x, hfp);
        EXPECT_NEAR(point(*f, "LUPARM", 2).y, point(*f, "TRUNK", 4).y, hfp);
    }
    // WOMAN's branch, as she stands (not RUN's pose): her hand hangs where her arm puts it.
    EXPECT_NEAR(point(b, "LHAND", 5).x - point(r, "LHAND", 5).x, -0.592409, hfp);
    EXPECT_NEAR(point(b, "LHAND", 5).y - point(r, "LHAND", 5).y, -0.308247, hfp);
    for (const SequenceFrame* f : {&n, &b, &r}) {
        free_picture(area, f->picture);
    }
}

// R-Q3 SSAP, fig 3.15, with a SPIC as the added picture: CANE (STICK with HOOK on its hinge 3)
// added to RHAND at its pivot; its rows keep their tree.
TEST_F(MoreFramesTest, RQ3SsapWithASpicAsTheAddedPicture) {
    UpicArray stick = UpicArray::create(area, "CANE", "STICK", 2, 2);
    stick.set_point(2, {.x = 3.0, .y = 0.0, .intensity = 0});
    (void)stick.add_hinge({.x = 3.0, .y = -2.0, .intensity = 0});
    (void)stick.add_point({.x = 3.0, .y = 0.0, .intensity = 0});
    (void)stick.add_point({.x = 3.0, .y = -2.0, .intensity = 1});
    lib.store({.index = IndexId::upic, .kind = 0x01, .name = "CANE", .name2 = "STICK"},
              stick.item_bytes());
    area.free(stick.handle());
    UpicArray hook = UpicArray::create(area, "CANE", "HOOK", 2, 1);
    hook.set_point(2, {.x = 3.0, .y = -2.0, .intensity = 0});
    (void)hook.add_point({.x = 3.0, .y = -2.0, .intensity = 0});
    (void)hook.add_point({.x = 3.5, .y = -2.2, .intensity = 1});
    lib.store({.index = IndexId::upic, .kind = 0x01, .name = "CANE", .name2 = "HOOK"},
              hook.item_bytes());
    area.free(hook.handle());
    SpicArray cane = SpicArray::create(area, "CANE", 4);
    cane.set_principal("STICK");
    (void)cane.add_son(SpicArray::principal_row, "HOOK", "", 3);
    lib.store({.index = IndexId::spic, .kind = 0x01, .name = "CANE"}, cane.item_bytes());
    cane.free_arrays();

    store(SequenceEntry::ssap("APC", "RUN", "RHAND", {"CANE", ""}, {.n0 = 3, .nf = 4}, 2));
    SequenceFrames apc(area, lib, "APC");
    const SequenceFrame f = apc.frame(3, "F");
    ASSERT_EQ(f.picture.parts.size(), 18U);
    EXPECT_NEAR(point(f, "STICK", 2).x, point(f, "RHAND", 2).x, hfp);
    EXPECT_NEAR(point(f, "STICK", 2).y, point(f, "RHAND", 2).y, hfp);
    // HOOK moved with STICK: its pivot still on STICK's hinge 3.
    EXPECT_NEAR(point(f, "HOOK", 2).x, point(f, "STICK", 3).x, hfp);
    EXPECT_NEAR(point(f, "HOOK", 2).y, point(f, "STICK", 3).y, hfp);
    EXPECT_NEAR(point(f, "STICK", 5).y - point(f, "STICK", 4).y, -2.0, hfp);
    free_picture(area, f.picture);
    const SequenceFrame g = apc.frame(5, "G"); // past the range: RUN's frame
    EXPECT_EQ(g.picture.parts.size(), 16U);
    free_picture(area, g.picture);
}

// R-Q3: every code has one interpreter descriptor and one deck descriptor, each its own; the
// deck's list of codes is the table's order.
TEST(SequenceKinds, RQ3EveryCodeHasOneInterpreterAndOneDeckDescriptor) {
    std::size_t interpreter = 0;
    for (const auto group :
         {seq::primary_kinds(), seq::secondary_kinds(), seq::structural_kinds()}) {
        interpreter += group.size();
    }
    std::size_t deck = 0;
    for (const auto group :
         {batch::detail::primary_sequence_cards(), batch::detail::secondary_sequence_cards()}) {
        deck += group.size();
    }
    EXPECT_EQ(interpreter, 15U);
    EXPECT_EQ(deck, 15U);
    for (int c = 0x01; c <= 0x0F; ++c) {
        const auto code = static_cast<SequenceCode>(c);
        SCOPED_TRACE(std::string(sequence_mnemonic(code)));
        EXPECT_EQ(seq::kind_of(code).code, code);
        EXPECT_EQ(batch::detail::sequence_card(code).code, code);
        const bool primary = c <= 0x06;
        const seq::ConvertAs as = seq::kind_of(code).convert;
        EXPECT_EQ(as, code == SequenceCode::SPST ? seq::ConvertAs::key_frames
                      : primary                  ? seq::ConvertAs::refused
                                                 : seq::ConvertAs::frame_set);
    }
    EXPECT_EQ(batch::detail::sequence_mnemonics(),
              "SA SL SM SPSS SPST SPSB SSS CSN CSC CSV SSDP SSAP SSRP SSRS SSAS");
}

} // namespace
} // namespace anim
