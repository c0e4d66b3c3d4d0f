// Tests of what the activity interpreter refuses (animsys/scene/scene_frames.h; docs/scenes.md
// "Refusals"): each an emu::InputError naming the scene, the activity, the row and the column,
// and nothing in core or in the table lost (the fixture's refusal() checks both).
#include "tests/animsys/scene/scene_fixture.h"

namespace anim {
namespace {

using namespace anim::test;

Activity with_cont(Activity a, const Continuation& c) {
    a.cont = c;
    return a;
}

// An activity naming a sequence that is not in the library.
TEST_F(SceneTest, BadInputActivityNamingAMissingSequence) {
    store_box();
    const ActivityTable tab = table({activity("A1", "BOX", 1, 5, {0, 0, 0, 1}, {0, 0, 0, 1}),
                                     activity("A2", "NOSEQ", 2, 5, {0, 0, 0, 1}, {0, 0, 0, 1})});
    EXPECT_EQ(refusal(tab), "SCENE SCN1, ACTIVITY A2 (ROW 2, COLUMN 3, SEQUENCE): SEQUENCE NOSEQ "
                            "IS NOT IN THE LIBRARY");
}

// f0 after ff: the table refuses to hold it (ActivityTable::add), so it is written into the
// row in core; the interpreter reads the rows from core and names the row and the column.
TEST_F(SceneTest, BadInputF0AfterFf) {
    store_box();
    ActivityTable tab = table({activity("A1", "BOX", 5, 9, {0, 0, 0, 1}, {0, 0, 0, 1})});
    EXPECT_NE(error_of<ArrayError>([&] {
                  (void)tab.add(activity("A2", "BOX", 9, 5, {0, 0, 0, 1}, {0, 0, 0, 1}));
              }).find("f0 9 is after ff 5"),
              std::string::npos);
    area.storage().store_u16(tab.row_address(1) + 50, 2); // FF, column 14
    EXPECT_EQ(refusal(tab), "SCENE SCN1: activity table SCN1: row 1, f0: 5 is after ff 2");
}

// An envelope of no size: every frame of DOT is the one point (1, 1).
TEST_F(SceneTest, BadInputEnvelopeOfZeroSize) {
    store_box();
    store_picture("DOT", {{1, 1}, {1, 1}});
    const ActivityTable tab = table({activity("A1", "BOX", 1, 5, {0, 0, 0, 1}, {0, 0, 0, 1}),
                                     activity("A2", "DOT", 1, 5, {0, 0, 0, 1}, {0, 0, 0, 1})});
    EXPECT_EQ(refusal(tab), "SCENE SCN1, ACTIVITY A2 (ROW 2, COLUMN 3, SEQUENCE): THE ENVELOPE "
                            "OF SEQUENCE DOT HAS NO SIZE: EVERY POINT OF ITS FRAMES IS (1, 1)");
}

// A control curve with one point: a TCC of P1 alone, an RCC of no step (theta(0) alone). The
// continuation row is the main row + 1.
TEST_F(SceneTest, BadInputControlCurveWithOnePoint) {
    store_box();
    UpicArray one = UpicArray::create(area, ArrayKind::tcc, "ONE", "", 1, 1);
    one.set_point(UpicArray::pivot_row, {.x = 2, .y = 2, .intensity = 0});
    (void)RotationScaleCurve::create(area, ArrayKind::rcc, "NOSTEP", 1);
    const ActivityTable tcc = table({with_cont(
        activity("A1", "BOX", 1, 5, {0, 0, 0, 1}, {0, 0, 0, 1}), curves("ONE", "", ""))});
    EXPECT_EQ(refusal(tcc), "SCENE SCN1, ACTIVITY A1 (ROW 2, COLUMN 7, TCC): TCC ONE HAS 1 POINT; "
                            "A CONTROL CURVE NEEDS 2 OR MORE");
    area.free(tcc.handle());
    const ActivityTable rcc =
        table({activity("A0", "BOX", 1, 2, {0, 0, 0, 1}, {0, 0, 0, 1}),
               with_cont(activity("A1", "BOX", 1, 5, {0, 0, 0, 1}, {0, 0, 0, 1}),
                         curves("", "NOSTEP", ""))});
    EXPECT_EQ(refusal(rcc), "SCENE SCN1, ACTIVITY A1 (ROW 3, COLUMN 8, RCC): RCC NOSTEP HAS 1 "
                            "POINT; A CONTROL CURVE NEEDS 2 OR MORE");
}

// A tie-down point outside the envelope: E0 puts the car's E (x 0..1, y 0..0.5) at x -4..-3,
// y 0..0.5, and (-2, 0.25) is right of it.
TEST_F(SceneTest, BadInputTieDownPointOutsideTheEnvelope) {
    store_picture("CAR", {{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}, {0, 0}});
    const std::array<CurvePoint, 2> flat{{{-4, 0}, {4, 0}}};
    (void)ControlPathCurve::create(area, ArrayKind::tcc, "FLAT", flat);
    const ActivityTable tab =
        table({with_cont(activity("CAR1", "CAR", 1, 5, {-4, 0, 0, 1}, {0, 0, 0, 1}),
                         curves("FLAT", "", "", "", -2, 0.25))});
    EXPECT_EQ(refusal(tab),
              "SCENE SCN1, ACTIVITY CAR1 (ROW 2, COLUMN 10, TIE-DOWN POINT): (-2, 0.25) IS "
              "OUTSIDE THE ENVELOPE E0: IN E'S OWN PLACE IT IS (2, 0.25), AND E IS X 0 TO 1, Y 0 "
              "TO 0.5");
}

// The curves' other refusals: a curve that is nowhere, one of another kind, a SCALE of 0, a
// tie-down point without a TCC or with an RCC, an ACC with no tie-down point.
TEST_F(SceneTest, BadInputCurvesMissingOfTheWrongKindOrInConflict) {
    store_picture("CAR", {{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}, {0, 0}});
    const std::array<CurvePoint, 2> flat{{{-4, 0}, {4, 0}}};
    (void)ControlPathCurve::create(area, ArrayKind::tcc, "FLAT", flat);
    (void)ControlPathCurve::create(area, ArrayKind::acc, "AIM", flat);
    RotationScaleCurve spin = RotationScaleCurve::create(area, ArrayKind::rcc, "SPIN", 1);
    (void)spin.append(5);
    RotationScaleCurve zero = RotationScaleCurve::create(area, ArrayKind::scc, "ZERO", 2);
    (void)zero.append(1);
    (void)zero.append(0);
    const auto refused = [&](const Continuation& c) {
        const ActivityTable tab =
            table({with_cont(activity("CAR1", "CAR", 1, 5, {-4, 0, 0, 1}, {0, 0, 0, 1}), c)});
        std::string message = refusal(tab);
        area.free(tab.handle());
        return message;
    };
    const std::string at = "SCENE SCN1, ACTIVITY CAR1 (ROW 2, COLUMN ";
    EXPECT_EQ(refused(curves("ROAD", "", "")),
              at + "7, TCC): CONTROL CURVE ROAD IS NOT IN THE LIBRARY");
    EXPECT_EQ(refused(curves("", "", "ZERO")),
              at + "9, SCC): SCC ZERO VALUE 2, SCALE(2) = 0, IS NOT ABOVE 0");
    EXPECT_EQ(refused(curves("", "", "", "", -3, 0)),
              at + "10, TIE-DOWN POINT): A TIE-DOWN POINT KEEPS E ON A TCC, AND COLUMN 7 NAMES "
                   "NONE");
    EXPECT_EQ(refused(curves("FLAT", "SPIN", "", "", -3, 0)),
              at + "10, TIE-DOWN POINT): THE TIE-DOWN POINT SETS THE ATTITUDE, AND COLUMN 8 "
                   "NAMES RCC SPIN TOO");
    EXPECT_EQ(refused(curves("FLAT", "", "", "AIM")),
              at + "12, ACC): ACC AIM STEERS THE TIE-DOWN POINT, AND COLUMNS 10-11 GIVE NONE");
    // A curve of another kind, found in CC.INDEX: SPIN filed as an RCC, named as a TCC.
    lib.store({.index = IndexId::cc, .kind = 0x03, .name = "SPIN2"}, spin.item_bytes());
    EXPECT_EQ(refused(curves("SPIN2", "", "")),
              at + "7, TCC): CONTROL CURVE SPIN2 IS AN RCC, NOT A TCC");
}

} // namespace
} // namespace anim
