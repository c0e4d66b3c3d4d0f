// Tests of the frame computation (animsys/picture/pose.h; thesis chapter 3, fig 3.11, fig 3.12,
// l. 2666-2829; docs/layouts.md sections 4 and 6): the two-limb arm rotated at the shoulder with
// a locked and a free elbow, the reserved rows about the principal pivot and cumulative over key
// frames, a row the SPIC lacks, the 16-limb MAN of tapes/decks/manwoman.deck posed by RUNA,
// golden bytes of a frame's arrays, the emulated CPU time of a frame, and bad input.
#include "animsys/batch/deck.h"
#include "animsys/picture/pose.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"
#include "tests/support/animsys_area.h"
#include "tests/support/arm_figure.h"
#include "tests/support/shipped_deck.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace anim {
namespace {

using test::Area;
using test::build_arm;
using test::Bytes;
using test::part;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A table of `keys` key frames; rows given as name, free, values.
struct Row {
    std::string name;
    bool free = false;
    std::vector<double> values;
};
AngleTable build_table(ArrayArea& area, const std::string& name, int keys,
                       const std::vector<Row>& rows) {
    AngleTable t = AngleTable::create(area, name, static_cast<int>(rows.size()), keys);
    for (int k = 0; k < keys; ++k) {
        t.add_key_frame();
    }
    for (const Row& r : rows) {
        const int row = t.add_row(r.name, r.free);
        for (std::size_t k = 0; k < r.values.size(); ++k) {
            t.set_value(row, static_cast<int>(k) + 1, r.values[k]);
        }
    }
    return t;
}

// Within HFP precision of a figure a few inches across: 1e-5 relative to its size.
void expect_point(ArrayArea& area, const FrameResult& f, const std::string& b, int row, double x,
                  double y) {
    const UpicPoint p = UpicArray(area, part(f, b).handle).point(row);
    EXPECT_NEAR(p.x, x, 1e-5 * 5.0) << b << " row " << row;
    EXPECT_NEAR(p.y, y, 1e-5 * 5.0) << b << " row " << row;
}

// R-A1, R-A4, fig 3.12 (a): the shoulder turned 90 degrees, the elbow locked: LOARM turns with
// UPARM about the shoulder, a rigid joint.
TEST(PictureFrame, RA1RA4LockedElbowTurnsTheForearm) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table = build_table(t.area, "LIFT", 1, {{"UPARM", false, {90.0}}});
    const FrameResult f = compute_frame(t.area, arm, table, 1, "LIFTS");
    ASSERT_EQ(f.picture.parts.size(), 2U);
    EXPECT_TRUE(f.ignored.empty());
    expect_point(t.area, f, "UPARM", 2, 1.0, 1.0); // the shoulder stays
    expect_point(t.area, f, "UPARM", 3, 1.0, 3.0); // the elbow
    expect_point(t.area, f, "UPARM", 4, 0.75, 1.0);
    expect_point(t.area, f, "UPARM", 5, 0.75, 3.0);
    expect_point(t.area, f, "LOARM", 2, 1.0, 3.0); // on the elbow
    expect_point(t.area, f, "LOARM", 3, 0.875, 3.0);
    expect_point(t.area, f, "LOARM", 4, 1.125, 4.5);
}

// R-A4, fig 3.12 (b): the same with the elbow free: LOARM suffers no rotation, it only moves
// with the hinge.
TEST(PictureFrame, RA4FreeElbowOnlyTranslatesTheForearm) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table = build_table(t.area, "LIFT", 1, {{"UPARM", true, {90.0}}});
    const FrameResult f = compute_frame(t.area, arm, table, 1, "LIFTS");
    expect_point(t.area, f, "UPARM", 3, 1.0, 3.0);
    expect_point(t.area, f, "LOARM", 2, 1.0, 3.0);
    expect_point(t.area, f, "LOARM", 3, 1.0, 3.125);
    expect_point(t.area, f, "LOARM", 4, 2.5, 2.875);
}

