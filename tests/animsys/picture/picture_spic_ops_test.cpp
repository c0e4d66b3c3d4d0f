// Tests of the SPIC operations (animsys/picture/spic_ops.h; thesis chapter 3 section B, R-S1,
// R-S2, R-S4, R-S6, R-S10; FMT8; docs/layouts.md sections 2 and 3): attachment moving the son's
// pivot onto the father's hinge, detach, pivot relocation, branch and whole-SPIC moves, labels,
// and what sharing a UPIC means. Every point is read from emulated core.
#include "animsys/picture/spic_ops.h"
#include "tests/support/animsys_area.h"
#include "tests/support/test_installation.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Area {
    emu::test::TestInstallation installation{anim::test::animation_config()};
    ArrayArea area{installation.machine->supervisor()};
    emu::CoreStorage& core() { return installation.machine->storage(); }
    Bytes snapshot() {
        const auto view = core().view(area.origin(), area.length());
        return {view.begin(), view.end()};
    }
};

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A limb of A.B: pivot, `hinges` attachment hinges along +x every 2 inches, two flesh points.
UpicArray limb(ArrayArea& area, const std::string& a, const std::string& b, double x0, double y0,
               int hinges) {
    UpicArray u = UpicArray::create(area, a, b, 2, static_cast<std::uint16_t>(1 + hinges));
    u.set_point(2, {.x = x0, .y = y0, .intensity = 0});
    for (int k = 1; k <= hinges; ++k) {
        u.add_hinge({.x = x0 + 2.0 * k, .y = y0, .intensity = 0});
    }
    u.add_point({.x = x0, .y = y0 + 0.5, .intensity = 0});
    u.add_point({.x = x0 + 2.0, .y = y0 + 0.5, .intensity = 1});
    return u;
}

UpicPoint at(ArrayArea& area, const SpicArray& s, int row, int upic_row) {
    return spic_ops::node_upic(area, s, row).point(upic_row);
}

// TORSO (pivot (0, 0), hinge (2, 0)) - UPARM - LOARM - HAND, each son drawn elsewhere and
// attached: R-S2 moves it so that its pivot lies on the father's hinge.
SpicArray chain(ArrayArea& area) {
    limb(area, "MAN", "TORSO", 0.0, 0.0, 1);
    limb(area, "MAN", "UPARM", 5.0, 5.0, 1);
    limb(area, "MAN", "LOARM", -3.0, 1.0, 1);
    limb(area, "MAN", "HAND", 1.0, -4.0, 0);
    SpicArray s = SpicArray::create(area, "MAN", 8);
    s.set_principal("TORSO");
    EXPECT_EQ(spic_ops::attach(area, s, 2, "UPARM", "", 3), 3);
    EXPECT_EQ(spic_ops::attach(area, s, 3, "LOARM", "", 3), 4);
    EXPECT_EQ(spic_ops::attach(area, s, 4, "HAND", "", 3), 5);
    return s;
}

// R-S2: "the pivot of a son is affixed to a hinge of the father": the son's UPIC is translated,
// flesh and all.
TEST(PictureSpicOps, RS2AttachMovesTheSonsPivotOntoTheHinge) {
    Area t;
    const SpicArray s = chain(t.area);
    EXPECT_EQ(at(t.area, s, 3, 2).x, 2.0); // UPARM's pivot on TORSO's hinge (2, 0)
    EXPECT_EQ(at(t.area, s, 3, 2).y, 0.0);
    EXPECT_EQ(at(t.area, s, 3, 5).x, 4.0); // its flesh moved by the same (-3, -5)
    EXPECT_EQ(at(t.area, s, 3, 5).y, 0.5);
    EXPECT_EQ(at(t.area, s, 5, 2).x, 6.0); // HAND on LOARM's hinge (6, 0)
    EXPECT_TRUE(spic_ops::joint_gaps(t.area, s).empty());
}

// R-S2: a hinge the father's UPIC lacks, or a UPIC not in core, is refused; core unchanged.
TEST(PictureSpicOps, RS2AttachToAHingeNotInUseIsRefused) {
    Area t;
    SpicArray s = chain(t.area);
    limb(t.area, "MAN", "HEAD", 0.0, 3.0, 0);
    const Bytes before = t.snapshot();
    try {
        spic_ops::attach(t.area, s, 2, "HEAD", "", 4);
        FAIL() << "HFN 4 accepted";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "HFN 4 is not a hinge of UPIC MAN.TORSO")) << e.what();
    }
    EXPECT_THROW(spic_ops::attach(t.area, s, 2, "NECK", "", 3), ArrayError);
    EXPECT_EQ(t.snapshot(), before);
}

