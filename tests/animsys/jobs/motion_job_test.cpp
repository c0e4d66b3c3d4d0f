// The main job's emulated side (animsys/jobs/motion_job.h): the deck loaded, RUN mapped onto
// WOMAN, the pictures and the frames shown on the 2250, the frames plotted on the 835, the
// report printed on the 1403, the segments read from the system pack. R-Q6, R-Q1, R-U3, R-V3,
// R-V5, R-O3.
#include "animsys/jobs/motion_job.h"
#include "emulator/dasd/image_volume_store.h"
#include "tapes/embedded_decks.h"
#include "tests/support/animsys_area.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/test_installation.h"

#include <array>
#include <gtest/gtest.h>

namespace anim {
namespace {

struct Faces final : ShownPictureSink {
    std::vector<std::string> labels;
    std::vector<std::size_t> strokes;
    void shown(const ShownPicture& p) override {
        labels.push_back(p.label);
        strokes.push_back(p.face->strokes.size());
    }
};

struct Job {
    explicit Job(const std::filesystem::path& pack) {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        libraries.format();
    }
    MotionJobReport run(const MotionJobOptions& options) {
        return run_motion_job(*t.machine, services, libraries, area,
                              dev::parse_deck(emu::embedded_manwoman_deck(), "MANWOMAN"),
                              "MANWOMAN", options, &faces);
    }
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries libraries{*t.machine, services, 0};
    ArrayArea area{t.machine->supervisor()};
    Faces faces;
};

// R-Q6, R-Q1, R-U3, R-V3, R-V5: every 7th frame of RUN and WOMRUN (frames 1, 8, 15 of 21).
TEST(MotionJob, RQ6RunMappedShownFilmedAndReported) {
    emu::test::ScratchDir dir("m44_motion_");
    Job job(dir / "anim01.2314");
    const MotionJobReport r = job.run({.every_nth = 7});
    ASSERT_TRUE(r.load.load.has_value()) << r.load.error;
    ASSERT_TRUE(r.mapping.has_value());
    EXPECT_EQ(r.mapping->matched.size(), 10U);
    // Each frame's emulated figures. The buffer loads take a microsecond a byte (the 2250
    // buffer's pace) plus the 64.5 us every load takes; WOMAN's frames are a few vectors longer.
    // Each frame's generation includes its sequence's one-row entry decoded from the in-core
    // table, 36,250 ns (docs/cost-model.md, "The rest of the animation system's work").
    // The frames are computed in the PLAY pass while ANIM.BUFLOADS is open, so every chain walk
    // of the array area steps over its directory buffer *BLDIR too: each allocation's name
    // search and first fit (L, CLI, BC, AR: 5,750 ns a block) and each UPIC looked up by name
    // (L, CLI, BC, A: 6,250). A key frame's 33 allocations and 32 look-ups, 579,500 ns more;
    // an in-between's 50 and 64, 975,000.
    struct Shown {
        std::string sequence;
        int frame;
        emu::Ticks generation_ns;
        std::uint32_t buffer_bytes;
        emu::Ticks load_ns;
        emu::Ticks regeneration_ns;
    };
    const std::vector<Shown> shown{
        {"RUN", 1, 62'751'390, 350, 414'500, 1'077'246},
        // RUN 8: one endpoint 1 buffer unit lower than host double arithmetic gave (2 bytes of
        // the frame; docs/faithfulness.md, "The animation system's arithmetic").
        {"RUN", 8, 154'733'000, 350, 414'500, 1'106'473},
        {"RUN", 15, 164'726'060, 350, 414'500, 1'086'933},
        {"WOMRUN", 1, 63'636'660, 380, 444'500, 1'191'801},
        {"WOMRUN", 8, 156'634'470, 380, 444'500, 1'222'034},
        {"WOMRUN", 15, 166'627'530, 382, 446'500, 1'202'401},
    };
    ASSERT_EQ(r.frames.size(), shown.size());
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const FrameFigures& f = r.frames[i];
        const Shown& want = shown[i];
        EXPECT_EQ(f.sequence, want.sequence) << i;
        EXPECT_EQ(f.frame, want.frame) << i;
        EXPECT_EQ(f.generation_ns, want.generation_ns) << f.sequence << " " << f.frame;
        EXPECT_EQ(f.display.buffer_bytes, want.buffer_bytes) << f.sequence << " " << f.frame;
        EXPECT_EQ(f.display.load_ns, want.load_ns) << f.sequence << " " << f.frame;
        EXPECT_EQ(f.display.regeneration_ns, want.regeneration_ns) << f.sequence << " " << f.frame;
        EXPECT_FALSE(f.display.flicker); // a few hundred bytes refresh at 40 Hz
    }
    // Picture level with skeletons (R-U3), then the frames, then the FMT12 grid (R-V5).
    ASSERT_EQ(job.faces.labels.size(), 2U + 6U + 1U);
    EXPECT_EQ(job.faces.labels[0], "MAN");
    EXPECT_EQ(job.faces.labels[2], "RUN FRAME 1");
    EXPECT_EQ(job.faces.labels.back(), "RUN FMT12");
    ASSERT_TRUE(r.grid.has_value());
    EXPECT_EQ(r.grid->buffer_bytes, 5'364U); // the six frames small, with their labels
    // R-V2, R-V3: every frame shown was kept on the pack as its buffer load and played back.
    ASSERT_TRUE(r.playback.has_value());
    ASSERT_EQ(r.playback->frames.size(), r.frames.size());
    // Each frame's read from the pack, and its load: the same as when the frame was shown. (The
    // directory entry written after each recorded list, and the directory read before the
    // playback, leave the disk where the first read finds its block sooner.)
    const std::array<emu::Ticks, 6> read_ns{11'965'215, 33'206'084, 28'631'883,
                                            24'872'752, 20'298'551, 16'539'420};
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        EXPECT_EQ(r.playback->frames[i].label,
                  r.frames[i].sequence + " FRAME " + std::to_string(r.frames[i].frame));
        EXPECT_EQ(r.playback->frames[i].bytes, r.frames[i].display.buffer_bytes);
        EXPECT_EQ(r.playback->frames[i].read_ns, read_ns[i]) << i;
        EXPECT_EQ(r.playback->frames[i].load_ns, r.frames[i].display.load_ns) << i;
        EXPECT_EQ(r.playback->frames[i].late_ns, 0) << i;
    }
    // Every read and load is within its 41.7 ms: all six on time, six 24ths of a second.
    EXPECT_EQ(r.playback->on_time(), 6);
    EXPECT_EQ(r.playback->elapsed_ns, 249'999'996);
    EXPECT_EQ(r.playback->achieved_millihertz(), 24'000U);
    // The 835 exposed a film frame for every frame shown.
    EXPECT_EQ(r.film.size(), 6U);
    EXPECT_EQ(job.t.machine->plotter().take_frames().size(), 6U);
    // The segments came from the system pack, each loaded once (R-O3).
    ASSERT_EQ(r.segments.size(), 9U);
    // Each segment once: the job's phases run in order (LOAD, MAP, then SEQ with PLAY, then
    // FILM over PLAY, then REPORT over LOAD and SEQ) and none comes back to a segment it left.
    // (FILM's and REPORT's times moved when the deck scan and the decodes were charged, FILM's
    // again when the PLAY pass made and freed *BLDIR (two more root entries, one more of PLAY's,
    // the open), and when the packages' arithmetic went onto the unit: their reads begin at other
    // angles of the pack.)
    // The root was read from the 2540's binary deck (270 cards, a card cycle each) when the
    // libraries were formatted, before the system pack held it; the others from the pack.
    // MEASURE and SCENE are not called by this job (SCENE, the last segment of the structure,
    // is placed after the others at SEQ's end, over its brothers, and moves none of them).
    const std::vector<std::string> segments{
        "ANIMROOT (ROOT)   X'00A50'  21600 BYTES    3818 ENTRIES   1 LOADS  16200.637 MS",
        "LOAD     -        X'0A000'  13912 BYTES       3 ENTRIES   1 LOADS     61.969 MS",
        "MAP      -        X'0D658'   4240 BYTES       1 ENTRIES   1 LOADS     51.314 MS",
        "SEQ      -        X'0A000'  16080 BYTES    1501 ENTRIES   1 LOADS     99.939 MS",
        "PLAY     SEQ      X'0DED0'   6960 BYTES      20 ENTRIES   1 LOADS     25.000 MS",
        "FILM     SEQ      X'0DED0'   5040 BYTES       8 ENTRIES   1 LOADS     93.270 MS",
        "MEASURE  SEQ      X'0DED0'   4480 BYTES       0 ENTRIES   0 LOADS      0.000 MS",
        "REPORT   -        X'0A000'   2600 BYTES       1 ENTRIES   1 LOADS     58.484 MS",
        "SCENE    SEQ      X'0DED0'   6696 BYTES       0 ENTRIES   0 LOADS      0.000 MS"};
    EXPECT_EQ(r.segments, segments);
    // The report on the 1403: the frame table and the core map.
    const std::string paper = job.t.paper.str();
    EXPECT_NE(paper.find("M44 MOTION JOB"), std::string::npos);
    EXPECT_NE(paper.find("WOMRUN      8"), std::string::npos);
    EXPECT_NE(paper.find("ARRAY AREA"), std::string::npos);
    // Nothing of the job is left in core but the free area.
    EXPECT_EQ(r.at_end.usage.arrays, 0U) << r.at_end.text;
    EXPECT_EQ(r.busiest.usage.arrays, 309U); // the most arrays in core at once, *BLDIR among them
}

// The same inputs give the same figures (deterministic emulated time).
TEST(MotionJob, TheSameDeckGivesTheSameFigures) {
    emu::test::ScratchDir dir("m44_motion_");
    Job first(dir / "a.2314");
    Job second(dir / "b.2314");
    const MotionJobOptions options{.every_nth = 10, .film = false};
    const MotionJobReport a = first.run(options);
    const MotionJobReport b = second.run(options);
    EXPECT_EQ(a.frame_table(), b.frame_table());
    EXPECT_EQ(a.elapsed_ns, b.elapsed_ns);
    EXPECT_EQ(first.t.paper.str(), second.t.paper.str());
}

} // namespace
} // namespace anim

namespace anim {
namespace {

// R-O3, R-M1: the job in checking mode, every frame shown and filmed. Every routine of the
// animation system that the job calls charges something besides its linkage.
TEST(MotionJob, RO3EveryRoutineTheJobCallsCharges) {
    emu::test::ScratchDir dir("m44_motion_check_");
    Job job(dir / "anim01.2314");
    job.t.machine->overlays().set_charge_check(true);
    const MotionJobReport r = job.run({.every_nth = 1});
    ASSERT_TRUE(r.load.load.has_value()) << r.load.error;
    std::string uncharged;
    for (const emu::UnchargedReturn& u : job.t.machine->overlays().uncharged_returns()) {
        uncharged += u.function + " (" + std::to_string(u.count) + " times)\n";
    }
    EXPECT_EQ(uncharged, "");
}

} // namespace
} // namespace anim