// R-A1: a son's own value is added to what its locked father gives it (the elbow bent 90
// more); the son's pivot stays exactly on the father's hinge: the two are the same bits.
TEST(PictureFrame, RA1SonAngleAddsToLockedFatherAndJointStaysClosed) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table =
        build_table(t.area, "LIFT", 1, {{"UPARM", false, {90.0}}, {"LOARM", false, {90.0}}});
    const FrameResult f = compute_frame(t.area, arm, table, 1, "LIFTS");
    expect_point(t.area, f, "LOARM", 3, 1.0, 2.875); // 180 degrees in all about the elbow
    expect_point(t.area, f, "LOARM", 4, -0.5, 3.125);
    const std::uint32_t elbow = UpicArray(t.area, part(f, "UPARM").handle).row_address(3);
    const std::uint32_t pivot = UpicArray(t.area, part(f, "LOARM").handle).row_address(2);
    EXPECT_EQ(t.bytes(elbow, 8), t.bytes(pivot, 8));
}

// R-A2, R-A3: XAXIS, YAXIS, ROTATE and SCALE after the limb rows, about the principal node's
// pivot (1, 1), each the change since the previous key frame: at key frame 2 the totals are
// Dx 1, Dy -1, Dtheta 90, S 2.
TEST(PictureFrame, RA2RA3ReservedRowsAreCumulativeAboutThePrincipalPivot) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table = build_table(t.area, "MOVE", 2,
                                         {{"XAXIS", false, {0.5, 0.5}},
                                          {"YAXIS", false, {-1.0, 0.0}},
                                          {"ROTATE", false, {30.0, 60.0}},
                                          {"SCALE", false, {2.0, 1.0}},
                                          {"UPARM", false, {0.0, 0.0}}});
    const FrameResult f = compute_frame(t.area, arm, table, 2, "MOVES");
    // x -> P + (1, -1) + 2 R(90) (x - P), P = (1, 1).
    expect_point(t.area, f, "UPARM", 2, 2.0, 0.0);
    expect_point(t.area, f, "UPARM", 3, 2.0, 4.0);
    expect_point(t.area, f, "LOARM", 4, 2.25, 7.0);
    // Key frame 1: Dx 0.5, Dy -1, Dtheta 30, S 2.
    const FrameResult f1 = compute_frame(t.area, arm, table, 1, "MOVES");
    const double c = std::cos(std::numbers::pi / 6.0);
    const double s = std::sin(std::numbers::pi / 6.0);
    expect_point(t.area, f1, "UPARM", 3, 1.5 + 2.0 * 2.0 * c, 0.0 + 2.0 * 2.0 * s);
    EXPECT_EQ(f1.picture.frame, 1);
}

// R-A6: a row naming no node of the SPIC is ignored and reported; the rest is applied.
TEST(PictureFrame, RA6RowTheSpicLacksIsIgnoredAndReported) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table =
        build_table(t.area, "LIFT", 1, {{"LEG", false, {45.0}}, {"UPARM", false, {90.0}}});
    const FrameResult f = compute_frame(t.area, arm, table, 1, "LIFTS");
    ASSERT_EQ(f.ignored.size(), 1U);
    EXPECT_EQ(f.ignored[0].row, 1);
    EXPECT_EQ(f.ignored[0].name, "LEG");
    EXPECT_TRUE(has(f.ignored[0].reason, "no node LEG")) << f.ignored[0].reason;
    expect_point(t.area, f, "UPARM", 3, 1.0, 3.0);
}

// Layouts.md sections 6 and 13: a frame's array is a UPIC named A = the frame set, B = the
// node's B, FRAME = k, NA = NU; the points moved (here by an exact XAXIS of 1.5), I kept.
TEST(PictureFrame, RA2FrameArraysAreByteExact) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table = build_table(t.area, "SLIDE", 2, {{"XAXIS", false, {0.0, 1.5}}});
    const FrameResult f = compute_frame(t.area, arm, table, 2, "SLIDES");
    const ArrayHandle h = part(f, "LOARM").handle;
    const std::uint32_t block = t.area.block_origin(h);
    const Bytes header{0x00, 0x00, 0x00, 0x40,             // LEN 64 = 24 + NU 4 x 10
                       0x01, 0x80, 0x00, 0x0A,             // KIND UPIC, modified, WIDTH 10
                       0xE2, 0xD3, 0xC9, 0xC4, 0xC5, 0xE2, // SLIDES
                       0xD3, 0xD6, 0xC1, 0xD9, 0xD4, 0x40, // LOARM
                       0x00, 0x02, 0x00, 0x00};            // FRAME 2
    EXPECT_EQ(t.bytes(block, 24), header);
    // clang-format off
    const Bytes rows{
        0x00, 0x04, 0x00, 0x04, 0x00, 0x01, 0x00, 0x01, 0x00, 0x00, // NA 4 NU 4 HA 1 HU 1
        0x41, 0x48, 0x00, 0x00, 0x41, 0x10, 0x00, 0x00, 0x00, 0x00, // pivot (4.5, 1), I 0
        0x41, 0x48, 0x00, 0x00, 0x41, 0x12, 0x00, 0x00, 0x00, 0x00, // (4.5, 1.125), I 0
        0x41, 0x60, 0x00, 0x00, 0x40, 0xE0, 0x00, 0x00, 0x00, 0x01, // (6, 0.875), I 1
    };
    // clang-format on
    EXPECT_EQ(t.bytes(t.area.address(h), 40), rows);
    EXPECT_EQ(f.points, 3 + 4);
}

