// The installation's wiring and validate() (docs/requirements.md R-M2).
#include "emulator/core/error.h"
#include "tests/support/test_installation.h"

#include <gtest/gtest.h>

namespace emu {
namespace {

std::string error_of(const InstallationConfig& config) {
    try {
        test::TestInstallation t(config);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(Installation, RM2DefaultWiringHasEveryPeripheral) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    EXPECT_EQ(m.channel_count(), 3);
    EXPECT_EQ(m.channel(0).kind(), ChannelKind::multiplexor);
    EXPECT_EQ(m.channel(1).kind(), ChannelKind::high_speed_multiplexor);
    EXPECT_EQ(m.channel(0).device(0x09)->model(), "1052-7");
    EXPECT_EQ(m.channel(0).device(0x0C)->model(), "2540");
    EXPECT_EQ(m.channel(0).device(0x0E)->model(), "1403-N1");
    for (int n = 0; n < 8; ++n) {
        EXPECT_EQ(m.channel(1).device(static_cast<std::uint8_t>(0x30 + n))->model(), "2314");
    }
    EXPECT_EQ(m.channel(2).device(0x80)->model(), "2401-6");
    EXPECT_EQ(m.channel(2).device(0x81)->model(), "2401-6");
    EXPECT_EQ(m.channel(2).device(0x60)->model(), "2250-1");
    EXPECT_EQ(m.channel(2).device(0x70)->model(), "835");
    EXPECT_EQ(m.disk_address(7).value, 0x137);
    EXPECT_EQ(&m.disk(3), m.channel(1).device(0x33));
    EXPECT_THROW(m.disk(8), ConfigError);
}

TEST(Installation, DrivesRunningPastTheChannelAreRefused) {
    InstallationConfig config;
    config.addresses.first_disk = DeviceAddress{0x1FC};
    EXPECT_NE(error_of(config).find("2314 drives: 8 units from 1FC run past the end"),
              std::string::npos)
        << error_of(config);
}

TEST(Installation, ADiskDriveOnTheTapesAddressIsRefused) {
    InstallationConfig config;
    config.addresses.first_tape = DeviceAddress{0x134};
    EXPECT_NE(error_of(config).find("tape drive 0: address 134 is already the 2314 drive 4's"),
              std::string::npos)
        << error_of(config);
}

TEST(Installation, ValidateAcceptsTheDefaultInstallation) {
    test::TestInstallation t;
    const auto problems = t.machine->validate();
    EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(Installation, DuplicateAddressIsRefused) {
    InstallationConfig config;
    config.addresses.printer = config.addresses.reader;
    const std::string message = error_of(config);
    EXPECT_NE(message.find("printer: address 00C is already the reader's"), std::string::npos)
        << message;
}

TEST(Installation, AddressOnAMissingChannelIsRefused) {
    InstallationConfig config;
    config.high_speed_channels = 0;
    config.addresses.console = DeviceAddress{0x109};
    const std::string message = error_of(config);
    EXPECT_NE(message.find("console: address 109 names channel 1"), std::string::npos) << message;
}

TEST(Installation, AddressBeyondTheSystem360RangeIsRefused) {
    InstallationConfig config;
    config.addresses.reader = DeviceAddress{0x70C};
    EXPECT_NE(error_of(config).find("not a System/360 device address"), std::string::npos);
}

TEST(Installation, StorageSizeTheModel44LackedIsRefused) {
    InstallationConfig config;
    config.storage_bytes = 100'000;
    EXPECT_NE(error_of(config).find("storage: 100000 bytes"), std::string::npos);
}

TEST(Installation, EverySoldStorageSizeBuildsWithAFittingBudget) {
    for (const std::uint32_t size : CoreStorage::model44_sizes) {
        InstallationConfig config;
        config.storage_bytes = size;
        config.resident_bytes = size <= 32'768 ? 12'288 : 24'576;
        config.overlay_bytes = size <= 32'768 ? 8'192 : 16'384;
        test::TestInstallation t(config);
        EXPECT_EQ(t.machine->storage().size(), size);
        EXPECT_TRUE(t.machine->validate().empty());
    }
}

TEST(Installation, CoreBudgetWithNoArrayAreaIsRefused) {
    InstallationConfig config;
    config.storage_bytes = 32'768;
    EXPECT_NE(error_of(config).find("core budget"), std::string::npos);
}

TEST(Installation, DescribeIsTheConfigurationChart) {
    test::TestInstallation t;
    const std::string chart = t.machine->describe();
    EXPECT_NE(chart.find("262144 bytes of storage"), std::string::npos);
    EXPECT_NE(chart.find("00C  2540"), std::string::npos);
    EXPECT_NE(chart.find("00E  1403-N1"), std::string::npos);
    EXPECT_NE(chart.find("array area"), std::string::npos);
}

TEST(Installation, SnapshotSavesLoadsAndSavesTheSameBytes) {
    test::TestInstallation t;
    Installation& m = *t.machine;
    m.reader().load_cards(dev::parse_deck("ONE\nTWO\nTHREE", "test"));
    m.supervisor().write_console("SNAPSHOT TEST");
    StateArchive first = StateArchive::for_save();
    m.serialize(first);
    test::TestInstallation other;
    StateArchive load = StateArchive::for_load(first.bytes());
    other.machine->serialize(load);
    EXPECT_TRUE(load.at_end());
    StateArchive again = StateArchive::for_save();
    other.machine->serialize(again);
    EXPECT_EQ(again.bytes(), first.bytes());
    EXPECT_EQ(other.machine->reader().cards_in_hopper(), 3u);
    EXPECT_EQ(other.machine->loop().now(), m.loop().now());
}

} // namespace
} // namespace emu
