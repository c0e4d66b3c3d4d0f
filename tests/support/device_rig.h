// One device on a real System/360 channel, for the device tests: core storage, the event loop,
// a high-speed multiplexor channel (emulator/channel) with the device on it, channel programs
// written into core as CCWs (Principles of Operation A22-6821, "Input/Output Operations"), and
// the clock run until the device interrupts. The device-specific steps (a 2314 seek argument, a
// 2400 motion command's two interruptions) are small helpers in each device's tests.
#pragma once

#include "emulator/channel/channel.h"
#include "emulator/storage/core_storage.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <utility>
#include <vector>

namespace emu::test {

template <class Device> class DeviceRig {
public:
    // The device at address (its channel number and unit), on storage_bytes of core; the
    // device is made from device_args.
    template <class... Args>
    DeviceRig(DeviceAddress address, std::uint32_t storage_bytes, Args&&... device_args)
        : storage(storage_bytes),
          channel(address.channel(), ChannelKind::high_speed_multiplexor, storage, loop),
          device(std::forward<Args>(device_args)...), m_address(address) {
        channel.attach(address.unit(), device);
    }
    DeviceRig(const DeviceRig&) = delete;
    DeviceRig& operator=(const DeviceRig&) = delete;

    void ccw(std::uint32_t at, std::uint8_t command, std::uint32_t data, std::uint8_t flags,
             std::uint16_t count) {
        storage.store_u64(
            at,
            Ccw{.command = command, .data_address = data, .flags = flags, .count = count}.encode());
    }
    void bytes_at(std::uint32_t at, const std::vector<std::uint8_t>& bytes) {
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            storage.store_u8(static_cast<std::uint32_t>(at + i), bytes[i]);
        }
    }
    std::vector<std::uint8_t> bytes(std::uint32_t at, std::uint32_t n) const {
        const auto view = storage.view(at, n);
        return {view.begin(), view.end()};
    }

    // START I/O of the program at ccw_address (the CAW at location 72); a CSW stored by the
    // instruction itself goes to *stored.
    ConditionCode start(std::uint32_t ccw_address, Csw* stored = nullptr) {
        storage.store_u32(caw_location, Caw{.key = 0, .ccw_address = ccw_address}.encode());
        return channel.start_io(m_address, stored);
    }
    // Runs the clock until an interruption is pending (or nothing is left to run, or until_ns
    // has passed: a regenerating display never goes idle) and takes it.
    Interruption next_interruption(Ticks until_ns = std::numeric_limits<Ticks>::max()) {
        while (!channel.interruption_pending() && loop.now() < until_ns && loop.run_next()) {
        }
        EXPECT_TRUE(channel.interruption_pending()) << "no interruption from " << m_address.text();
        return channel.interruption_pending() ? channel.accept_interruption() : Interruption{};
    }
    // Runs the clock until no event is pending.
    void settle() {
        while (loop.run_next()) {
        }
    }

    CoreStorage storage;
    EventLoop loop;
    Channel channel;
    Device device;

private:
    DeviceAddress m_address;
};

} // namespace emu::test