// ---- the 16-limb MAN of the shipped deck ----

// The deck's MAN and RUNA built through the views, as the batch loader would.
struct Man {
    std::unique_ptr<SpicArray> spic;
    std::unique_ptr<AngleTable> runa;
};
Man build_man(ArrayArea& area) {
    const batch::Deck deck = test::shipped_deck();
    for (const batch::UpicItem& u : deck.upics) {
        if (u.a != "MAN") {
            continue;
        }
        UpicArray a =
            UpicArray::create(area, u.a, u.b, static_cast<std::uint16_t>(u.points_estimate),
                              static_cast<std::uint16_t>(u.hinges_estimate));
        for (std::size_t k = 0; k < u.hinges.size(); ++k) {
            const UpicPoint p{.x = u.hinges[k].x.value,
                              .y = u.hinges[k].y.value,
                              .intensity = static_cast<std::int16_t>(u.hinges[k].visible)};
            if (k == 0) {
                a.set_point(2, p);
            } else {
                a.add_hinge(p);
            }
        }
        for (const batch::UpicPoint& p : u.points) {
            a.add_point({.x = p.x.value,
                         .y = p.y.value,
                         .intensity = static_cast<std::int16_t>(p.intensity)});
        }
    }
    Man man;
    const batch::SpicItem& s = deck.spics.at(0);
    man.spic = std::make_unique<SpicArray>(
        SpicArray::create(area, s.name, static_cast<std::uint16_t>(s.rows_estimate)));
    std::map<std::string, int> row_of;
    for (const batch::SpicNode& n : s.nodes) {
        if (n.father.empty()) {
            man.spic->set_principal(n.b, n.a);
            row_of[n.b] = SpicArray::principal_row;
        } else {
            row_of[n.b] = man.spic->add_son(row_of.at(n.father), n.b, n.a, n.hinge);
        }
    }
    const batch::AngleTableItem& r = deck.angle_tables.at(0);
    man.runa =
        std::make_unique<AngleTable>(AngleTable::create(area, r.name, r.rows_estimate, r.keys));
    for (int k = 0; k < r.keys; ++k) {
        man.runa->add_key_frame();
    }
    for (const batch::AngleRow& row : r.rows) {
        const int at = man.runa->add_row(row.name, row.free);
        for (std::size_t k = 0; k < row.values.size(); ++k) {
            man.runa->set_value(at, static_cast<int>(k) + 1, row.values[k].value);
        }
    }
    return man;
}

