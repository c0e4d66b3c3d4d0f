// Tests for the IBM 1403-N1 printer on the 2821 (GA24-3312 command codes, GA24-3073 carriage
// tape), run against FakeSubchannel: command codes, print-cycle and skip timing, the 132-byte
// line, carriage control with the channel-12 unit exception, the text output and snapshots.
#include "devices/common/sense.h"
#include "devices/printer_1403/printer_1403.h"
#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"
#include "tests/support/fake_subchannel.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace dev {
namespace {

using emu::UnitStatus;

constexpr std::uint8_t write_space_1 = 0x09;
constexpr std::uint8_t write_no_space = 0x01;
constexpr std::uint8_t skip_1_immediate = 0x8B;
constexpr std::uint8_t space_1_immediate = 0x0B;
constexpr std::uint8_t ce = UnitStatus::channel_end;
constexpr std::uint8_t de = UnitStatus::device_end;
constexpr std::uint8_t ue = UnitStatus::unit_exception;
constexpr std::uint8_t uc = UnitStatus::unit_check;

std::vector<std::uint8_t> line_of(std::string_view text, std::size_t length = 132) {
    std::vector<std::uint8_t> line = emu::latin1_to_ebcdic(text);
    line.resize(length, 0x40);
    return line;
}

struct Rig {
    std::ostringstream paper;
    Printer1403 printer;
    test::FakeSubchannel sub;

    explicit Rig(CarriageTape tape = CarriageTape::standard_form())
        : printer(paper, std::move(tape)), sub(printer) {}

    // Runs one command to its device end and returns all status it presented.
    UnitStatus run(std::uint8_t command, std::vector<std::uint8_t> data = {},
                   std::uint16_t count = 132) {
        sub.clear_presented();
        started_ns = sub.now();
        UnitStatus all = sub.start(command, count, std::move(data));
        sub.run();
        for (const auto& p : sub.presented()) {
            all = all | p.status;
        }
        return all;
    }
    void print(std::string_view text, std::uint8_t command = write_space_1) {
        run(command, line_of(text));
    }
    // Time from the start of the last run() to its device end.
    emu::Ticks device_end_after_ns() const {
        const auto device_end = sub.first_with(emu::UnitStatus::device_end);
        return device_end ? device_end->when_ns - started_ns : 0;
    }

    emu::Ticks started_ns = 0;
};

std::size_t count_of(const std::string& text, char c) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), c));
}

