// The 2314's emulated timing, exact to the nanosecond of the formulas in docs/disk-2314.md,
// "Timing": 2400 rpm (25 ms a revolution, the index point at every multiple of it), 3205 ns a
// byte, the reconstructed byte positions of HA, R0 and each record, and the linear seek curve
// from 25 ms (one cylinder) to 130 ms (199 cylinders). The numbers below are worked out by hand
// from those formulas, not by calling them.
#include "tests/devices/disk_2314/disk_test_support.h"

#include <gtest/gtest.h>

namespace dev {
namespace {

using test::cc_flag;
using test::pattern;
using test::record;
using test::track_with;

TEST(Timing2314, SeekCurve) {
    EXPECT_EQ(Timing2314::seek_ns(0), 0U);
    EXPECT_EQ(Timing2314::seek_ns(1), 25'000'000U);
    EXPECT_EQ(Timing2314::seek_ns(67), 60'000'000U);  // 25 + 66 * 105/198 ms
    EXPECT_EQ(Timing2314::seek_ns(100), 77'500'000U); // 25 + 99 * 105/198 ms
    EXPECT_EQ(Timing2314::seek_ns(199), 130'000'000U);
    EXPECT_EQ(Timing2314::seek_ns(2), 25'530'303U); // 105,000,000 / 198 truncated
}

TEST(Timing2314, AverageSeekOverRandomPairsIsAbout60Ms) {
    // Every ordered pair of distinct cylinders of 200: the A-series' 60 ms average
    // (docs/disk-2314.md, "Timing").
    emu::Ticks total = 0;
    std::uint64_t pairs = 0;
    for (int a = 0; a < 200; ++a) {
        for (int b = 0; b < 200; ++b) {
            if (a != b) {
                total += Timing2314::seek_ns(static_cast<std::uint32_t>(a > b ? a - b : b - a));
                ++pairs;
            }
        }
    }
    const emu::Ticks average = total / pairs;
    // The mean distance of distinct pairs is (200 + 1) / 3 = 67 cylinders, and the linear
    // seek of 67 is 25 + 66 x 105 / 198 = 60 ms; each pair's time rounds down, so 1 ns short.
    EXPECT_EQ(average, 59'999'999U);
}

class Disk2314Timing : public test::DiskChannel {
protected:
    void SetUp() override {
        DiskChannel::SetUp();
        // Cylinder 0 head 0: two 3520-byte records, a full track by the capacity rule.
        pack().write_track(track_with(
            0, 0, {record(0, 0, 1, {}, pattern(3520, 1)), record(0, 0, 2, {}, pattern(3520, 2))}));
        id_arg(0x508, 0, 0, 1);
        ccw(0x100, 0x31, 0x508, cc_flag, 5); // Search ID Equal R1
        ccw(0x108, 0x08, 0x100, 0, 1);       // TIC *-8
    }
};

TEST_F(Disk2314Timing, SeekAcrossCylindersEndsWithDeviceEndAfterTheCurve) {
    seek_arg(0x500, 100, 0);
    ccw(0x200, 0x07, 0x500, 0, 6);
    const auto end = run_program(0x200);
    EXPECT_EQ(sio_csw.unit.bits, emu::UnitStatus::channel_end);
    EXPECT_EQ(end.csw.unit.bits, emu::UnitStatus::device_end);
    EXPECT_EQ(end.when_ns, 77'500'000U);
    EXPECT_EQ(disk.cylinder(), 100);
}

TEST_F(Disk2314Timing, SearchLoopThenReadData) {
    // From t = 0: R0's count passes at byte 357 (1,144,185 ns) and misses; after the 2 us CCW
    // fetch the TIC loop searches again and R1's count at byte 466 (1,493,530 ns) matches; the
    // search ends 8 bytes later (1,519,170); Read Data starts 2 us after that and R1's data at
    // byte 506 (1,621,730 ns) takes 3520 x 3205 ns: device end at 12,903,330 ns.
    ccw(0x110, 0x06, 0x1000, 0, 3520);
    const auto end = run_program(0x100);
    EXPECT_EQ(end.csw.unit.bits, emu::ce_de.bits);
    EXPECT_EQ(end.when_ns, 12'903'330U);
    EXPECT_EQ(bytes(0x1000, 3520), pattern(3520, 1));
}

TEST_F(Disk2314Timing, FullTrackReadEndsAtTheLastByteOfTheTrack) {
    // ... then Read CKD of R2: its count at byte 4239 = 506 + 101 + 3672 - 40, its data ends at
    // byte 7799, one byte time before the index point: 24,995,795 ns.
    ccw(0x110, 0x06, 0x1000, cc_flag, 3520);
    ccw(0x118, 0x1E, 0x2000, 0, 8 + 3520);
    const auto end = run_program(0x100);
    EXPECT_EQ(end.csw.unit.bits, emu::ce_de.bits);
    EXPECT_EQ(end.when_ns, 24'995'795U);
    EXPECT_EQ(bytes(0x2000, 8), (std::vector<std::uint8_t>{0, 0, 0, 0, 2, 0, 0x0D, 0xC0}));
    EXPECT_EQ(bytes(0x2008, 3520), pattern(3520, 2));
}

TEST_F(Disk2314Timing, RotationalLatencyToTheIndexPoint) {
    // Read HA issued at 10 ms waits 15 ms for the index point; 5 bytes take 16,025 ns.
    loop.run_until(10'000'000);
    ccw(0x200, 0x1A, 0x1000, 0, 5);
    const auto end = run_program(0x200);
    EXPECT_EQ(end.when_ns, 25'016'025U);
}

TEST_F(Disk2314Timing, DataRate) {
    EXPECT_EQ(disk.data_rate_bytes_per_s(), 312'012U);
    EXPECT_EQ(Timing2314::bytes_per_revolution * Timing2314::byte_ns, 24'999'000U);
}

} // namespace
} // namespace dev
