// Tests of the activity interpreter (animsys/scene/scene_frames.h): thesis chapter 3 section D
// (R-T1-R-T3) and docs/scenes.md. Sequences are filed in the libraries of a formatted 2314 pack;
// every coordinate is read back from emulated core as its short HFP image.
#include "tests/animsys/scene/scene_fixture.h"

namespace anim {
namespace {

using namespace anim::test;
using test::SceneTest;

// R-T1, R-T2: an army from one frame. Two activities on BOX, overlapping in time (frames 3-5)
// and in space (A2's rectangle holds A1's); A1 moved by (2, 1), A2 from twice the size at
// (1.5, 0.5) to the size itself at (-2.5, 0.5), linearly. At scene frame 4, A2's frame 2 of 5:
// T = 0.25, DX = 0.5, DY = 0.5, S = 1.75, about E's centre (2, 0.5).
TEST_F(SceneTest, RT1RT2TwoActivitiesOnOneSequenceAtDifferentEnvelopes) {
    store_box();
    ActivityTable tab =
        table({activity("A1", "BOX", 1, 5, {2, 1, 0, 1}, {2, 1, 0, 1}, 1),
               activity("A2", "BOX", 3, 7, {1.5, 0.5, 0, 2}, {-2.5, 0.5, 0, 1}, 2)});
    const std::vector<std::string> before = live_blocks();
    {
        SceneFrames scene(area, lib, tab);
        EXPECT_EQ(scene.last_frame(), 7);
        const Rectangle box = scene.envelope("A2");
        EXPECT_EQ(box.xmin.to_bits(), e(1));
        EXPECT_EQ(box.xmax.to_bits(), e(3));
        EXPECT_EQ(box.ymin.to_bits(), e(0));
        EXPECT_EQ(box.ymax.to_bits(), e(1));

        std::vector<PlacedPicture> f4 = scene.frame(4);
        ASSERT_EQ(f4.size(), 2U);
        EXPECT_EQ(f4[0].activity, "A1");
        EXPECT_EQ(f4[0].cel, 1);
        EXPECT_EQ(f4[0].row, 1);
        EXPECT_EQ(f4[0].activity_frame, 3);
        EXPECT_EQ(f4[0].sequence_frame, 1); // a one-frame SM, frozen
        EXPECT_EQ(f4[1].activity, "A2");
        EXPECT_EQ(f4[1].cel, 2);
        EXPECT_EQ(f4[1].row, 2);
        EXPECT_EQ(f4[1].activity_frame, 1);
        EXPECT_EQ(f4[0].picture.name, "A1");
        EXPECT_EQ(f4[0].picture.frame, 4);
        // An SM of a standalone UPIC is an unstructured picture: one part, B blank.
        EXPECT_EQ(area.name(f4[1].picture.parts[0].handle), "A2(4)");
        // A1: the box moved by (2, 1); the pivot (row 2) with it.
        EXPECT_EQ(at(f4[0], 2), xy(2, 1));
        EXPECT_EQ(at(f4[0], 3), xy(3, 1));
        EXPECT_EQ(at(f4[0], 4), xy(5, 1));
        EXPECT_EQ(at(f4[0], 5), xy(5, 2));
        EXPECT_EQ(at(f4[0], 6), xy(3, 2));
        // A2: x' = 2.5 + 1.75 (x - 2), y' = 1 + 1.75 (y - 0.5).
        EXPECT_EQ(f4[1].placement.dx.to_bits(), e(0.5));
        EXPECT_EQ(f4[1].placement.dy.to_bits(), e(0.5));
        EXPECT_EQ(f4[1].placement.scale.to_bits(), e(1.75));
        EXPECT_EQ(f4[1].placement.dtheta.to_bits(), 0U);
        EXPECT_EQ(at(f4[1], 3), xy(0.75, 0.125));
        EXPECT_EQ(at(f4[1], 4), xy(4.25, 0.125));
        EXPECT_EQ(at(f4[1], 5), xy(4.25, 1.875));
        EXPECT_EQ(at(f4[1], 6), xy(0.75, 1.875));
        // Their I is the stored picture's: a move to row 3, lines after.
        EXPECT_EQ(UpicArray(area, f4[1].picture.parts[0].handle).point(3).intensity, 0);
        EXPECT_EQ(UpicArray(area, f4[1].picture.parts[0].handle).point(4).intensity, 1);

        // Scene frame 1: A1 alone; frame 7: A2 alone, at Ef.
        std::vector<PlacedPicture> f1 = scene.frame(1);
        ASSERT_EQ(f1.size(), 1U);
        EXPECT_EQ(f1[0].activity, "A1");
        std::vector<PlacedPicture> f7 = scene.frame(7);
        ASSERT_EQ(f7.size(), 1U);
        EXPECT_EQ(f7[0].activity, "A2");
        EXPECT_EQ(at(f7[0], 3), xy(-1.5, 0.5)); // x - 2.5, y + 0.5
        EXPECT_EQ(at(f7[0], 5), xy(0.5, 1.5));
        // Frames 4 and 7 of A2 are in core at once: their arrays carry the scene frame.
        EXPECT_EQ(area.name(f7[0].picture.parts[0].handle), "A2(7)");
        free_placed(area, f4);
        free_placed(area, f1);
        free_placed(area, f7);
        EXPECT_TRUE(scene.frame(8).empty());
    }
    // Everything the interpreter read or made is freed with it.
    EXPECT_EQ(live_blocks(), before);
}

// R-T1: a sequence declared cyclic (its SEQ.INDEX row) runs round: activity frames 1-7 of the
// three-frame BLINK show 1, 2, 3, 1, 2, 3, 1; frame k is the line at y = k, moved up by 10.
TEST_F(SceneTest, RT1CyclicSequenceWraps) {
    store_blink();
    const IndexRow row = lib.declare_cyclic("BLINK", true);
    EXPECT_EQ(row.specific[2], 0x01);
    ActivityTable tab = table({activity("B1", "BLINK", 11, 17, {0, 10, 0, 1}, {0, 10, 0, 1})});
    SceneFrames scene(area, lib, tab);
    EXPECT_TRUE(scene.cyclic("B1"));
    const std::array<int, 7> shown{1, 2, 3, 1, 2, 3, 1};
    for (int f = 11; f <= 17; ++f) {
        std::vector<PlacedPicture> p = scene.frame(f);
        ASSERT_EQ(p.size(), 1U);
        const int k = shown[static_cast<std::size_t>(f - 11)];
        EXPECT_EQ(p[0].sequence_frame, k) << f;
        EXPECT_EQ(at(p[0], 3), xy(0, 10 + k)) << f;
        EXPECT_EQ(at(p[0], 4), xy(1, 10 + k)) << f;
        free_placed(area, p);
    }
}

// R-T1: not declared cyclic, the activity stays on the sequence's last frame once it is shown.
TEST_F(SceneTest, RT1NonCyclicSequenceFreezesOnItsLastFrame) {
    store_blink();
    ActivityTable tab = table({activity("B1", "BLINK", 1, 6, {0, 0, 0, 1}, {0, 0, 0, 1})});
    SceneFrames scene(area, lib, tab);
    EXPECT_FALSE(scene.cyclic("B1"));
    const std::array<int, 6> shown{1, 2, 3, 3, 3, 3};
    for (int f = 1; f <= 6; ++f) {
        std::vector<PlacedPicture> p = scene.frame(f);
        ASSERT_EQ(p.size(), 1U);
        const int k = shown[static_cast<std::size_t>(f - 1)];
        EXPECT_EQ(p[0].sequence_frame, k) << f;
        EXPECT_EQ(at(p[0], 3), xy(0, k)) << f;
        free_placed(area, p);
    }
}

// R-T1: the declaration is the user's, kept in the SEQ.INDEX row and kept when the entry is
// replaced (CONVERT rewrites an entry under its own name); it can be taken back.
TEST_F(SceneTest, RT1TheCyclicDeclarationIsKeptWithTheEntry) {
    store_blink();
    (void)lib.declare_cyclic("BLINK", true);
    const std::vector<std::uint8_t> bytes = encode(SequenceEntry::sa("BLINK", "BLINK", 0));
    lib.store_sequence("BLINK", 0x01, {Bytes(bytes.begin(), bytes.end())}, 3, Replace::if_unused);
    EXPECT_TRUE(sequence_cyclic(*lib.find(IndexId::seq, "BLINK")));
    EXPECT_EQ(lib.find(IndexId::seq, "BLINK")->specific[1], 3); // the frames, as given
    EXPECT_FALSE(sequence_cyclic(lib.declare_cyclic("BLINK", false)));
    EXPECT_FALSE(SequenceFrames(area, lib, "BLINK").cyclic());
    EXPECT_NE(test::error_of<emu::InputError>([&] {
                  (void)lib.declare_cyclic("NOSEQ", true);
              }).find("SEQUENCE NOSEQ IS NOT IN THE LIBRARY"),
              std::string::npos);
}

// R-T2: E of a known sequence, the rectangle of all its frames' points: frame 1 reaches x 1,
// frame 2 x -0.5 and y 2, frame 3 x 1.5 and y -0.25 and 3.
TEST_F(SceneTest, RT2EnvelopeOfAKnownSequenceIsComputedExactly) {
    store_frames("KNOWN", {{{0, 1}, {1, 1}}, {{-0.5, 2}, {0.75, 2}}, {{0.25, 3}, {1.5, -0.25}}});
    SequenceFrames frames(area, lib, "KNOWN");
    const std::vector<std::string> before = live_blocks();
    const Rectangle r = scene::sequence_envelope(area, frames, "ZQENV");
    EXPECT_EQ(r.xmin.to_bits(), 0xC080'0000U); // -0.5
    EXPECT_EQ(r.xmax.to_bits(), 0x4118'0000U); // 1.5
    EXPECT_EQ(r.ymin.to_bits(), 0xC040'0000U); // -0.25
    EXPECT_EQ(r.ymax.to_bits(), 0x4130'0000U); // 3
    // Every frame was computed into core and freed again (that the routine charges its work is
    // SceneTest.RO3SceneRoutinesRunInTheSceneSegmentAndCharge's).
    EXPECT_EQ(live_blocks(), before);
}

// R-T2 on the shipped RUN (21 frames of the 16-limb MAN): E is exactly the extremes of the
// flesh points of its frames as computed into core, read back here by the host.
TEST_F(SceneTest, RT2EnvelopeOfRunHoldsEveryFleshPointOfItsFrames) {
    (void)batch::load_deck(*t.machine, area, lib, test::shipped_deck());
    SequenceFrames run(area, lib, "RUN");
    std::uint32_t xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (int k = 1; k <= run.frame_count(); ++k) {
        SequenceFrame f = run.frame(k, "F");
        for (const PicturePart& part : f.picture.parts) {
            const UpicArray u(area, part.handle);
            for (int row = u.first_flesh_row(); row <= u.rows_used(); ++row) {
                const UpicArray::PointE p = u.point_e(row);
                if (p.x.to_double() < lo_x) {
                    lo_x = p.x.to_double();
                    xmin = p.x.to_bits();
                }
                if (p.x.to_double() > hi_x) {
                    hi_x = p.x.to_double();
                    xmax = p.x.to_bits();
                }
                if (p.y.to_double() < lo_y) {
                    lo_y = p.y.to_double();
                    ymin = p.y.to_bits();
                }
                if (p.y.to_double() > hi_y) {
                    hi_y = p.y.to_double();
                    ymax = p.y.to_bits();
                }
            }
        }
        free_picture(area, f.picture);
    }
    const Rectangle r = scene::sequence_envelope(area, run, "ZQENV");
    EXPECT_EQ(r.xmin.to_bits(), xmin);
    EXPECT_EQ(r.xmax.to_bits(), xmax);
    EXPECT_EQ(r.ymin.to_bits(), ymin);
    EXPECT_EQ(r.ymax.to_bits(), ymax);
    // The feet at y = -3 and the head 5.95 inches above them (docs/batch-input.md).
    EXPECT_NEAR(r.ymin.to_double(), -3.0, 0.06);
}

// R-O3: the interpreter's routines run in the SCENE segment, a son of SEQ (read into the overlay
// area over PLAY's place), and every one charges more than its linkage.
TEST_F(SceneTest, RO3SceneRoutinesRunInTheSceneSegmentAndCharge) {
    store_box();
    ActivityTable tab = table({activity("A1", "BOX", 1, 2, {2, 1, 0, 1}, {2, 1, 0, 1})});
    emu::OverlaySupervisor& o = t.machine->overlays();
    o.set_charge_check(true);
    {
        SceneFrames scene(area, lib, tab);
        std::vector<PlacedPicture> p = scene.frame(2);
        free_placed(area, p);
    }
    std::string uncharged;
    for (const emu::UnchargedReturn& u : o.uncharged_returns()) {
        uncharged += u.function + " (" + std::to_string(u.count) + " times)\n";
    }
    EXPECT_EQ(uncharged, "");
    const emu::SegmentId segment = o.group_segment(static_cast<emu::GroupId>(Group::scene));
    EXPECT_EQ(o.place(segment).name, "SCENE");
    EXPECT_EQ(o.place(*o.place(segment).father).name, "SEQ");
    EXPECT_EQ(o.stats(segment).loads, 1U);
    // The calls into the group: the constructor, sequence_envelope (once, for BOX), frame()
    // and place() for its one activity.
    EXPECT_EQ(o.group_stats(static_cast<emu::GroupId>(Group::scene)).calls, 4U);
}

} // namespace
} // namespace anim
