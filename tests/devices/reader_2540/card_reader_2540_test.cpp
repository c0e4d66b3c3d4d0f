// Tests for the IBM 2540 card reader on the 2821 (GA24-3312 command codes, A21-9033 END OF FILE
// key), run against FakeSubchannel: command codes, the 60 ms card cycle, the 80-byte record, the
// end of the deck, deck errors, sense and the snapshot round trip.
#include "devices/common/sense.h"
#include "devices/reader_2540/card_reader_2540.h"
#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"
#include "tests/support/fake_subchannel.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace dev {
namespace {

using emu::UnitStatus;

constexpr std::uint8_t unit_check = UnitStatus::unit_check;

std::filesystem::path write_file(const std::string& name, const std::string& text) {
    const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

CardImage card_of(std::string_view text) {
    CardImage card;
    card.fill(0x40);
    const std::vector<std::uint8_t> bytes = emu::latin1_to_ebcdic(text);
    std::copy(bytes.begin(), bytes.end(), card.begin());
    return card;
}

std::vector<std::uint8_t> bytes_of(const CardImage& card) {
    return {card.begin(), card.end()};
}

TEST(CardReader2540, ReadTakesOneCardCycleAndSendsTheWholeCard) {
    CardReader2540 reader;
    reader.load_cards({card_of("HELLO")});
    test::FakeSubchannel sub(reader);
    EXPECT_TRUE(sub.start(0x02, 80).zero());
    EXPECT_TRUE(reader.busy());
    sub.run();
    ASSERT_EQ(sub.presented().size(), 1u);
    EXPECT_EQ(sub.presented()[0].status, emu::ce_de);
    EXPECT_EQ(sub.presented()[0].when_ns, 60'000'000u);
    EXPECT_EQ(sub.stored(), bytes_of(card_of("HELLO")));
    EXPECT_FALSE(sub.incorrect_length());
    EXPECT_FALSE(reader.busy());
    EXPECT_EQ(reader.cards_read(), 1u);
    EXPECT_EQ(reader.cards_in_hopper(), 0u);
    EXPECT_EQ(reader.cards_in_stacker(0), 1u);
}

TEST(CardReader2540, TransferOverlapsTheFeedCycle) {
    CardReader2540 reader;
    reader.load_cards({card_of("A")});
    test::FakeSubchannel sub(reader);
    sub.set_ns_per_byte(20'000); // the standard multiplexor in byte mode: 1.6 ms a card
    sub.start(0x02, 80);
    sub.run();
    ASSERT_EQ(sub.presented().size(), 1u);
    EXPECT_EQ(sub.presented()[0].when_ns, 60'000'000u); // still 1,000 cards a minute
}

TEST(CardReader2540, ASlowChannelStretchesTheRead) {
    CardReader2540 reader;
    reader.load_cards({card_of("A")});
    test::FakeSubchannel sub(reader);
    sub.set_ns_per_byte(400'000); // 32 ms for the card: more than the 20 ms left of the cycle
    sub.start(0x02, 80);
    sub.run();
    ASSERT_EQ(sub.presented().size(), 1u);
    EXPECT_EQ(sub.presented()[0].when_ns, CardReader2540::read_station_ns + 80u * 400'000u);
}

TEST(CardReader2540, TheDeviceOffersEightyBytesWhateverTheCount) {
    CardReader2540 reader;
    reader.load_cards({card_of("1"), card_of("2")});
    test::FakeSubchannel sub(reader);
    sub.start(0x02, 100);
    sub.run();
    EXPECT_EQ(sub.bytes_moved(), 80u);
    EXPECT_EQ(sub.residual_count(), 20u);
    EXPECT_FALSE(sub.device_had_more());

    sub.start(0x02, 40);
    sub.run();
    EXPECT_EQ(sub.bytes_moved(), 40u);
    EXPECT_TRUE(sub.device_had_more());
}

TEST(CardReader2540, StackerBitsSelectTheStacker) {
    CardReader2540 reader;
    reader.load_cards({card_of("1"), card_of("2"), card_of("3")});
    test::FakeSubchannel sub(reader);
    for (const std::uint8_t command : {0x02, 0x42, 0x82}) {
        EXPECT_TRUE(sub.start(command, 80).zero()) << int(command);
        sub.run();
    }
    EXPECT_EQ(reader.cards_in_stacker(0), 1u);
    EXPECT_EQ(reader.cards_in_stacker(1), 1u);
    EXPECT_EQ(reader.cards_in_stacker(2), 1u);
}

TEST(CardReader2540, FeedIsImmediateAndEndsAtTheEndOfTheCycle) {
    CardReader2540 reader;
    reader.load_cards({card_of("X")});
    test::FakeSubchannel sub(reader);
    EXPECT_EQ(sub.start(0x63, 1), UnitStatus{UnitStatus::channel_end});
    sub.run();
    ASSERT_EQ(sub.presented().size(), 1u);
    EXPECT_EQ(sub.presented()[0].status, UnitStatus{UnitStatus::device_end});
    EXPECT_EQ(sub.presented()[0].when_ns, 60'000'000u);
    EXPECT_EQ(sub.bytes_moved(), 0u);
    EXPECT_EQ(reader.cards_in_stacker(1), 1u);
    EXPECT_EQ(reader.cards_read(), 0u);
}

TEST(CardReader2540, NoOperationAndSense) {
    CardReader2540 reader;
    test::FakeSubchannel sub(reader);
    EXPECT_EQ(sub.start(0x03, 1), emu::ce_de);
    EXPECT_EQ(sub.start(0x04, 1), emu::ce_de);
    EXPECT_EQ(sub.stored(), std::vector<std::uint8_t>{0x00});
}

TEST(CardReader2540, OtherCommandsAreRejected) {
    // Write and punch codes, data mode 2 (feature not installed), SS = 11, stray control codes.
    for (const std::uint8_t command :
         {0x01, 0x09, 0x22, 0x62, 0xC2, 0xE2, 0x12, 0x0A, 0x43, 0x13, 0xE3, 0x0C, 0x14, 0x06}) {
        CardReader2540 reader;
        reader.load_cards({card_of("X")});
        test::FakeSubchannel sub(reader);
        EXPECT_EQ(sub.start(command, 80), UnitStatus{unit_check}) << int(command);
        EXPECT_EQ(reader.cards_in_hopper(), 1u);
        EXPECT_EQ(sub.start(0x04, 1), emu::ce_de);
        EXPECT_EQ(sub.stored(), std::vector<std::uint8_t>{Sense::command_reject});
    }
}

TEST(CardReader2540, SenseReportsACommandRejectOnce) {
    CardReader2540 reader;
    test::FakeSubchannel sub(reader);
    sub.start(0x01, 80);
    sub.start(0x04, 1);
    EXPECT_EQ(sub.stored(), std::vector<std::uint8_t>{0x80});
    sub.start(0x04, 1);
    EXPECT_EQ(sub.stored(), std::vector<std::uint8_t>{0x00});
}

TEST(CardReader2540, EndOfFileGivesUnitExceptionOnTheReadAfterTheLastCard) {
    CardReader2540 reader;
    reader.load_cards({card_of("LAST")});
    test::FakeSubchannel sub(reader);
    sub.start(0x02, 80);
    sub.run();
    EXPECT_EQ(sub.start(0x02, 80), emu::ce_de | UnitStatus{UnitStatus::unit_exception});
    EXPECT_EQ(sub.bytes_moved(), 0u);
    EXPECT_FALSE(reader.busy());
}

TEST(CardReader2540, WithoutEndOfFileAnEmptyHopperIsInterventionRequired) {
    CardReader2540 reader;
    reader.press_end_of_file(false);
    test::FakeSubchannel sub(reader);
    EXPECT_EQ(sub.start(0x02, 80), UnitStatus{unit_check});
    EXPECT_EQ(sub.pending_events(), 0u);
    sub.start(0x04, 1);
    EXPECT_EQ(sub.stored(), std::vector<std::uint8_t>{Sense::intervention_required});
    // The operator places more cards: the reader reads again.
    reader.load_cards({card_of("MORE")});
    EXPECT_TRUE(sub.start(0x02, 80).zero());
    sub.run();
    EXPECT_EQ(sub.stored(), bytes_of(card_of("MORE")));
}

TEST(CardReader2540, BusyWhileACardIsInTheFeed) {
    CardReader2540 reader;
    reader.load_cards({card_of("1"), card_of("2")});
    test::FakeSubchannel sub(reader);
    sub.start(0x02, 80);
    test::FakeSubchannel other(reader);
    EXPECT_EQ(other.start(0x02, 80), UnitStatus{UnitStatus::busy});
    sub.run();
    EXPECT_EQ(reader.cards_in_hopper(), 1u);
}

TEST(CardReader2540, LoadDeckPadsShortLinesWithBlanks) {
    const auto path = write_file("deck_ok.txt", "// JOB\r\n\nLOWER case \xC2\xA2\n");
    CardReader2540 reader;
    reader.load_deck(path);
    EXPECT_EQ(reader.cards_in_hopper(), 3u);
    test::FakeSubchannel sub(reader);
    std::vector<std::vector<std::uint8_t>> cards;
    for (int i = 0; i < 3; ++i) {
        sub.start(0x02, 80);
        sub.run();
        cards.push_back(sub.stored());
    }
    EXPECT_EQ(cards[0], bytes_of(card_of("// JOB")));
    EXPECT_EQ(cards[1], bytes_of(card_of("")));
    CardImage third = card_of("LOWER case ");
    third[11] = 0x4A; // the cent sign
    EXPECT_EQ(cards[2], bytes_of(third));
}

TEST(CardReader2540, LoadDeckAppendsToTheHopper) {
    CardReader2540 reader;
    reader.load_cards({card_of("FIRST")});
    reader.load_deck(write_file("deck_append.txt", "SECOND\n"));
    test::FakeSubchannel sub(reader);
    sub.start(0x02, 80);
    sub.run();
    EXPECT_EQ(sub.stored(), bytes_of(card_of("FIRST")));
    sub.start(0x02, 80);
    sub.run();
    EXPECT_EQ(sub.stored(), bytes_of(card_of("SECOND")));
}

TEST(CardReader2540, AnOverlongCardIsAnErrorNamingFileAndCard) {
    const std::string long_line(81, 'X');
    const auto path = write_file("deck_long.txt", "ONE\nTWO\n" + long_line + "\nFOUR\n");
    CardReader2540 reader;
    try {
        reader.load_deck(path);
        FAIL() << "no error";
    } catch (const emu::InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("deck_long.txt"), std::string::npos) << message;
        EXPECT_NE(message.find("card 3"), std::string::npos) << message;
        EXPECT_NE(message.find("81 columns"), std::string::npos) << message;
    }
    EXPECT_EQ(reader.cards_in_hopper(), 0u); // the whole deck is refused
}

TEST(CardReader2540, ExactlyEightyColumnsIsACard) {
    CardReader2540 reader;
    reader.load_deck(write_file("deck_80.txt", std::string(80, '9') + "\n"));
    EXPECT_EQ(reader.cards_in_hopper(), 1u);
}

TEST(CardReader2540, ACharacterEbcdicCannotHoldIsAnErrorNamingCardAndColumn) {
    const auto path = write_file("deck_euro.txt", "FINE\nCOST\xE2\x82\xAC\n");
    CardReader2540 reader;
    try {
        reader.load_deck(path);
        FAIL() << "no error";
    } catch (const emu::InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("deck_euro.txt"), std::string::npos) << message;
        EXPECT_NE(message.find("card 2, column 5"), std::string::npos) << message;
        EXPECT_NE(message.find("U+20AC"), std::string::npos) << message;
    }
    EXPECT_EQ(reader.cards_in_hopper(), 0u);
}

TEST(CardReader2540, ParseDeckSplitsLinesAndNamesTheDeckInErrors) {
    EXPECT_EQ(parse_deck("ONE\nTWO\nTHREE", "t").size(), 3u);
    EXPECT_EQ(parse_deck("ONE\r\nTWO\r\n", "t").size(), 2u);
    EXPECT_EQ(parse_deck("\xEF\xBB\xBFONE\n\n", "t").at(0), card_of("ONE"));
    EXPECT_TRUE(parse_deck("", "t").empty());
    try {
        parse_deck("OK\n\xC3(\n", "inline deck");
        FAIL() << "no error";
    } catch (const emu::InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("'inline deck', card 2, column 1"), std::string::npos) << message;
        EXPECT_NE(message.find("malformed UTF-8"), std::string::npos) << message;
    }
}

TEST(CardReader2540, AMissingDeckIsAnError) {
    CardReader2540 reader;
    EXPECT_THROW(reader.load_deck(std::filesystem::path(testing::TempDir()) / "no_such_deck"),
                 emu::InputError);
}

TEST(CardReader2540, HaltStopsTheReadAndStacksTheCard) {
    CardReader2540 reader;
    reader.load_cards({card_of("1")});
    test::FakeSubchannel sub(reader);
    sub.start(0x02, 80);
    reader.halt(sub);
    EXPECT_FALSE(reader.busy());
    EXPECT_EQ(sub.pending_events(), 0u);
    EXPECT_EQ(reader.cards_in_stacker(0), 1u);
    EXPECT_TRUE(sub.presented().empty());
}

TEST(CardReader2540, EventsFromBeforeASystemResetAreIgnored) {
    CardReader2540 reader;
    reader.load_cards({card_of("1")});
    test::FakeSubchannel sub(reader);
    sub.start(0x02, 80);
    reader.system_reset();
    sub.run();
    EXPECT_TRUE(sub.presented().empty());
    EXPECT_EQ(sub.bytes_moved(), 0u);
}

TEST(CardReader2540, ModelAndRate) {
    CardReader2540 reader;
    EXPECT_EQ(reader.model(), "2540");
    EXPECT_EQ(reader.data_rate_bytes_per_s(), 1'333u);
    EXPECT_EQ(CardReader2540::card_cycle_ns, 60'000'000u);
}

std::vector<std::uint8_t> save(CardReader2540& reader) {
    emu::StateArchive archive = emu::StateArchive::for_save();
    reader.serialize(archive);
    return archive.bytes();
}

TEST(CardReader2540, SnapshotRoundTrip) {
    CardReader2540 reader;
    reader.load_cards({card_of("ONE"), card_of("TWO"), card_of("THREE")});
    reader.press_end_of_file(false);
    test::FakeSubchannel sub(reader);
    sub.start(0x42, 80);
    sub.run();
    sub.start(0x82, 80); // mid-operation: a card in the feed
    const std::vector<std::uint8_t> first = save(reader);

    CardReader2540 fresh;
    emu::StateArchive loader = emu::StateArchive::for_load(first);
    fresh.serialize(loader);
    EXPECT_TRUE(loader.at_end());
    EXPECT_EQ(save(fresh), first);
    EXPECT_EQ(fresh.cards_in_hopper(), 1u);
    EXPECT_TRUE(fresh.busy());
    EXPECT_FALSE(fresh.end_of_file_pressed());
}

TEST(CardReader2540, ASnapshotOfAnotherDeviceIsRefused) {
    emu::StateArchive archive = emu::StateArchive::for_save();
    archive.tag("1403", 1);
    CardReader2540 reader;
    emu::StateArchive loader = emu::StateArchive::for_load(archive.bytes());
    EXPECT_THROW(reader.serialize(loader), emu::StateError);
}

} // namespace
} // namespace dev
