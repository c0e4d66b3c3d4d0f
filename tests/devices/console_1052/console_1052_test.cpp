// Tests for the IBM 1052-7 console printer-keyboard (command codes of the Reference Data card
// GX20-1703), run against FakeSubchannel: writes at 14.8 characters a second with and without
// carrier return, reads from a script or a stream, CANCEL, the empty keyboard, sense and the
// snapshot round trip.
#include "devices/common/sense.h"
#include "devices/console_1052/console_1052.h"
#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"
#include "tests/support/fake_subchannel.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace dev {
namespace {

using emu::UnitStatus;

constexpr std::uint8_t write_auto_return = 0x09;
constexpr std::uint8_t write_no_return = 0x01;
constexpr std::uint8_t read_inquiry = 0x0A;
constexpr std::uint8_t uc = UnitStatus::unit_check;
constexpr emu::Ticks c = Console1052::character_ns;

emu::Ticks carrier_return_from(std::uint32_t column) {
    return Console1052::carrier_return_base_ns + column * Console1052::carrier_return_per_column_ns;
}

std::vector<std::uint8_t> ebcdic(std::string_view text) {
    return emu::latin1_to_ebcdic(text);
}

struct Rig {
    std::ostringstream paper;
    Console1052 console;
    test::FakeSubchannel sub;
    emu::Ticks started_ns = 0;

    explicit Rig(std::istream* keyboard = nullptr) : console(paper, keyboard), sub(console) {}