// R-S4: a son of a label hangs on a hinge of the nearest UPIC ancestor.
TEST(PictureSpicOps, RS4SonOfALabelUsesTheNearestUpicAncestorsHinge) {
    Area t;
    SpicArray s = chain(t.area);
    const int arms = s.add_label(2, "ARMS");
    limb(t.area, "MAN", "RARM", 7.0, 7.0, 0);
    const int rarm = spic_ops::attach(t.area, s, arms, "RARM", "", 3);
    EXPECT_EQ(spic_ops::hinge_owner(s, rarm), 2);
    EXPECT_EQ(at(t.area, s, rarm, 2).x, 2.0);
    EXPECT_EQ(at(t.area, s, rarm, 2).y, 0.0);
    // A label has no pivot: a move of its branch needs a centre.
    EXPECT_THROW(spic_ops::rotate_branch(t.area, s, arms, 10.0), ArrayError);
    spic_ops::translate_branch(t.area, s, arms, 0.0, 1.0);
    EXPECT_EQ(at(t.area, s, rarm, 2).y, 1.0);
}

// R-S1, R-S6: a branch rotated about its node's pivot: the branch turns, the father does not,
// and the joints stay closed.
TEST(PictureSpicOps, RS1RS6RotateBranchAboutItsPivot) {
    Area t;
    SpicArray s = chain(t.area);
    spic_ops::rotate_branch(t.area, s, 3, 90.0);   // UPARM about (2, 0)
    EXPECT_EQ(at(t.area, s, 2, 3).x, 2.0);         // TORSO's hinge stays
    EXPECT_NEAR(at(t.area, s, 3, 3).x, 2.0, 1e-5); // UPARM's elbow (4, 0) -> (2, 2)
    EXPECT_NEAR(at(t.area, s, 3, 3).y, 2.0, 1e-5);
    EXPECT_NEAR(at(t.area, s, 5, 2).x, 2.0, 1e-5); // HAND's pivot (6, 0) -> (2, 4)
    EXPECT_NEAR(at(t.area, s, 5, 2).y, 4.0, 1e-5);
    for (const spic_ops::JointGap& g : spic_ops::joint_gaps(t.area, s)) {
        EXPECT_LT(g.distance, 1e-5) << "row " << g.row;
    }
}

// R-S2, R-S6: the whole SPIC rotates and scales about the principal node's pivot, or a centre
// chosen anywhere on the table; translation moves every UPIC.
TEST(PictureSpicOps, RS2WholeSpicMovesAboutThePrincipalPivot) {
    Area t;
    SpicArray s = chain(t.area);
    spic_ops::translate_spic(t.area, s, 1.0, 1.0);
    EXPECT_EQ(at(t.area, s, 2, 2).x, 1.0);
    EXPECT_EQ(at(t.area, s, 5, 2).x, 7.0);
    spic_ops::scale_spic(t.area, s, 0.5);
    EXPECT_EQ(at(t.area, s, 2, 2).x, 1.0); // the principal pivot stays
    EXPECT_EQ(at(t.area, s, 5, 2).x, 4.0); // (7, 1) -> (4, 1)
    spic_ops::rotate_spic(t.area, s, 180.0, std::pair{0.0, 0.0});
    EXPECT_NEAR(at(t.area, s, 2, 2).x, -1.0, 1e-5);
    EXPECT_NEAR(at(t.area, s, 5, 2).y, -1.0, 1e-5);
    const Bytes before = t.snapshot();
    EXPECT_THROW(spic_ops::scale_spic(t.area, s, 0.0), ArrayError);
    EXPECT_EQ(t.snapshot(), before);
}

// Translating a son's branch moves its pivot off the hinge; joint_gaps reports it.
TEST(PictureSpicOps, RS6TranslatedBranchLeavesAJointGap) {
    Area t;
    SpicArray s = chain(t.area);
    spic_ops::translate_branch(t.area, s, 4, 0.0, 0.75);
    const std::vector<spic_ops::JointGap> gaps = spic_ops::joint_gaps(t.area, s);
    ASSERT_EQ(gaps.size(), 1U);
    EXPECT_EQ(gaps[0].row, 4);
    EXPECT_EQ(gaps[0].distance, 0.75);
}