TEST(Printer1403, WriteGivesChannelEndWhenTheBufferIsLoadedAndDeviceEndAfterThePrintCycle) {
    Rig rig;
    rig.sub.set_ns_per_byte(20'000);
    EXPECT_TRUE(rig.sub.start(write_space_1, 132, line_of("HELLO")).zero());
    EXPECT_TRUE(rig.printer.busy());
    rig.sub.run();
    ASSERT_EQ(rig.sub.presented().size(), 2u);
    EXPECT_EQ(rig.sub.presented()[0].status, UnitStatus{ce});
    EXPECT_EQ(rig.sub.presented()[0].when_ns, 132u * 20'000u);
    EXPECT_EQ(rig.sub.presented()[1].status, UnitStatus{de});
    EXPECT_EQ(rig.sub.presented()[1].when_ns, 132u * 20'000u + 54'545'455u);
    EXPECT_FALSE(rig.printer.busy());
    EXPECT_EQ(rig.paper.str(), "HELLO\n");
    EXPECT_EQ(rig.printer.line_on_form(), 2);
    EXPECT_EQ(rig.printer.lines_printed(), 1u);
}

TEST(Printer1403, TimingConstants) {
    EXPECT_EQ(Printer1403::print_cycle_ns, 54'545'455u);
    EXPECT_EQ(Printer1403::skip_ns(1), 2'222'222u);
    EXPECT_EQ(Printer1403::skip_ns(2), 4'444'444u);
    EXPECT_EQ(Printer1403::skip_ns(9), 20'000'000u);
}

TEST(Printer1403, ExtraLinesMoveAtSkipSpeed) {
    Rig rig;
    rig.sub.start(0x19, 132, line_of("X")); // write, space 3
    rig.sub.run();
    const auto device_end = rig.sub.first_with(de);
    ASSERT_TRUE(device_end);
    EXPECT_EQ(device_end->when_ns, 54'545'455u + 4'444'444u);
    EXPECT_EQ(rig.printer.line_on_form(), 4);
    EXPECT_EQ(rig.paper.str(), "X\n\n\n");
}

TEST(Printer1403, WriteWithoutSpacingTakesAPrintCycleAndOverprints) {
    Rig rig;
    rig.sub.start(write_no_space, 132, line_of("AB  EF"));
    rig.sub.run();
    EXPECT_EQ(rig.sub.first_with(de)->when_ns, 54'545'455u);
    EXPECT_EQ(rig.printer.line_on_form(), 1);
    EXPECT_EQ(rig.paper.str(), ""); // the line stays under the hammers
    rig.print("XXCDYY");
    EXPECT_EQ(rig.paper.str(), "ABCDEF\n");
}

TEST(Printer1403, ImmediateSpaceIsChannelEndAtSelection) {
    Rig rig;
    EXPECT_EQ(rig.sub.start(0x13, 1), UnitStatus{ce}); // space 2 immediate
    rig.sub.run();
    ASSERT_EQ(rig.sub.presented().size(), 1u);
    EXPECT_EQ(rig.sub.presented()[0].status, UnitStatus{de});
    EXPECT_EQ(rig.sub.presented()[0].when_ns, 4'444'444u);
    EXPECT_EQ(rig.sub.bytes_moved(), 0u);
    EXPECT_EQ(rig.printer.line_on_form(), 3);
    EXPECT_EQ(rig.paper.str(), "\n\n");
}

TEST(Printer1403, TheDeviceAsksForAWholePrintLine) {
    Rig rig;
    rig.run(write_space_1, line_of("SHORT", 120), 120);
    EXPECT_TRUE(rig.sub.device_had_more());
    EXPECT_EQ(rig.sub.bytes_moved(), 120u);
    rig.run(write_space_1, line_of("EXACT"), 132);
    EXPECT_FALSE(rig.sub.incorrect_length());
    rig.run(write_space_1, line_of("LONG", 140), 140);
    EXPECT_EQ(rig.sub.residual_count(), 8u);
    EXPECT_EQ(rig.paper.str(), "SHORT\nEXACT\nLONG\n");
}

TEST(Printer1403, LinesAreConvertedFromEbcdicToUtf8) {
    Rig rig;
    std::vector<std::uint8_t> line = line_of("PRICE 5");
    line[7] = 0x4A;  // cent sign
    line[9] = 0x00;  // a control code strikes nothing
    line[10] = 0x5F; // not sign
    rig.run(write_space_1, line);
    EXPECT_EQ(rig.paper.str(), "PRICE 5\xC2\xA2  \xC2\xAC\n");
}

TEST(Printer1403, SkipToChannelOneGoesToTheTopOfTheNextForm) {
    Rig rig;
    rig.print("LINE 1");
    for (int i = 0; i < 8; ++i) {
        rig.run(space_1_immediate);
    }
    EXPECT_EQ(rig.printer.line_on_form(), 10);
    const UnitStatus status = rig.run(skip_1_immediate);
    EXPECT_EQ(status, UnitStatus{ce | de});
    EXPECT_EQ(rig.printer.line_on_form(), 1);
    // 57 lines of skip: 56 line ends on the old form, then line end and form feed.
    EXPECT_EQ(rig.device_end_after_ns(), Printer1403::skip_ns(57));
    const std::string paper = rig.paper.str();
    EXPECT_EQ(count_of(paper, '\n'), 66u);
    EXPECT_EQ(count_of(paper, '\f'), 1u);
    EXPECT_TRUE(paper.ends_with("\n\f"));
    rig.print("PAGE 2");
    EXPECT_TRUE(rig.paper.str().ends_with("\n\fPAGE 2\n"));
}

TEST(Printer1403, WriteAndSkipToChannelOne) {
    Rig rig;
    rig.print("TITLE", 0x89);
    EXPECT_EQ(rig.printer.line_on_form(), 1);
    // From line 1 the next channel-1 punch is a whole form (66 lines) away.
    EXPECT_EQ(rig.device_end_after_ns(), 54'545'455u + Printer1403::skip_ns(65));
    EXPECT_EQ(rig.paper.str(), "TITLE" + std::string(66, '\n') + "\f");
}

TEST(Printer1403, SkipImmediateToTheChannelAlreadyThereDoesNotMove) {
    Rig rig;
    EXPECT_EQ(rig.sub.start(skip_1_immediate, 1), UnitStatus{ce | de});
    EXPECT_EQ(rig.sub.pending_events(), 0u);
    EXPECT_EQ(rig.paper.str(), "");
    // After printing without spacing it moves on, so the next line does not overprint.
    rig.print("HEAD", write_no_space);
    rig.run(skip_1_immediate);
    EXPECT_EQ(rig.printer.line_on_form(), 1);
    EXPECT_EQ(rig.paper.str(), "HEAD" + std::string(66, '\n') + "\f");
}

TEST(Printer1403, SpacingOntoChannelTwelveIsUnitException) {
    Rig rig;
    for (int i = 0; i < 57; ++i) {
        ASSERT_EQ(rig.run(space_1_immediate), UnitStatus{ce | de}) << "line " << i + 2;
    }
    EXPECT_EQ(rig.printer.line_on_form(), 58);
    EXPECT_EQ(rig.run(write_space_1, line_of("58")), UnitStatus{ce | de});
    rig.sub.clear_presented();
    rig.sub.start(write_space_1, 132, line_of("59"));
    rig.sub.run();
    ASSERT_EQ(rig.sub.presented().size(), 2u);
    EXPECT_EQ(rig.sub.presented()[0].status, UnitStatus{ce});
    EXPECT_EQ(rig.sub.presented()[1].status, UnitStatus{de | ue});
    EXPECT_EQ(rig.printer.line_on_form(), 60);
    // Passing it by more than one line, or spacing on from it, is no overflow again.
    EXPECT_EQ(rig.run(space_1_immediate), UnitStatus{ce | de});
}

TEST(Printer1403, PassingChannelTwelveInOneSpaceIsUnitException) {
    Rig rig;
    for (int i = 0; i < 57; ++i) {
        rig.run(space_1_immediate);
    }
    EXPECT_EQ(rig.run(0x1B), UnitStatus{ce | de | ue}); // space 3 immediate: 58 to 61
    EXPECT_EQ(rig.printer.line_on_form(), 61);
}

TEST(Printer1403, SkippingPastChannelTwelveIsNoUnitException) {
    Rig rig;
    for (int i = 0; i < 50; ++i) {
        rig.run(space_1_immediate);
    }
    EXPECT_EQ(rig.run(skip_1_immediate), UnitStatus{ce | de});
    EXPECT_EQ(rig.printer.line_on_form(), 1);
}

TEST(Printer1403, SkipToChannelTwelve) {
    Rig rig;
    EXPECT_EQ(rig.run(0xE3), UnitStatus{ce | de}); // skip to channel 12 immediate
    EXPECT_EQ(rig.printer.line_on_form(), 60);
    EXPECT_EQ(rig.device_end_after_ns(), Printer1403::skip_ns(59));
}

TEST(Printer1403, SpacingPastTheEndOfTheFormStartsANewForm) {
    CarriageTape tape(3);
    tape.punch(1, 1);
    Rig rig(tape);
    rig.print("A");
    rig.print("B");
    rig.print("C");
    rig.print("D");
    EXPECT_EQ(rig.paper.str(), "A\nB\nC\n\fD\n");
}

TEST(Printer1403, AnUnpunchedChannelRunsAFormThenInterventionRequired) {
    Rig rig;
    EXPECT_EQ(rig.run(0xAB), UnitStatus{ce | de | uc}); // skip to channel 5: not punched
    EXPECT_EQ(rig.printer.line_on_form(), 1);
    EXPECT_EQ(rig.device_end_after_ns(), Printer1403::skip_ns(66));
    rig.run(0x04, {}, 1);
    EXPECT_EQ(rig.sub.stored(), std::vector<std::uint8_t>{Sense::intervention_required});
}

TEST(Printer1403, ChannelNineWhileSpacingIsUnitCheckWithTheChannelNineSenseBit) {
    CarriageTape tape = CarriageTape::standard_form();
    tape.punch(9, 3);
    Rig rig(tape);
    rig.run(space_1_immediate);
    EXPECT_EQ(rig.run(space_1_immediate), UnitStatus{ce | de | uc});
    rig.run(0x04, {}, 1);
    EXPECT_EQ(rig.sub.stored(), std::vector<std::uint8_t>{Sense::printer_channel_9});
}

TEST(Printer1403, EveryCarriageCodeIsAccepted) {
    for (std::uint8_t lines = 0; lines <= 3; ++lines) {
        Rig rig;
        EXPECT_FALSE(rig.run(static_cast<std::uint8_t>(0x01 | lines << 3), line_of("X")).has(uc));
        EXPECT_FALSE(rig.run(static_cast<std::uint8_t>(0x03 | lines << 3)).has(uc));
    }
    for (int channel = 1; channel <= 12; ++channel) {
        CarriageTape tape = CarriageTape::standard_form();
        tape.punch(channel, 30);
        Rig rig(tape);
        const auto code = static_cast<std::uint8_t>(0x81 + 8 * channel);
        EXPECT_EQ(rig.run(code, line_of("X")), UnitStatus{ce | de}) << int(code);
        EXPECT_EQ(rig.printer.line_on_form(), 30) << int(code);
        EXPECT_EQ(rig.run(static_cast<std::uint8_t>(code + 2)), UnitStatus{ce | de});
    }
    Rig rig;
    EXPECT_EQ(rig.sub.start(0x03, 1), emu::ce_de); // no-op
}

TEST(Printer1403, OtherCommandsAreRejectedAndSenseSaysSo) {
    for (const std::uint8_t command : {0x02, 0x05, 0x06, 0x0A, 0x21, 0x23, 0x43, 0x63, 0x73, 0x7B,
                                       0x81, 0x83, 0xE9, 0xEB, 0xF3, 0xFB, 0xF9, 0x0C, 0x14}) {
        Rig rig;
        EXPECT_EQ(rig.sub.start(command, 132, line_of("X")), UnitStatus{uc}) << int(command);
        EXPECT_EQ(rig.sub.start(0x04, 1), emu::ce_de);
        EXPECT_EQ(rig.sub.stored(), std::vector<std::uint8_t>{Sense::command_reject});
        EXPECT_EQ(rig.sub.start(0x04, 1), emu::ce_de);
        EXPECT_EQ(rig.sub.stored(), std::vector<std::uint8_t>{0x00});
        EXPECT_EQ(rig.paper.str(), "");
    }
}

TEST(Printer1403, BusyUntilDeviceEnd) {
    Rig rig;
    rig.sub.start(write_space_1, 132, line_of("X"));
    rig.sub.run_until(1'000);
    EXPECT_TRUE(rig.sub.first_with(ce));
    EXPECT_TRUE(rig.printer.busy());
    test::FakeSubchannel other(rig.printer);
    EXPECT_EQ(other.start(write_space_1, 132, line_of("Y")), UnitStatus{UnitStatus::busy});
    rig.sub.run();
    EXPECT_FALSE(rig.printer.busy());
}

TEST(Printer1403, HaltAndSystemReset) {
    Rig rig;
    rig.sub.start(write_space_1, 132, line_of("X"));
    rig.printer.halt(rig.sub);
    EXPECT_FALSE(rig.printer.busy());
    EXPECT_EQ(rig.sub.pending_events(), 0u);
    rig.sub.start(write_space_1, 132, line_of("Y"));
    rig.printer.system_reset();
    rig.sub.run();
    EXPECT_TRUE(rig.sub.presented().empty());
    EXPECT_EQ(rig.paper.str(), "");
}

TEST(Printer1403, FlushWritesALineStillUnderTheHammers) {
    Rig rig;
    rig.print("LAST", write_no_space);
    rig.printer.flush();
    EXPECT_EQ(rig.paper.str(), "LAST");
}

TEST(Printer1403, CarriageTapeChecksItsPunches) {
    EXPECT_THROW(CarriageTape(0), emu::ConfigError);
    CarriageTape tape(10);
    EXPECT_THROW(tape.punch(13, 1), emu::ConfigError);
    EXPECT_THROW(tape.punch(1, 11), emu::ConfigError);
    EXPECT_NO_THROW(tape.punch(12, 10));
    EXPECT_TRUE(tape.punched(10, 12));
    const CarriageTape standard = CarriageTape::standard_form();
    EXPECT_EQ(standard.lines_per_form(), 66);
    EXPECT_TRUE(standard.punched(1, 1));
    EXPECT_TRUE(standard.punched(60, 12));
}

TEST(Printer1403, ModelAndRate) {
    std::ostringstream paper;
    Printer1403 printer(paper);
    EXPECT_EQ(printer.model(), "1403-N1");
    EXPECT_EQ(printer.data_rate_bytes_per_s(), 2'420u);
}

std::vector<std::uint8_t> save(Printer1403& printer) {
    emu::StateArchive archive = emu::StateArchive::for_save();
    printer.serialize(archive);
    return archive.bytes();
}

TEST(Printer1403, SnapshotRoundTrip) {
    CarriageTape tape = CarriageTape::standard_form();
    tape.punch(2, 20);
    Rig rig(tape);
    rig.print("ONE");
    rig.print("OVER", write_no_space);
    rig.sub.start(write_space_1, 132, line_of("PRINT"));
    rig.sub.run_until(rig.sub.now()); // channel end presented, the carriage still moving
    const std::vector<std::uint8_t> first = save(rig.printer);

    std::ostringstream other_paper;
    Printer1403 fresh(other_paper);
    emu::StateArchive loader = emu::StateArchive::for_load(first);
    fresh.serialize(loader);
    EXPECT_TRUE(loader.at_end());
    EXPECT_EQ(save(fresh), first);
    EXPECT_TRUE(fresh.busy());
    EXPECT_EQ(fresh.line_on_form(), 3);
    EXPECT_TRUE(fresh.tape().punched(20, 2));
}

} // namespace
} // namespace dev
