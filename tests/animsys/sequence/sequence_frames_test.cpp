// Tests of the sequence interpreter (animsys/sequence/sequence_frames.h): thesis chapter 3
// section C (R-Q1-R-Q3, R-A5) and docs/layouts.md sections 5 and 6. The shipped deck
// tapes/decks/manwoman.deck (MAN, WOMAN, RUNA, RUN) is loaded onto a formatted 2314 pack; other
// sequences and frame sets are filed directly through the Libraries. Every frame is read back
// from emulated core.
#include "animsys/batch/deck_loader.h"
#include "animsys/core/frame_set.h"
#include "animsys/library/libraries.h"
#include "animsys/picture/inbetween.h"
#include "animsys/picture/short_math.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"
#include "animsys/sequence/measure.h"
#include "animsys/sequence/sequence_frames.h"
#include "emulator/core/error.h"
#include "emulator/dasd/image_volume_store.h"
#include "tests/support/animsys_area.h"
#include "tests/support/frame_set_item.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/shipped_deck.h"
#include "tests/support/test_installation.h"

#include <array>
#include <filesystem>
#include <gtest/gtest.h>

namespace anim {
namespace {

std::array<std::uint8_t, 8> halfwords(std::uint16_t a) {
    return {static_cast<std::uint8_t>(a >> 8), static_cast<std::uint8_t>(a), 0, 0, 0, 0, 0, 0};
}

class SequenceFramesTest : public ::testing::Test {
protected:
    SequenceFramesTest() {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        lib.format();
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
    // A standalone UPIC .name: a pivot at (x0, 0) and `n` flesh points (x0 + i, y).
    void store_upic(const std::string& b, double x0, double y, int n = 2) {
        UpicArray u = UpicArray::create(area, "", b, static_cast<std::uint16_t>(n), 2);
        u.set_point(2, {.x = x0, .y = 0.0, .intensity = 0});
        (void)u.add_hinge({.x = x0 + 0.5, .y = 0.0, .intensity = 0});
        for (int i = 0; i < n; ++i) {
            (void)u.add_point({.x = x0 + i, .y = y, .intensity = 1});
        }
        lib.store(StoreRequest{.index = IndexId::upic, .kind = 0x01, .name = "", .name2 = b},
                  u.item_bytes());
        area.free(u.handle());
    }
    // BALL: an unstructured frame set (R-Q3 SA) of `n` frames, frame k at y = k.
    void store_ball(int n) {
        std::vector<double> ys;
        for (int k = 1; k <= n; ++k) {
            ys.push_back(1.0 * k);
        }
        store_frame_set("BALL", ys);
    }
    // An unstructured frame set of a two-point line, frame k at y = ys[k - 1].
    void store_frame_set(const std::string& name, const std::vector<double>& ys) {
        const int n = static_cast<int>(ys.size());
        std::vector<Bytes> frames;
        for (const double y : ys) {
            UpicArray f = UpicArray::create(area, name, "", 2, 1);
            (void)f.add_point({.x = 0.0, .y = y, .intensity = 0});
            (void)f.add_point({.x = 1.0, .y = y, .intensity = 1});
            frames.push_back(f.item_bytes());
            area.free(f.handle());
        }
        const Bytes item = test::unstructured_frame_set(frames);
        lib.store({.index = IndexId::upic,
                   .kind = 0x02,
                   .name = name,
                   .specific = halfwords(static_cast<std::uint16_t>(n))},
                  item);
        lib.add_frame_set(name, "", false);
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
    ArrayHandle handle_of(ArrayKind kind, const std::string& name) {
        for (const BlockInfo& b : area.blocks()) {
            if (b.kind == kind && b.name == name) {
                return *area.handle_at(b.origin + block_header_bytes);
            }
        }
        ADD_FAILURE() << name << " not in core";
        return {};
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
        return "";
    }

    emu::test::ScratchDir dir{"m44_seq_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries lib{*t.machine, services, 0};
    ArrayArea area{t.machine->supervisor()};
};

constexpr double hfp = 1e-5; // short HFP precision, inches

// R-Q3 SPST, R-Q1: RUN = MAN + RUNA with IF 3: 6 key frames, 21 frames, each key frame the
// picture compute_frame makes of its column.
TEST_F(SequenceFramesTest, RQ1RQ3SpstRunHas21FramesAndItsKeyFramesAreComputeFrames) {
    SequenceFrames run(area, lib, "RUN");
    EXPECT_EQ(run.code(), SequenceCode::SPST);
    ASSERT_EQ(run.frame_count(), 21);
    EXPECT_TRUE(run.structured());
    const SpicArray man(area, handle_of(ArrayKind::spic, "MAN"));
    const AngleTable table(area, handle_of(ArrayKind::angle_table, "RUNA"));
    // The emulated CPU time charged for each key frame (deterministic, as every emulated time),
    // with, for every frame, RUN's one-row entry decoded from the in-core table
    // (docs/cost-model.md, "The rest of the animation system's work"): 2 IC, CLI, SLL, L, LTR, CH,
    // 4 BC not taken, and per slot L, LH, ST, STH, CLI and a BC not taken, 36,250 ns.
    const emu::Model44CostModel& model = t.machine->cost_model();
    const auto ns = [&](emu::Op op) { return model.time_of(op); };
    const emu::Ticks decode = 2 * ns(emu::Op::IC) + ns(emu::Op::CLI) + ns(emu::Op::SLL) +
                              ns(emu::Op::L) + ns(emu::Op::LTR) + ns(emu::Op::CH) +
                              4 * ns(emu::Op::BC_not_taken) +
                              2 * (ns(emu::Op::L) + ns(emu::Op::LH) + ns(emu::Op::ST) +
                                   ns(emu::Op::STH) + ns(emu::Op::CLI) + ns(emu::Op::BC_not_taken));
    EXPECT_EQ(decode, 36'250);
    const std::array<emu::Ticks, 6> key_cpu_ns{61'556'140 + decode, 76'191'430 + decode,
                                               89'685'440 + decode, 87'031'320 + decode,
                                               88'746'610 + decode, 89'705'120 + decode};
    for (int key = 1; key <= 6; ++key) {
        const SequenceFrame f = run.frame(1 + 4 * (key - 1), "F");
        EXPECT_EQ(f.how.rfind("KEY FRAME " + std::to_string(key), 0), 0U) << f.how;
        EXPECT_EQ(f.picture.parts.size(), 16U);
        const FrameResult r = compute_frame(area, man, table, key, "G");
        const PointDistance d = max_point_distance(area, f.picture, r.picture);
        // The same REAL*4 statements on the same values: the same images, bit for bit.
        EXPECT_EQ(d.distance, 0.0) << "key " << key;
        EXPECT_EQ(f.cpu_ns, key_cpu_ns[key - 1]) << "key " << key;
        free_picture(area, r.picture);
        free_picture(area, f.picture);
    }
}

// R-A5: the in-betweens by points and by angles differ by a measured amount; the key frames
// are the same either way.
TEST_F(SequenceFramesTest, RA5SpstInbetweensByPointsAndByAnglesDiffer) {
    SequenceFrames points(area, lib, "RUN", InbetweenMethod::points);
    SequenceFrames angles(area, lib, "RUN", InbetweenMethod::angles);
    const SequenceFrame p = points.frame(3, "P");
    const SequenceFrame a = angles.frame(3, "A");
    EXPECT_EQ(p.how, "IN-BETWEEN 2 OF 3, KEY FRAMES 1-2");
    EXPECT_EQ(a.how, "IN-BETWEEN 2 OF 3 BY ANGLES, KEY FRAMES 1-2");
    const PointDistance d = max_point_distance(area, p.picture, a.picture);
    EXPECT_NEAR(d.distance, 0.164995, hfp); // the left foot's toe again
    EXPECT_EQ(d.b, "LFOOT");
    EXPECT_EQ(d.row, 5);
    free_picture(area, p.picture);
    free_picture(area, a.picture);
    const SequenceFrame pk = points.frame(5, "P");
    const SequenceFrame ak = angles.frame(5, "A");
    EXPECT_LT(max_point_distance(area, pk.picture, ak.picture).distance, hfp);
    free_picture(area, pk.picture);
    free_picture(area, ak.picture);
}

// R-Q1: the cyclic check is measured, not enforced. The shipped RUN is not a true cycle
// (docs/sequences.md): its join, frame 21 back to frame 1, is larger than the ordinary step
// from frame 1 to frame 2, so it is found not cyclic at the implementation's tolerance of one
// ordinary step (CyclicCheck::cyclic's default factor 1).
TEST_F(SequenceFramesTest, RQ1CyclicCheckMeasuresTheJoin) {
    SequenceFrames run(area, lib, "RUN");
    const CyclicCheck c = run.cyclic_check("C");
    EXPECT_NEAR(c.join, 0.933378, hfp); // the left foot's toe, frame 21 -> frame 1
    EXPECT_NEAR(c.first_step, 0.431365, hfp);
    EXPECT_EQ(c.b, "LFOOT");
    EXPECT_EQ(c.row, 5);
    EXPECT_FALSE(c.cyclic());
    EXPECT_NEAR(c.join / c.first_step, 2.1638, 0.0001); // "about twice a normal step"
    EXPECT_TRUE(c.cyclic(2.164));
}

// R-Q1: a sequence that is a true cycle (a line moving up two steps and down again, the last
// frame one ordinary step from the first) is found cyclic at one step and not at less; one whose
// last frame is 1/256 inch further is found not cyclic at one step.
TEST_F(SequenceFramesTest, RQ1CyclicCheckFindsATrueCycleAndOneJustPast) {
    // Each y is exact in short HFP, so the distances are exact too.
    store_frame_set("LOOP", {1.0, 2.0, 3.0, 2.0});
    store(SequenceEntry::sa("LOOPS", "LOOP", 0));
    SequenceFrames loop(area, lib, "LOOPS");
    const CyclicCheck cycle = loop.cyclic_check("C");
    EXPECT_EQ(cycle.join, 1.0);
    EXPECT_EQ(cycle.first_step, 1.0);
    EXPECT_TRUE(cycle.cyclic());
    EXPECT_FALSE(cycle.cyclic(1.0 - 1.0 / 256));

    store_frame_set("PAST", {1.0, 2.0, 3.0, 2.0 + 1.0 / 256});
    store(SequenceEntry::sa("PASTS", "PAST", 0));
    SequenceFrames past(area, lib, "PASTS");
    const CyclicCheck jump = past.cyclic_check("C");
    EXPECT_EQ(jump.join, 1.0 + 1.0 / 256);
    EXPECT_EQ(jump.first_step, 1.0);
    EXPECT_EQ(jump.b, "");
    EXPECT_EQ(jump.row, 3); // both points move alike; the first of them is named
    EXPECT_FALSE(jump.cyclic());
    EXPECT_TRUE(jump.cyclic(1.0 + 1.0 / 128));
}

// R-Q3 SA with IF 2, 0, -1, -2 over a 5-frame set: 13, 5, 5 and 3 frames.
TEST_F(SequenceFramesTest, RQ3SaInterpolationFactors) {
    store_ball(5);
    for (const auto& [name, ifac, count] : std::vector<std::tuple<std::string, int, int>>{
             {"SA2", 2, 13}, {"SA0", 0, 5}, {"SAM1", -1, 5}, {"SAM2", -2, 3}}) {
        store(SequenceEntry::sa(name, "BALL", ifac));
        SequenceFrames s(area, lib, name);
        EXPECT_EQ(s.frame_count(), count) << name;
        EXPECT_FALSE(s.structured());
    }
    SequenceFrames sa2(area, lib, "SA2");
    // Frame 2 is 1/3 of the way from BALL frame 1 (y 1) to frame 2 (y 2); frame 4 is frame 2.
    const SequenceFrame f2 = sa2.frame(2, "F");
    EXPECT_NEAR(point(f2, "", 3).y, 1.0 + 1.0 / 3.0, hfp);
    free_picture(area, f2.picture);
    const SequenceFrame f4 = sa2.frame(4, "F");
    EXPECT_NEAR(point(f4, "", 3).y, 2.0, hfp);
    free_picture(area, f4.picture);
    SequenceFrames every2(area, lib, "SAM2");
    const SequenceFrame g3 = every2.frame(3, "F");
    EXPECT_NEAR(point(g3, "", 4).y, 5.0, hfp); // every 2nd: frames 1, 3, 5
    free_picture(area, g3.picture);
}

// R-Q3 SL: UPICX -> UPICY in j = 3 interpolations (1/4, 1/2, 3/4), and the frame-set case of
// fig 3.13 (UPICY[1] interpolated into, UPICY[2..] appended).
TEST_F(SequenceFramesTest, RQ3SlBetweenTwoUpicsAndIntoAFrameSet) {
    store_upic("XA", 0.0, 0.0);
    store_upic("XB", 0.0, 4.0);
    store(SequenceEntry::sl("SL1", {"", "XA"}, {"", "XB"}, 3));
    SequenceFrames sl(area, lib, "SL1");
    ASSERT_EQ(sl.frame_count(), 5);
    for (int k = 1; k <= 5; ++k) {
        const SequenceFrame f = sl.frame(k, "F");
        EXPECT_NEAR(point(f, "", 5).y, (k - 1) * 1.0, hfp) << k;
        free_picture(area, f.picture);
    }
    store_ball(3);
    UpicArray x = UpicArray::create(area, "", "XC", 2, 1);
    (void)x.add_point({.x = 0.0, .y = -3.0, .intensity = 0});
    (void)x.add_point({.x = 1.0, .y = -3.0, .intensity = 1});
    lib.store({.index = IndexId::upic, .kind = 0x01, .name = "", .name2 = "XC"}, x.item_bytes());
    area.free(x.handle());
    store(SequenceEntry::sl("SL2", {"", "XC"}, {"BALL", ""}, 3));
    SequenceFrames sl2(area, lib, "SL2");
    ASSERT_EQ(sl2.frame_count(), 1 + 3 + 3);
    const double want[] = {-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0};
    for (int k = 1; k <= 7; ++k) {
        const SequenceFrame f = sl2.frame(k, "F");
        EXPECT_NEAR(point(f, "", 3).y, want[k - 1], hfp) << k;
        free_picture(area, f.picture);
    }
}

// R-Q3 SM (a UPIC, and a SPIC at rest), SSS (defaults, and n0, nf, NC), CSN, CSC, CSV nested.
TEST_F(SequenceFramesTest, RQ3SmSssAndConcatenations) {
    store_upic("XA", 0.0, 0.0);
    store(SequenceEntry::sm("SMU", {"", "XA"}));
    store(SequenceEntry::sm("SMS", {"MAN", ""}));
    SequenceFrames smu(area, lib, "SMU");
    EXPECT_EQ(smu.frame_count(), 1);
    const SequenceFrame u = smu.frame(1, "F");
    EXPECT_EQ(u.picture.parts.size(), 1U);
    free_picture(area, u.picture);
    SequenceFrames sms(area, lib, "SMS");
    const SequenceFrame s = sms.frame(1, "F");
    EXPECT_EQ(s.picture.parts.size(), 16U);
    free_picture(area, s.picture);

    store(SequenceEntry::sss("SS1", "RUN", {}, 0));
    store(SequenceEntry::sss("SS2", "RUN", {.n0 = 5, .nf = 9, .nc = 2}, 1));
    SequenceFrames ss1(area, lib, "SS1");
    EXPECT_EQ(ss1.frame_count(), 21);
    SequenceFrames ss2(area, lib, "SS2");
    EXPECT_EQ(ss2.frame_count(), 10 + 9); // 2 cycles of frames 5-9, IF 1
    SequenceFrames run(area, lib, "RUN");
    const SequenceFrame a = ss2.frame(11, "A"); // the 6th selected frame: RUN frame 5 again
    const SequenceFrame b = run.frame(5, "B");
    EXPECT_LT(max_point_distance(area, a.picture, b.picture).distance, hfp);
    free_picture(area, a.picture);
    free_picture(area, b.picture);

    store(SequenceEntry::concatenation(SequenceCode::CSC, "CC1", {"SS1", "SMS", "RUN"}));
    store(SequenceEntry::concatenation(SequenceCode::CSV, "CV1", {"CC1", "SMU"}));
    store(SequenceEntry::concatenation(SequenceCode::CSN, "CN1", {"SMU", "SMU"}));
    store(SequenceEntry::concatenation(SequenceCode::CSN, "CN2", {"SMU", "RUN"}));
    store(SequenceEntry::concatenation(SequenceCode::CSC, "CC2", {"RUN", "SMU"}));
    SequenceFrames cc1(area, lib, "CC1");
    EXPECT_EQ(cc1.frame_count(), 21 + 1 + 21);
    SequenceFrames cv1(area, lib, "CV1");
    EXPECT_EQ(cv1.frame_count(), 44);
    EXPECT_FALSE(cv1.structured());
    const SequenceFrame last = cv1.frame(44, "F");
    EXPECT_EQ(last.picture.parts.size(), 1U);
    free_picture(area, last.picture);
    const SequenceFrame mid = cv1.frame(22, "F");
    EXPECT_EQ(mid.how.rfind("CC1 FRAME 22: SMS FRAME 1", 0), 0U) << mid.how;
    free_picture(area, mid.picture);
    EXPECT_EQ(SequenceFrames(area, lib, "CN1").frame_count(), 2);
    EXPECT_NE(error_of("CN2").find("CSN, BUT ITS ROOT PRIMARY SEQUENCE RUN IS STRUCTURED"),
              std::string::npos)
        << error_of("CN2");
    EXPECT_NE(error_of("CC2").find("ROOT PRIMARY SEQUENCE SMU IS UNSTRUCTURED"), std::string::npos);
}

// R-Q3 SSDP (fig 3.14), SSAP (fig 3.15), SSRP (fig 3.16), SSRS (fig 3.17), SSAS.
TEST_F(SequenceFramesTest, RQ3StructuralSecondaries) {
    store(SequenceEntry::ssdp("DP", "RUN", "LUPARM", {.n0 = 2, .nf = 3, .nc = 1}));
    SequenceFrames dp(area, lib, "DP");
    EXPECT_EQ(dp.frame_count(), 21);
    const SequenceFrame d1 = dp.frame(1, "F");
    EXPECT_EQ(d1.picture.parts.size(), 16U); // outside the range: unchanged
    free_picture(area, d1.picture);
    const SequenceFrame d2 = dp.frame(2, "F");
    EXPECT_EQ(d2.picture.parts.size(), 13U); // LUPARM, LLOARM, LHAND gone
    for (const PicturePart& p : d2.picture.parts) {
        EXPECT_NE(p.b, "LLOARM");
    }
    free_picture(area, d2.picture);

    store_upic("HAT", 0.0, 0.0);
    store(SequenceEntry::ssap("AP", "RUN", "HEAD", {"", "HAT"}, {}, 2));
    SequenceFrames ap(area, lib, "AP");
    const SequenceFrame a = ap.frame(3, "F");
    EXPECT_EQ(a.picture.parts.size(), 17U);
    EXPECT_EQ(a.picture.parts[2].b, "HEAD"); // tree order: HAT is HEAD's son
    EXPECT_EQ(a.picture.parts[3].b, "HAT");
    // HAT's pivot lies on HEAD's hinge row 2, its pivot (an end limb; R-S2).
    const UpicPoint hp = point(a, "HEAD", 2);
    const UpicPoint pv = point(a, "HAT", 2);
    EXPECT_NEAR(hp.x, pv.x, hfp);
    EXPECT_NEAR(hp.y, pv.y, hfp);
    free_picture(area, a.picture);

    // SSRP: node HEAD alone replaced by HAT (its hinge 3 kept); branch LUPARM by HAT.
    store(SequenceEntry::ssrp("RP1", "RUN", "HEAD", {"", "HAT"}, {}, "", 0, 0));
    store(
        SequenceEntry::ssrp("RP2", "RUN", "LUPARM", {"", "HAT"}, {}, "", 0, ssrp_replace_branch_x));
    SequenceFrames rp1(area, lib, "RP1");
    const SequenceFrame r1 = rp1.frame(1, "F");
    EXPECT_EQ(r1.picture.parts.size(), 16U);
    EXPECT_NEAR(point(r1, "HAT", 2).x, point(r1, "NECK", 3).x, hfp);
    free_picture(area, r1.picture);
    SequenceFrames rp2(area, lib, "RP2");
    const SequenceFrame r2 = rp2.frame(1, "F");
    EXPECT_EQ(r2.picture.parts.size(), 14U);
    EXPECT_NEAR(point(r2, "HAT", 2).y, point(r2, "TRUNK", 4).y, hfp);
    free_picture(area, r2.picture);

    // SSRS: branch NECK of RUN by branch NECK of WOMRUN-like SPST on WOMAN; the replacement's
    // root pivot lies on X's father's hinge (fig 3.17).
    store(SequenceEntry::spst("WRUN", "WOMAN", "RUNA", 0));
    store(SequenceEntry::ssrs("RS", "RUN", "NECK", "WRUN", "NECK", {}, 3));
    SequenceFrames rs(area, lib, "RS");
    const SequenceFrame s = rs.frame(7, "F");
    EXPECT_EQ(s.picture.parts.size(), 16U);
    EXPECT_NEAR(point(s, "NECK", 2).x, point(s, "TRUNK", 3).x, hfp);
    EXPECT_NEAR(point(s, "NECK", 2).y, point(s, "TRUNK", 3).y, hfp);
    free_picture(area, s.picture);

    // SSAS: WOMAN's HEAD branch added to RUN's RHAND is refused (HEAD twice); her LHAND is not.
    store(SequenceEntry::ssas("AS1", "RUN", "RHAND", "WRUN", "HEAD", {}, 2));
    EXPECT_NE(error_of("AS1", 1).find("SUB-PICTURE HEAD WOULD BE IN THE FRAME TWICE"),
              std::string::npos);
    store(SequenceEntry::ssdp("DPH", "WRUN", "HEAD", {}));
    store(SequenceEntry::ssas("AS2", "DPH", "NECK", "RUN", "HEAD", {}, 3));
    SequenceFrames as2(area, lib, "AS2");
    const SequenceFrame h = as2.frame(2, "F");
    EXPECT_EQ(h.picture.parts.size(), 16U);
    EXPECT_NEAR(point(h, "HEAD", 2).y, point(h, "NECK", 3).y, hfp);
    free_picture(area, h.picture);
}

// Bad input: each an emu::InputError naming the sequence and the row; nothing is left in core.
TEST_F(SequenceFramesTest, RQ3BadInputIsRefused) {
    const AreaUsage before = area.usage();
    store(SequenceEntry::sss("LA", "LB", {}, 0));
    store(SequenceEntry::sss("LB", "LA", {}, 0));
    EXPECT_NE(error_of("LA").find("THE CHAIN LA -> LB -> LA LOOPS"), std::string::npos);
    store(SequenceEntry::sss("LC", "NOSUCH", {}, 0));
    EXPECT_NE(error_of("LC").find("DOES NOT END IN A PRIMARY"), std::string::npos);
    EXPECT_NE(error_of("LC").find("SEQ.LIB ROW"), std::string::npos);
    store(SequenceEntry::ssdp("DX", "RUN", "TAIL", {}));
    EXPECT_NE(error_of("DX", 1).find("NODE TAIL IS NOT IN THE FRAME'S SPIC"), std::string::npos);
    store(SequenceEntry::sss("SX", "RUN", {.n0 = 3, .nf = 30, .nc = 1}, 0));
    EXPECT_NE(error_of("SX").find("HAS 21 FRAMES"), std::string::npos);
    EXPECT_NE(error_of("RUN", 22).find("FRAMES 1-21"), std::string::npos);
    EXPECT_EQ(area.usage().in_use, before.in_use);
}

// R-Q5: a table measured from RUN's key frames (IF in-betweens left out) equals RUNA, within
// HFP precision, and applied to MAN gives back RUN's frames.
TEST_F(SequenceFramesTest, RQ5MeasuredTableEqualsTheOneThatMadeTheSequence) {
    SequenceFrames run(area, lib, "RUN"); // reads MAN, its UPICs and RUNA into core
    const SpicArray man(area, handle_of(ArrayKind::spic, "MAN"));
    const AngleTable runa(area, handle_of(ArrayKind::angle_table, "RUNA"));
    AngleTable m = measure_angle_table(area, lib, "RUN", man, "RUNM", {1, 5, 9, 13, 17, 21}, &runa);
    ASSERT_EQ(m.key_frames_used(), 6);
    for (int r = 1; r <= runa.rows_used(); ++r) {
        const int mr = m.find(runa.name(r));
        ASSERT_NE(mr, 0) << runa.name(r);
        for (int k = 1; k <= 6; ++k) {
            EXPECT_NEAR(m.value(mr, k), runa.value(r, k), 1e-3) << runa.name(r) << " " << k;
        }
    }
    EXPECT_NEAR(m.value(m.find("TRUNK"), 3), 0.0, 1e-3);
    const SequenceFrame f = run.frame(9, "F");
    const FrameResult g = compute_frame(area, man, m, 3, "G");
    EXPECT_LT(max_point_distance(area, f.picture, g.picture).distance, 1e-4);
    free_picture(area, f.picture);
    free_picture(area, g.picture);
    area.free(m.handle());
}

// Issue 12: the measure's work values live in a work array of the array area (*MEAS: REST and
// PHI of each UPIC node, E each, then PX and PY), freed on every path. Only the table is left
// behind; the freed block still holds the values as the measure left them (a work array is
// neither cleared when made nor when freed): each node's REST, the principal's PHI of the last
// column (its table value) and the pivot of the last frame measured.
TEST_F(SequenceFramesTest, Issue12MeasureWorkValuesAreInAWorkArrayFreedAfter) {
    SequenceFrames run(area, lib, "RUN");
    const SpicArray man(area, handle_of(ArrayKind::spic, "MAN"));
    const AngleTable runa(area, handle_of(ArrayKind::angle_table, "RUNA"));
    // The pivot of the last frame measured, found first: an array made after the measure
    // could take the freed work array's core.
    const std::string principal = man.node(SpicArray::principal_row).name;
    const SequenceFrame last = run.frame(21, "F");
    UpicArray::PointE pivot{};
    for (const PicturePart& part : last.picture.parts) {
        pivot = part.b == principal ? UpicArray(area, part.handle).point_e(UpicArray::pivot_row)
                                    : pivot;
    }
    free_picture(area, last.picture);
    auto live_blocks = [this] {
        std::vector<std::string> out;
        for (const BlockInfo& b : area.blocks()) {
            if (b.kind != ArrayKind::free) {
                out.push_back(std::string(array_kind_name(b.kind)) + " " + b.name + " " +
                              std::to_string(b.length));
            }
        }
        return out;
    };
    const std::vector<std::string> before = live_blocks();
    const AreaUsage used = area.usage();
    AngleTable m = measure_angle_table(area, lib, "RUN", man, "RUNM", {1, 5, 9, 13, 17, 21}, &runa);
    std::vector<std::string> after = live_blocks();
    const std::string table = std::string(array_kind_name(ArrayKind::angle_table)) + " RUNM " +
                              std::to_string(area.capacity(m.handle()) + block_header_bytes);
    const auto t = std::find(after.begin(), after.end(), table);
    ASSERT_NE(t, after.end()) << table;
    after.erase(t);
    EXPECT_EQ(after, before);
    EXPECT_EQ(area.usage().in_use, used.in_use + area.capacity(m.handle()) + block_header_bytes);
    EXPECT_EQ(area.usage().arrays, used.arrays + 1);

    // The work array's image: REST of each UPIC node in tree order, stride 8; then PX, PY.
    std::vector<std::uint32_t> rest;
    std::uint32_t principal_at = 0; // its place among them
    for (const SpicNode& n : man.nodes()) {
        if (n.kind == SpicRowKind::upic) {
            principal_at = n.row == SpicArray::principal_row
                               ? static_cast<std::uint32_t>(rest.size())
                               : principal_at;
            rest.push_back(
                geometry::given(upic_ops::skeleton_angle(spic_ops::node_upic(area, man, n.row)),
                                "REST")
                    .to_bits());
        }
    }
    ASSERT_EQ(rest.size(), 16U);
    const emu::CoreStorage& core = area.storage();
    std::vector<std::uint32_t> found;
    for (std::uint32_t p = area.origin(); p + 8 * 16 + 8 <= area.origin() + area.length(); p += 4) {
        bool same = true;
        for (std::uint32_t k = 0; k < 16 && same; ++k) {
            same = core.load_u32(p + 8 * k) == rest[k];
        }
        if (same && core.load_u32(p + 128) == pivot.x.to_bits() &&
            core.load_u32(p + 132) == pivot.y.to_bits()) {
            found.push_back(p);
        }
    }
    ASSERT_EQ(found.size(), 1U);
    EXPECT_EQ(core.load_u32(found[0] + 8 * principal_at + 4),
              m.value_e(m.find(principal), 6).to_bits());
    // And it lies in free core now, inside a free block of the chain.
    bool in_free = false;
    for (const BlockInfo& b : area.blocks()) {
        in_free = in_free || (b.kind == ArrayKind::free && found[0] >= b.origin + 24 &&
                              found[0] + 136 <= b.origin + b.length);
    }
    EXPECT_TRUE(in_free);
    area.free(m.handle());
}

} // namespace
} // namespace anim