// R-A1-R-A4 on the 16-limb MAN posed by RUNA column 3: 16 arrays, every joint closed, the
// locked hip carrying the shin (its skeleton turns by the thigh's and its own value), the free
// foot's row applied to the foot alone, and the trunk raised by the YAXIS total.
TEST(PictureFrame, RA1RA4SixteenLimbManPosedByRuna) {
    Area t;
    const Man man = build_man(t.area);
    const std::uint64_t calls_before = t.calls();
    const FrameResult f = compute_frame(t.area, *man.spic, *man.runa, 3, "RUN");
    // compute_frame and the 84 calls made under it (the column's values, the pose, the pose's
    // work array made and freed, and per limb its allocation and the UPIC look-ups): each a
    // linkage in the frame's figure.
    const std::uint64_t calls = t.calls() - calls_before;
    EXPECT_EQ(calls, 85U);
    ASSERT_EQ(f.picture.parts.size(), 16U);
    EXPECT_TRUE(f.ignored.empty());
    for (const SpicNode& n : man.spic->nodes()) {
        if (n.row == SpicArray::principal_row) {
            continue;
        }
        const int owner = spic_ops::hinge_owner(*man.spic, n.row);
        const UpicArray son(t.area, part(f, n.name).handle);
        const UpicArray father(t.area, part(f, man.spic->node(owner).name).handle);
        EXPECT_EQ(t.bytes(son.row_address(2), 8), t.bytes(father.row_address(n.hinge), 8))
            << n.name << " is off its hinge";
    }
    const auto angle = [&](const std::string& b) {
        return upic_ops::skeleton_angle(UpicArray(t.area, part(f, b).handle));
    };
    const auto rest = [&](const std::string& b) {
        return upic_ops::skeleton_angle(
            spic_ops::node_upic(t.area, *man.spic, man.spic->find(b)->row));
    };
    const auto wrap = [](double a) { return std::remainder(a, 360.0); };
    // Column 3: LTHIGH -5, LSHIN -80 (locked hip), LFOOT -20 (locked knee, free ankle).
    EXPECT_NEAR(wrap(angle("LTHIGH") - rest("LTHIGH")), -5.0, 1e-4);
    EXPECT_NEAR(wrap(angle("LSHIN") - rest("LSHIN")), -85.0, 1e-4);
    // The foot's reference vector is short (pivot to its first flesh point): a wider margin.
    EXPECT_NEAR(wrap(angle("LFOOT") - rest("LFOOT")), -105.0, 1e-3);
    // YAXIS 0.15, -0.1, -0.05: the total at key frame 3 is 0 (the cycle closes), at 1 it is 0.15.
    const UpicPoint waist = spic_ops::node_upic(t.area, *man.spic, 2).point(2);
    expect_point(t.area, f, "TRUNK", 2, waist.x, waist.y);
    const FrameResult f1 = compute_frame(t.area, *man.spic, *man.runa, 1, "RUN");
    expect_point(t.area, f1, "TRUNK", 2, waist.x, waist.y + 0.15);
    EXPECT_EQ(f.cpu_ns, 38'482'440U + 84U * t.linkage_ns());
}

// ---- emulated CPU time ----

// One limb of `points` flesh points posed by one row; a fresh installation each time, so that
// the array area's chain (which the look-ups walk) is the same.
emu::Ticks frame_time(int points) {
    Area t;
    UpicArray u = UpicArray::create(t.area, "BAR", "BAR", static_cast<std::uint16_t>(points), 2);
    u.add_hinge({.x = 1.0, .y = 0.0, .intensity = 0});
    for (int k = 0; k < points; ++k) {
        u.add_point({.x = 0.01 * k, .y = 0.5, .intensity = 1});
    }
    SpicArray s = SpicArray::create(t.area, "BAR", 2);
    s.set_principal("BAR");
    const AngleTable table = build_table(t.area, "TURN", 1, {{"BAR", false, {30.0}}});
    t.make_resident("SEQ");
    const emu::Ticks before = t.area.supervisor().cpu().total_ns();
    const std::uint64_t calls_before = t.calls();
    const FrameResult f = compute_frame(t.area, s, table, 1, "TURNS");
    // Besides the frame's own figure, its call from outside: the linkage and the entry.
    EXPECT_EQ(t.area.supervisor().cpu().total_ns() - before,
              f.cpu_ns + t.linkage_ns() + t.entry_ns());
    // compute_frame and the nine calls made under it (the column, the pose, the work array made
    // and freed, allocations, look-ups).
    EXPECT_EQ(t.calls() - calls_before, 10U);
    return f.cpu_ns;
}

