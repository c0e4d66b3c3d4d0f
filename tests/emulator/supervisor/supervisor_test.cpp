// The resident supervisor: I/O requests, sense after unit check, CPU charging, the interval
// timer, console messages and the core map (docs/requirements.md R-M1).
#include "emulator/core/error.h"
#include "emulator/supervisor/channel_program.h"
#include "emulator/text/ebcdic.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

constexpr std::uint32_t buffer = 0x9000;
constexpr std::uint32_t program = 0x9100;

std::uint32_t read_card_program(CoreStorage& core) {
    ChannelProgramWriter writer(core, program, 64);
    return writer.add(0x02, buffer, 0, 80);
}

TEST(Supervisor, RM1CoreMapHasResidentOverlayAndArrayAreas) {
    test::TestInstallation t;
    const CoreMap& map = t.machine->supervisor().core_map();
    const auto resident = map.find("resident control program");
    const auto overlay = map.find("overlay area");
    const auto arrays = map.find("array area");
    ASSERT_TRUE(resident && overlay && arrays);
    EXPECT_EQ(resident->origin, 256u);
    EXPECT_EQ(resident->origin + resident->length, 24'576u); // within the thesis's 20K-30K
    EXPECT_EQ(overlay->origin, 24'576u);
    EXPECT_EQ(overlay->length, 16'384u);
    EXPECT_EQ(arrays->origin, 40'960u);
    EXPECT_EQ(arrays->origin + arrays->length, 262'144u);
}

TEST(Supervisor, ExecuteReadsACardIntoCoreAtTheReadersRate) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.reader().load_cards({dev::parse_deck("HELLO, 1972", "test").at(0)});
    const IoResult r = m.supervisor().execute(DeviceAddress{0x00C}, read_card_program(m.storage()));
    ASSERT_TRUE(r.ok()) << r.describe();
    EXPECT_TRUE(r.status.has(ce_de.bits));
    EXPECT_EQ(r.csw.count, 0);
    EXPECT_EQ(r.csw.ccw_address, program + 8);
    EXPECT_EQ(from_ebcdic_to_utf8(m.storage().view(buffer, 11)), "HELLO, 1972");
    EXPECT_EQ(m.storage().load_u8(buffer + 79), 0x40); // padded with EBCDIC blanks
    // One 60 ms feed cycle, plus the supervisor's own instructions.
    EXPECT_EQ(r.elapsed_ns(), 60 * ns_per_ms + 58'500);
}

TEST(Supervisor, UnitCheckIsFollowedBySense) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    ChannelProgramWriter writer(m.storage(), program, 64);
    writer.add(0x01, buffer, 0, 80); // a write to the reader: command reject
    const IoResult r = m.supervisor().execute(DeviceAddress{0x00C}, program);
    EXPECT_TRUE(r.unit_check()) << r.describe();
    ASSERT_FALSE(r.sense.empty());
    EXPECT_EQ(r.sense[0] & 0x80, 0x80); // command reject
    EXPECT_EQ(m.supervisor().counters().sense_requests, 1u);
}

TEST(Supervisor, EndOfDeckIsUnitException) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    const IoResult r = m.supervisor().execute(DeviceAddress{0x00C}, read_card_program(m.storage()));
    EXPECT_TRUE(r.unit_exception()) << r.describe();
    EXPECT_FALSE(r.unit_check());
}

TEST(Supervisor, UnattachedAddressIsNotOperational) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    const IoResult r = m.supervisor().execute(DeviceAddress{0x0FF}, read_card_program(m.storage()));
    EXPECT_TRUE(r.not_operational());
    const IoResult r2 =
        m.supervisor().execute(DeviceAddress{0x5FF}, read_card_program(m.storage()));
    EXPECT_TRUE(r2.not_operational()); // no channel 5 on a Model 44
}

TEST(Supervisor, IoOldPswCarriesTheDeviceAddress) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.reader().load_cards({dev::parse_deck("X", "test").at(0)});
    m.supervisor().execute(DeviceAddress{0x00C}, read_card_program(m.storage()));
    EXPECT_EQ((m.storage().load_u64(io_old_psw_location) >> 32) & 0xFFFF, 0x000Cu);
    const Csw csw = Csw::decode(m.storage().load_u64(csw_location));
    EXPECT_TRUE(csw.unit.has(ce_de.bits));
}

TEST(Supervisor, ChargeAdvancesEmulatedTimeByTheCostModel) {
    test::TestInstallation t;
    Supervisor& s = t.machine->supervisor();
    const Ticks before = s.now();
    const Ticks charged = s.charge(Op::A, 1000);
    EXPECT_EQ(charged, 1000 * 1'750u); // the fact sheet's 1.75 us add
    EXPECT_EQ(s.now() - before, charged);
    EXPECT_EQ(s.cpu().count(Op::A), 1000u);
}

TEST(Supervisor, ComputingOverlapsIo) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    Supervisor& s = m.supervisor();
    m.reader().load_cards({dev::parse_deck("X", "test").at(0)});
    const Ticks start = s.now();
    const IoRequestId id = s.start_io(DeviceAddress{0x00C}, read_card_program(m.storage()));
    s.charge(Op::AE, 10'000); // 38.1 ms of floating adds while the card moves
    const IoResult r = s.wait(id);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(s.now() - start, 60'099'250u);      // the card's 60 ms, not 60 + 38
    EXPECT_EQ(s.counters().wait_ns, 21'900'000u); // what is left of it after the adds
}

TEST(Supervisor, IntervalTimerCountsThreeHundredthsInBit23) {
    test::TestInstallation t;
    Supervisor& s = t.machine->supervisor();
    s.set_timer(10 * ns_per_ms);
    EXPECT_EQ(s.timer_word(), 768); // 10 ms = 3 three-hundredths = 3 x 256 units
    s.charge(Op::L, 5'000);         // 8.75 ms
    EXPECT_EQ(s.timer_word(), 96);  // 1.25 ms left = 96 units of 1/76,800 s
    EXPECT_FALSE(s.timer_expired());
    s.charge(Op::L, 1'000); // past 10 ms
    EXPECT_TRUE(s.timer_expired());
    EXPECT_LT(s.timer_word(), 0);
    EXPECT_EQ((t.machine->storage().load_u64(external_old_psw_location) >> 32) & 0xFFFF, 0x80u);
}

TEST(Supervisor, ConsoleWriteTypesAtTheTypewritersRate) {
    test::TestInstallation t;
    Supervisor& s = t.machine->supervisor();
    const Ticks before = s.now();
    const IoResult r = s.write_console("HELLO");
    ASSERT_TRUE(r.ok()) << r.describe();
    EXPECT_NE(t.typewriter.str().find("HELLO"), std::string::npos);
    // Five characters at 14.8 a second, then the carrier return.
    EXPECT_GE(s.now() - before, 5 * dev::Console1052::character_ns);
}

TEST(Supervisor, ConsoleReadTakesTheOperatorsReply) {
    test::TestInstallation t;
    t.machine->console().add_script_line("GO");
    const auto reply = t.machine->supervisor().read_console("READY?");
    ASSERT_TRUE(reply.has_value());
    EXPECT_EQ(*reply, "GO");
}

TEST(Supervisor, ConsoleReadWithoutAnOperatorGivesNothing) {
    test::TestInstallation t;
    EXPECT_FALSE(t.machine->supervisor().read_console("ANYONE?").has_value());
}

TEST(Supervisor, ResidentAreaRunsOutWithAClearError) {
    test::TestInstallation t;
    try {
        t.machine->supervisor().allocate_resident("huge table", 30'000);
        FAIL() << "expected ConfigError";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("huge table"), std::string::npos);
    }
}

} // namespace
} // namespace emu