    UnitStatus run(std::uint8_t command, std::vector<std::uint8_t> data, std::uint16_t count) {
        sub.clear_presented();
        started_ns = sub.now();
        UnitStatus all = sub.start(command, count, std::move(data));
        sub.run();
        for (const auto& p : sub.presented()) {
            all = all | p.status;
        }
        return all;
    }
    UnitStatus write(std::uint8_t command, std::string_view text) {
        return run(command, ebcdic(text), static_cast<std::uint16_t>(text.size()));
    }
    UnitStatus read(std::uint16_t count) { return run(read_inquiry, {}, count); }
    // Time from the start of the last run() to its ending status.
    emu::Ticks elapsed_ns() const {
        const auto last = sub.last_presented();
        return last ? last->when_ns - started_ns : 0;
    }
};

TEST(Console1052, CharacterTime) {
    EXPECT_EQ(Console1052::character_ns, 67'567'568u); // 1 s / 14.8
}

TEST(Console1052, WriteWithCarrierReturn) {
    Rig rig;
    EXPECT_TRUE(rig.sub.start(write_auto_return, 5, ebcdic("HELLO")).zero());
    EXPECT_TRUE(rig.console.busy());
    rig.sub.run();
    ASSERT_EQ(rig.sub.presented().size(), 1u);
    EXPECT_EQ(rig.sub.presented()[0].status, emu::ce_de);
    EXPECT_EQ(rig.sub.presented()[0].when_ns, 5 * c + carrier_return_from(5));
    EXPECT_FALSE(rig.sub.incorrect_length());
    EXPECT_EQ(rig.paper.str(), "HELLO\n");
    EXPECT_EQ(rig.console.column(), 0u);
}

TEST(Console1052, WriteWithoutCarrierReturnLeavesTheCarrierWhereItIs) {
    Rig rig;
    EXPECT_EQ(rig.write(write_no_return, "READY "), emu::ce_de);
    EXPECT_EQ(rig.elapsed_ns(), 6 * c);
    EXPECT_EQ(rig.console.column(), 6u);
    rig.write(write_auto_return, "GO");
    EXPECT_EQ(rig.elapsed_ns(), 2 * c + carrier_return_from(8));
    EXPECT_EQ(rig.paper.str(), "READY GO\n");
}

TEST(Console1052, FunctionCodesInAWrite) {
    Rig rig;
    // A, new line, B, tab, C, control code (strikes nothing), lower-case d, cent sign.
    rig.run(write_no_return, {0xC1, 0x15, 0xC2, 0x05, 0xC3, 0x00, 0x84, 0x4A}, 8);
    EXPECT_EQ(rig.paper.str(), "A\nB       Cd\xC2\xA2");
    EXPECT_EQ(rig.elapsed_ns(), carrier_return_from(1) + 6 * c + c);
    EXPECT_EQ(rig.console.column(), 11u);
}

TEST(Console1052, ReadFromTheScriptSendsTheLineAndEchoesIt) {
    Rig rig;
    rig.console.add_script_line("YES");
    EXPECT_TRUE(rig.sub.start(read_inquiry, 10).zero());
    rig.sub.run();
    ASSERT_EQ(rig.sub.presented().size(), 1u);
    EXPECT_EQ(rig.sub.presented()[0].status, emu::ce_de);
    EXPECT_EQ(rig.sub.presented()[0].when_ns, 3 * c + carrier_return_from(3));
    EXPECT_EQ(rig.sub.stored(), ebcdic("YES"));
    EXPECT_EQ(rig.sub.residual_count(), 7u); // the channel's incorrect length
    EXPECT_EQ(rig.paper.str(), "YES\n");
    EXPECT_EQ(rig.console.script_lines_left(), 0u);
}

TEST(Console1052, AReadStopsWhenTheCountIsUsed) {
    Rig rig;
    rig.console.add_script_line("LONGER");
    EXPECT_EQ(rig.read(4), emu::ce_de);
    EXPECT_EQ(rig.sub.stored(), ebcdic("LONG"));
    EXPECT_FALSE(rig.sub.incorrect_length());
    EXPECT_EQ(rig.elapsed_ns(), 4 * c + carrier_return_from(4));
}

TEST(Console1052, AnEmptyLineIsEndAtOnce) {
    Rig rig;
    rig.console.add_script_line("");
    EXPECT_EQ(rig.read(20), emu::ce_de);
    EXPECT_EQ(rig.sub.bytes_moved(), 0u);
    EXPECT_EQ(rig.elapsed_ns(), carrier_return_from(0));
}

TEST(Console1052, AnExhaustedScriptIsInterventionRequired) {
    Rig rig;
    rig.console.add_script_line("ONLY");
    rig.read(10);
    EXPECT_EQ(rig.sub.start(read_inquiry, 10), UnitStatus{uc});
    EXPECT_EQ(rig.sub.pending_events(), 0u);
    EXPECT_FALSE(rig.console.busy());
    EXPECT_EQ(rig.sub.start(0x04, 1), emu::ce_de);
    EXPECT_EQ(rig.sub.stored(), std::vector<std::uint8_t>{Sense::intervention_required});
}

TEST(Console1052, CancelIsUnitException) {
    Rig rig;
    rig.console.add_script_line("\\cancel");
    EXPECT_EQ(rig.read(10), emu::ce_de | UnitStatus{UnitStatus::unit_exception});
    EXPECT_EQ(rig.sub.bytes_moved(), 0u);
    EXPECT_EQ(rig.elapsed_ns(), c);
}

TEST(Console1052, ReadFromTheKeyboardStream) {
    std::istringstream keyboard("first\r\nsecond\n");
    Rig rig(&keyboard);
    rig.read(80);
    EXPECT_EQ(rig.sub.stored(), ebcdic("first"));
    EXPECT_EQ(rig.paper.str(), ""); // the terminal showed it already
    rig.console.echo_keyboard_input(true);
    rig.read(80);
    EXPECT_EQ(rig.sub.stored(), ebcdic("second"));
    EXPECT_EQ(rig.paper.str(), "second\n");
    // End of the stream: nobody will answer.
    EXPECT_EQ(rig.sub.start(read_inquiry, 80), UnitStatus{uc});
}

TEST(Console1052, TheScriptComesBeforeTheKeyboard) {
    std::istringstream keyboard("typed\n");
    Rig rig(&keyboard);
    rig.console.add_script_line("scripted");
    rig.read(80);
    EXPECT_EQ(rig.sub.stored(), ebcdic("scripted"));
    rig.read(80);
    EXPECT_EQ(rig.sub.stored(), ebcdic("typed"));
}

TEST(Console1052, AKeyboardLineWithACharacterThe1052LacksIsRefused) {
    std::istringstream keyboard("price \xE2\x82\xAC"
                                "5\nprice 5\n");
    Rig rig(&keyboard);
    rig.read(80);
    EXPECT_EQ(rig.sub.stored(), ebcdic("price 5"));
    EXPECT_EQ(rig.paper.str(), "\a");
    EXPECT_NE(rig.console.last_input_error().find("keyboard line 1, column 7"), std::string::npos)
        << rig.console.last_input_error();
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
    const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

TEST(Console1052, LoadScript) {
    Rig rig;
    rig.console.load_script(write_file("console_ok.txt", "R 00,'GO'\r\n\\cancel\n"));
    EXPECT_EQ(rig.console.script_lines_left(), 2u);
    rig.read(80);
    EXPECT_EQ(rig.sub.stored(), ebcdic("R 00,'GO'"));
    EXPECT_TRUE(rig.read(80).has(UnitStatus::unit_exception));
}

TEST(Console1052, AScriptCharacterEbcdicCannotHoldIsAnErrorNamingLineAndColumn) {
    Rig rig;
    try {
        rig.console.load_script(write_file("console_bad.txt", "OK\nOK\nA\xE2\x82\xAC\n"));
        FAIL() << "no error";
    } catch (const emu::InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("console_bad.txt"), std::string::npos) << message;
        EXPECT_NE(message.find("line 3, column 2"), std::string::npos) << message;
    }
    EXPECT_EQ(rig.console.script_lines_left(), 0u);
    EXPECT_THROW(rig.console.add_script_line("\xFF"), emu::InputError);
    EXPECT_THROW(rig.console.load_script(std::filesystem::path(testing::TempDir()) / "nothing"),
                 emu::InputError);
}

TEST(Console1052, AlarmNoOperationAndSense) {
    Rig rig;
    EXPECT_EQ(rig.sub.start(0x0B, 1), emu::ce_de);
    EXPECT_EQ(rig.paper.str(), "\a");
    EXPECT_EQ(rig.sub.start(0x03, 1), emu::ce_de);
    EXPECT_EQ(rig.sub.start(0x04, 1), emu::ce_de);
    EXPECT_EQ(rig.sub.stored(), std::vector<std::uint8_t>{0x00});
}

TEST(Console1052, OtherCommandsAreRejectedAndSenseSaysSo) {
    for (const std::uint8_t command :
         {0x02, 0x05, 0x06, 0x0C, 0x11, 0x19, 0x1A, 0x13, 0x14, 0x8A, 0x41, 0xFF}) {
        Rig rig;
        EXPECT_EQ(rig.sub.start(command, 1, {0xC1}), UnitStatus{uc}) << int(command);
        EXPECT_EQ(rig.sub.start(0x04, 1), emu::ce_de);
        EXPECT_EQ(rig.sub.stored(), std::vector<std::uint8_t>{Sense::command_reject});
        EXPECT_EQ(rig.paper.str(), "");
    }
}

TEST(Console1052, BusyWhileTyping) {
    Rig rig;
    rig.sub.start(write_auto_return, 3, ebcdic("ABC"));
    test::FakeSubchannel other(rig.console);
    EXPECT_EQ(other.start(write_auto_return, 1, ebcdic("X")), UnitStatus{UnitStatus::busy});
    rig.sub.run();
    EXPECT_FALSE(rig.console.busy());
}

TEST(Console1052, HaltAndSystemReset) {
    Rig rig;
    rig.sub.start(write_auto_return, 3, ebcdic("ABC"));
    rig.sub.run_until(c); // two characters typed
    rig.console.halt(rig.sub);
    EXPECT_FALSE(rig.console.busy());
    EXPECT_EQ(rig.sub.pending_events(), 0u);
    EXPECT_EQ(rig.paper.str(), "AB");
    rig.sub.start(write_auto_return, 1, ebcdic("X"));
    rig.console.system_reset();
    rig.sub.run();
    EXPECT_TRUE(rig.sub.presented().empty());
}

TEST(Console1052, ModelAndRate) {
    std::ostringstream paper;
    Console1052 console(paper);
    EXPECT_EQ(console.model(), "1052-7");
    EXPECT_EQ(console.data_rate_bytes_per_s(), 15u);
}

std::vector<std::uint8_t> save(Console1052& console) {
    emu::StateArchive archive = emu::StateArchive::for_save();
    console.serialize(archive);
    return archive.bytes();
}

TEST(Console1052, SnapshotRoundTrip) {
    Rig rig;
    rig.console.add_script_line("FIRST");
    rig.console.add_script_line("\\cancel");
    rig.console.add_script_line("THIRD");
    rig.write(write_no_return, "ID? ");
    rig.sub.start(read_inquiry, 80);
    rig.sub.run_until(rig.sub.now() + 2 * c); // mid-line: "FI" typed
    const std::vector<std::uint8_t> first = save(rig.console);

    std::ostringstream other_paper;
    Console1052 fresh(other_paper);
    emu::StateArchive loader = emu::StateArchive::for_load(first);
    fresh.serialize(loader);
    EXPECT_TRUE(loader.at_end());
    EXPECT_EQ(save(fresh), first);
    EXPECT_TRUE(fresh.busy());
    EXPECT_EQ(fresh.column(), 6u);
    EXPECT_EQ(fresh.script_lines_left(), 2u);
}

} // namespace
} // namespace dev