// R-S6: relocating a joint moves the son's pivot, the father's hinge and every other son's pivot
// on that hinge; flesh stays.
TEST(PictureSpicOps, RS6RelocatePivotMovesTheWholeJoint) {
    Area t;
    SpicArray s = chain(t.area);
    limb(t.area, "MAN", "SLEEVE", 9.0, 9.0, 0);
    const int sleeve = spic_ops::attach(t.area, s, 3, "SLEEVE", "", 3);
    spic_ops::relocate_pivot(t.area, s, 4, 4.0, 0.5);
    EXPECT_EQ(at(t.area, s, 4, 2).y, 0.5);      // LOARM's pivot
    EXPECT_EQ(at(t.area, s, 3, 3).y, 0.5);      // UPARM's hinge
    EXPECT_EQ(at(t.area, s, sleeve, 2).y, 0.5); // SLEEVE's pivot, on the same hinge
    EXPECT_EQ(at(t.area, s, 4, 4).y, 0.5);      // LOARM's flesh (4, 0.5) did not move
    EXPECT_EQ(at(t.area, s, 4, 5).x, 6.0);
    EXPECT_TRUE(spic_ops::joint_gaps(t.area, s).empty());
}

// R-S6: detach makes the branch a SPIC of its own: LOARM principal, HAND its son, the UPICs
// foreign to it (a prefix row holds MAN), nothing moved; MAN loses the branch.
TEST(PictureSpicOps, RS6DetachMakesTheBranchASpicOfItsOwn) {
    Area t;
    SpicArray s = chain(t.area);
    const SpicArray arm = spic_ops::detach(t.area, s, 4, "FORARM");
    EXPECT_EQ(arm.node(2).name, "LOARM");
    EXPECT_EQ(arm.node(2).a_name, "MAN");
    ASSERT_EQ(arm.sons(2).size(), 1U);
    EXPECT_EQ(arm.sons(2)[0].name, "HAND");
    EXPECT_EQ(arm.sons(2)[0].hinge, 3);
    EXPECT_FALSE(s.find("LOARM").has_value());
    EXPECT_FALSE(s.find("HAND").has_value());
    EXPECT_EQ(at(t.area, arm, arm.sons(2)[0].row, 2).x, 6.0);
    EXPECT_THROW(spic_ops::detach(t.area, s, 2, "ROOT"), ArrayError);
}

// R-S10: a UPIC shared by two SPICs is one array: a branch move in one SPIC changes what the
// other shows. (The library layer's COPY-then-modify rule guards the stored copy.)
TEST(PictureSpicOps, RS10SharedUpicChangesInEverySpicThatUsesIt) {
    Area t;
    SpicArray man = chain(t.area);
    limb(t.area, "WOMAN", "TORSO", 0.0, 0.0, 1);
    SpicArray woman = SpicArray::create(t.area, "WOMAN", 6);
    woman.set_principal("TORSO");
    const int hand = spic_ops::attach(t.area, woman, 2, "HAND", "MAN", 3); // MAN.HAND
    EXPECT_EQ(spic_ops::node_upic(t.area, woman, hand).handle(),
              spic_ops::node_upic(t.area, man, 5).handle());
    EXPECT_EQ(at(t.area, man, 5, 2).x, 2.0); // the attachment to WOMAN moved it for MAN too
    spic_ops::rotate_branch(t.area, woman, hand, 90.0);
    const UpicPoint p = at(t.area, man, 5, 3);
    EXPECT_NEAR(p.x, 1.5, 1e-5); // HAND's first flesh point (2, 0.5) about (2, 0)
    EXPECT_NEAR(p.y, 0.0, 1e-5);
}

// R-S10: a UPIC shown twice in one branch is transformed once.
TEST(PictureSpicOps, RS10UpicTwiceInABranchMovesOnce) {
    Area t;
    limb(t.area, "TWO", "BODY", 0.0, 0.0, 2);
    limb(t.area, "TWO", "FIN", 0.0, 0.0, 0);
    SpicArray s = SpicArray::create(t.area, "TWO", 6);
    s.set_principal("BODY");
    s.add_son(2, "FIN", "", 3);
    s.add_son(2, "FIN", "", 4);
    spic_ops::translate_spic(t.area, s, 1.0, 0.0);
    EXPECT_EQ(at(t.area, s, 3, 2).x, 1.0);
    EXPECT_EQ(at(t.area, s, 2, 2).x, 1.0);
}

} // namespace
} // namespace anim
