// Appending a SPIC (its name becomes a label, R-S4) and transposing a branch from one SPIC to
// another (R-S6), animsys/picture/spic_graft.h: the rows copied and renumbered, the root on the
// chosen hinge, its UPICs moved there, and refusals that leave core as it was.
#include "animsys/picture/spic_graft.h"
#include "animsys/picture/spic_ops.h"
#include "tests/support/animsys_area.h"

#include <gtest/gtest.h>

namespace anim {
namespace {

using test::Area;
using test::error_of;

// ARM: UPARM (pivot (1, 1), hinge row 3 at (3, 1)) and LOARM (pivot, hinge row 3 at 1.5 along),
// attached at the elbow. HAND: FINGER alone, drawn far away at (10, 10).
struct Pictures : Area {
    Pictures() {
        UpicArray up = UpicArray::create(area, "ARM", "UPARM", 2, 2);
        up.set_point(2, {.x = 1.0, .y = 1.0, .intensity = 0});
        up.add_hinge({.x = 3.0, .y = 1.0, .intensity = 0});
        up.add_point({.x = 1.0, .y = 1.25, .intensity = 0});
        up.add_point({.x = 3.0, .y = 1.25, .intensity = 1});
        UpicArray lo = UpicArray::create(area, "ARM", "LOARM", 2, 2);
        lo.add_hinge({.x = 1.5, .y = 0.0, .intensity = 0});
        lo.add_point({.x = 0.0, .y = 0.125, .intensity = 0});
        lo.add_point({.x = 1.5, .y = -0.125, .intensity = 1});
        arm = std::make_unique<SpicArray>(SpicArray::create(area, "ARM", 8));
        arm->set_principal("UPARM");
        loarm_row = spic_ops::attach(area, *arm, 2, "LOARM", "", 3);

        UpicArray finger = UpicArray::create(area, "HAND", "FINGER", 2, 1);
        finger.set_point(2, {.x = 10.0, .y = 10.0, .intensity = 0});
        finger.add_point({.x = 10.0, .y = 10.0, .intensity = 0});
        finger.add_point({.x = 10.5, .y = 10.0, .intensity = 1});
        hand = std::make_unique<SpicArray>(SpicArray::create(area, "HAND", 4));
        hand->set_principal("FINGER");

        UpicArray thigh = UpicArray::create(area, "LEG", "THIGH", 2, 2);
        thigh.set_point(2, {.x = -2.0, .y = -1.0, .intensity = 0});
        thigh.add_hinge({.x = -2.0, .y = -3.0, .intensity = 0});
        thigh.add_point({.x = -2.0, .y = -1.0, .intensity = 0});
        thigh.add_point({.x = -2.0, .y = -3.0, .intensity = 1});
        leg = std::make_unique<SpicArray>(SpicArray::create(area, "LEG", 4));
        leg->set_principal("THIGH");
    }
    UpicPoint pivot_of(const SpicArray& spic, int row) {
        return spic_ops::node_upic(area, spic, row).point(UpicArray::pivot_row);
    }
    std::unique_ptr<SpicArray> arm, hand, leg;
    int loarm_row = 0;
};

// R-S4: "If the user appends a SPIC to an existing SPIC, the name of the appended SPIC becomes a
// label" (l. 2300-2303).
TEST(SpicGraft, RS4AppendedSpicBecomesALabelOverItsNodes) {
    Pictures t;
    const int label = spic_ops::append_spic(t.area, *t.arm, t.loarm_row, *t.hand, 3);
    const SpicNode l = t.arm->node(label);
    EXPECT_EQ(l.kind, SpicRowKind::label);
    EXPECT_EQ(l.name, "HAND");
    EXPECT_EQ(l.father, t.loarm_row);
    const SpicNode finger = t.arm->node(l.son);
    EXPECT_EQ(finger.name, "FINGER");
    EXPECT_EQ(finger.a_name, "HAND"); // a foreign UPIC: through a prefix row
    EXPECT_EQ(finger.hinge, 3);       // on LOARM's hinge (the label passes it on)
    // The finger moved onto the forearm's end, (3, 1) + 1.5 along x.
    const UpicPoint p = t.pivot_of(*t.arm, l.son);
    EXPECT_NEAR(p.x, 4.5, 1e-5);
    EXPECT_NEAR(p.y, 1.0, 1e-5);
    EXPECT_TRUE(spic_ops::joint_gaps(t.area, *t.arm).empty());
    t.arm->validate();
}

// R-S6: transposing the forearm from ARM to LEG's knee.
TEST(SpicGraft, RS6TransposedBranchMovesToTheOtherSpicsHinge) {
    Pictures t;
    const int root = spic_ops::transpose(t.area, *t.arm, t.loarm_row, *t.leg, 2, 3);
    EXPECT_FALSE(t.arm->find("LOARM").has_value());
    const SpicNode lo = t.leg->node(root);
    EXPECT_EQ(lo.name, "LOARM");
    EXPECT_EQ(lo.a_name, "ARM");
    EXPECT_EQ(lo.father, SpicArray::principal_row);
    const UpicPoint p = t.pivot_of(*t.leg, root);
    EXPECT_NEAR(p.x, -2.0, 1e-5);
    EXPECT_NEAR(p.y, -3.0, 1e-5);
    t.arm->validate();
    t.leg->validate();
}

TEST(SpicGraft, RS6RefusalsNameTheFieldAndChangeNothing) {
    Pictures t;
    const test::Bytes before = t.snapshot();
    EXPECT_NE(error_of<ArrayError>([&] {
                  (void)spic_ops::append_spic(t.area, *t.arm, t.loarm_row, *t.hand, 4);
              }).find("field HFN: row 4 is no hinge in use"),
              std::string::npos);
    EXPECT_NE(error_of<ArrayError>([&] {
                  (void)spic_ops::transpose(t.area, *t.arm, 2, *t.leg, 2, 3);
              }).find("principal node"),
              std::string::npos);
    EXPECT_NE(error_of<ArrayError>([&] {
                  (void)spic_ops::transpose(t.area, *t.arm, t.loarm_row, *t.arm, 2, 3);
              }).find("another SPIC"),
              std::string::npos);
    EXPECT_EQ(t.snapshot(), before);
}

} // namespace
} // namespace anim