// A frame's emulated CPU time is a measured figure, > 0, linear in the points: 20 more points
// cost the same each time, exactly the copy, clear and transform loops of 20 rows (10 on
// fullword and 10 on halfword boundaries).
TEST(PictureFrame, CpuTimePerFrameIsPositiveAndProportionalToPoints) {
    const emu::Ticks t20 = frame_time(20);
    const emu::Ticks t40 = frame_time(40);
    const emu::Ticks t60 = frame_time(60);
    // The loops, and the nine calls the frame's routines make (each a linkage).
    EXPECT_EQ(t20, 2'785'620U + 9U * test::default_linkage_ns());
    EXPECT_EQ(t40 - t20, 1'964'700U);
    EXPECT_EQ(t40 - t20, t60 - t40);
    Area t;
    const emu::Model44CostModel& model = t.area.supervisor().cpu().model();
    std::vector<emu::OpCount> loop =
        geometry::point_loop_profile(geometry::PointLoop::transform_in_place, 10, 10);
    emu::Ticks per20 = model.cost_of(loop);
    // The loop's floating-point instructions, executed on the unit for each of the 20 rows:
    // exactly the listing of geometry_cost.cpp.
    per20 +=
        20 * model.cost_of(geometry::point_fp_profile(geometry::PointLoop::transform_in_place));
    // The LM of the loop's set-up is charged once whatever the count.
    per20 -= model.time_of(emu::Op::LM);
    // The copy moves 200 more bytes (50 fullwords: L, ST, LA, BCT); the allocation clears 200.
    per20 += 50 * (model.time_of(emu::Op::L) + model.time_of(emu::Op::ST) +
                   model.time_of(emu::Op::LA) + model.time_of(emu::Op::BCT));
    per20 += 50 * (model.time_of(emu::Op::ST) + model.time_of(emu::Op::LA) +
                   model.time_of(emu::Op::BCT));
    EXPECT_EQ(t40 - t20, per20);
}

// ---- bad input ----

// A column past NKU: ArrayError naming the table and the column; core as it was.
TEST(PictureFrame, RA1ColumnPastNkuIsRefusedNamingTableAndColumn) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table = build_table(t.area, "LIFT", 2, {{"UPARM", false, {10.0, 20.0}}});
    const Bytes before = t.snapshot();
    try {
        compute_frame(t.area, arm, table, 3, "LIFTS");
        FAIL() << "column 3 of 2 accepted";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "angle table LIFT")) << e.what();
        EXPECT_TRUE(has(e.what(), "column 3")) << e.what();
        EXPECT_TRUE(has(e.what(), "NKU 2")) << e.what();
    }
    EXPECT_EQ(t.snapshot(), before);
}

// A SPIC with no principal node: ArrayError naming the SPIC, the table and the column.
TEST(PictureFrame, RS1SpicWithoutPrincipalNodeIsRefused) {
    Area t;
    const SpicArray empty = SpicArray::create(t.area, "EMPTY", 4);
    const AngleTable table = build_table(t.area, "LIFT", 1, {{"UPARM", false, {10.0}}});
    const Bytes before = t.snapshot();
    try {
        compute_frame(t.area, empty, table, 1, "LIFTS");
        FAIL() << "a SPIC without principal node accepted";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "SPIC EMPTY has no principal node")) << e.what();
        EXPECT_TRUE(has(e.what(), "angle table LIFT, column 1")) << e.what();
    }
    EXPECT_EQ(t.snapshot(), before);
}

// A SCALE value that is not above 0: the table, the row and the column are named.
TEST(PictureFrame, RA2ScaleNotAboveZeroIsRefusedNamingTheRow) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table = build_table(
        t.area, "SHRINK", 2, {{"UPARM", false, {0.0, 0.0}}, {"SCALE", false, {1.0, 0.0}}});
    const Bytes before = t.snapshot();
    try {
        compute_frame(t.area, arm, table, 2, "SHRINK");
        FAIL() << "a scale of 0 accepted";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "angle table SHRINK, row 2 (SCALE), column 2")) << e.what();
    }
    EXPECT_EQ(t.snapshot(), before);
}

// A frame already in core is not replaced; a node's UPIC missing from core is named.
TEST(PictureFrame, RA1ExistingFrameAndMissingUpicAreRefused) {
    Area t;
    const SpicArray arm = build_arm(t.area);
    const AngleTable table = build_table(t.area, "LIFT", 1, {{"UPARM", false, {10.0}}});
    const FrameResult f = compute_frame(t.area, arm, table, 1, "LIFTS");
    const Bytes before = t.snapshot();
    EXPECT_THROW(compute_frame(t.area, arm, table, 1, "LIFTS"), ArrayError);
    EXPECT_EQ(t.snapshot(), before);
    free_picture(t.area, f.picture);
    t.area.free(spic_ops::node_upic(t.area, arm, 3).handle());
    try {
        compute_frame(t.area, arm, table, 1, "LIFTS");
        FAIL() << "a missing UPIC accepted";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "row 3 (LOARM): UPIC ARM.LOARM is not in core")) << e.what();
    }
}

} // namespace
} // namespace anim
