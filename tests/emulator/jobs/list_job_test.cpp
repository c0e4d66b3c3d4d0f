// The main job: a card deck listed on the 1403, with emulated times.
#include "emulator/core/error.h"
#include "emulator/jobs/list_job.h"
#include "tapes/embedded_decks.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

std::string deck_of(int cards) {
    std::string text;
    for (int i = 1; i <= cards; ++i) {
        text += "CARD " + std::to_string(i) + "\n";
    }
    return text;
}

TEST(ListJob, ListsEveryCardWithItsNumber) {
    test::TestInstallation t;
    const ListJobReport r = run_list_job(*t.machine, "FIRST\nSECOND\nTHIRD\n", "T3");
    EXPECT_EQ(r.cards, 3u);
    const std::string paper = t.paper.str();
    EXPECT_NE(paper.find("M44 CARD LIST   DECK T3   PAGE 1"), std::string::npos) << paper;
    EXPECT_NE(paper.find("  0001  FIRST"), std::string::npos) << paper;
    EXPECT_NE(paper.find("  0003  THIRD"), std::string::npos) << paper;
    EXPECT_NE(t.typewriter.str().find("M44 LIST JOB ENDED: 3 CARDS LISTED"), std::string::npos);
}

TEST(ListJob, RunsAtTheReadersPaceWhilePrintingOverlaps) {
    test::TestInstallation t;
    const ListJobReport r = run_list_job(*t.machine, deck_of(20), "T20");
    ASSERT_EQ(r.cards, 20u);
    // The heading (one print cycle), then 20 reads at 60 ms with the prints hidden under them,
    // then the last line's print cycle, and 11.5 ms more: well under the 20 x (60 + 54.5) ms of
    // reading and printing in turn.
    const Ticks print_ns = dev::Printer1403::print_cycle_ns;
    EXPECT_EQ(r.listing_ns, 20 * 60 * ns_per_ms + 2 * print_ns + 11'481'972);
    EXPECT_EQ(r.cpu_ns, 7'546'000u);
    EXPECT_LT(r.cpu_ns, r.elapsed_ns);
}

TEST(ListJob, EmbeddedDemoDeckIsTheMainJobsInput) {
    test::TestInstallation t;
    const ListJobReport r = run_list_job(*t.machine, embedded_demo_deck(), "DEMO");
    EXPECT_EQ(r.cards, 23u);
    EXPECT_EQ(r.pages, 1u);
    EXPECT_EQ(t.machine->overlays().stats(*t.machine->overlays().find("LIST")).loads, 1u);
}

TEST(ListJob, SameDeckGivesTheSameBytesAndTimes) {
    test::TestInstallation a;
    test::TestInstallation b;
    const ListJobReport ra = run_list_job(*a.machine, deck_of(12), "D");
    const ListJobReport rb = run_list_job(*b.machine, deck_of(12), "D");
    EXPECT_EQ(ra.text(), rb.text());
    EXPECT_EQ(ra.elapsed_ns, rb.elapsed_ns);
    EXPECT_EQ(a.paper.str(), b.paper.str());
}

TEST(ListJob, AFullFormStartsANewPageWithAHeading) {
    test::TestInstallation t;
    const ListJobReport r = run_list_job(*t.machine, deck_of(70), "LONG");
    EXPECT_EQ(r.cards, 70u);
    EXPECT_EQ(r.pages, 2u);
    EXPECT_NE(t.paper.str().find("PAGE 2"), std::string::npos);
}

TEST(ListJob, BadDeckNamesTheCardAndReadsNothing) {
    test::TestInstallation t;
    const std::string deck = "GOOD\n" + std::string(81, 'X') + "\n";
    try {
        run_list_job(*t.machine, deck, "BAD.DECK");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("BAD.DECK"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("card 2"), std::string::npos) << e.what();
    }
    EXPECT_EQ(t.machine->reader().cards_read(), 0u);
}

} // namespace
} // namespace emu

namespace emu {
namespace {

TEST(ListJob, ARestoredMachineContinuesExactlyAsTheOriginal) {
    test::TestInstallation original;
    run_list_job(*original.machine, deck_of(5), "FIRST");
    StateArchive saved = StateArchive::for_save();
    original.machine->serialize(saved);

    test::TestInstallation restored;
    StateArchive load = StateArchive::for_load(saved.bytes());
    restored.machine->serialize(load);

    const ListJobReport a = run_list_job(*original.machine, deck_of(7), "SECOND");
    const ListJobReport b = run_list_job(*restored.machine, deck_of(7), "SECOND");
    EXPECT_EQ(a.text(), b.text());
    EXPECT_EQ(a.segment_load_ns, 0u); // LIST is still in core, in both
    EXPECT_EQ(original.machine->supervisor().cpu().total_ns(),
              restored.machine->supervisor().cpu().total_ns());
    StateArchive end_a = StateArchive::for_save();
    StateArchive end_b = StateArchive::for_save();
    original.machine->serialize(end_a);
    restored.machine->serialize(end_b);
    EXPECT_EQ(end_a.bytes(), end_b.bytes());
}

} // namespace
} // namespace emu
