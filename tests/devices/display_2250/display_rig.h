// Test helpers for the IBM 2250 Display Unit Model 1: a display on test::FakeSubchannel, and a
// small builder for buffer images (orders SM X'2A' + mode byte; absolute coordinates as 12-bit
// buffer units, four to a raster unit, with the blank bit X'4000' in X; docs/display-2250.md).
#pragma once

#include "devices/display_2250/display_2250.h"
#include "tests/support/fake_subchannel.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace test {

class BufferImage {
public:
    BufferImage& order(std::uint8_t mc) { return bytes({0x2A, mc}); }
    BufferImage& order(std::uint8_t mc, std::uint16_t operand) {
        order(mc);
        return half(operand);
    }
    BufferImage& half(std::uint16_t value) {
        return bytes({static_cast<std::uint8_t>(value >> 8), static_cast<std::uint8_t>(value)});
    }
    // An absolute X,Y pair in raster units.
    BufferImage& move(std::uint16_t x, std::uint16_t y) { return xy(x, y, true); }
    BufferImage& draw(std::uint16_t x, std::uint16_t y) { return xy(x, y, false); }
    BufferImage& xy(std::uint16_t x, std::uint16_t y, bool blank) {
        half(static_cast<std::uint16_t>((x << 2) | (blank ? 0x4000 : 0)));
        return half(static_cast<std::uint16_t>(y << 2));
    }
    // An incremental step in raster units (-64..63).
    BufferImage& step(int dx, int dy, bool blank = false) {
        const auto xb = static_cast<std::uint8_t>((dx * 2) | 1);
        const auto yb = static_cast<std::uint8_t>((dy * 2) | (blank ? 1 : 0));
        return bytes({xb, yb});
    }
    // EBCDIC text, padded with a null to a whole halfword.
    BufferImage& text(std::vector<std::uint8_t> ebcdic) {
        if (ebcdic.size() % 2 != 0) {
            ebcdic.push_back(0x00);
        }
        return bytes(ebcdic);
    }
    BufferImage& bytes(std::vector<std::uint8_t> more) {
        m_bytes.insert(m_bytes.end(), more.begin(), more.end());
        return *this;
    }
    std::uint16_t here() const { return static_cast<std::uint16_t>(m_bytes.size()); }
    const std::vector<std::uint8_t>& get() const { return m_bytes; }

private:
    std::vector<std::uint8_t> m_bytes;
};

class DisplayRig {
public:
    explicit DisplayRig(dev::Display2250Config config = {}) : display(config), sub(display) {}

    using C = dev::Display2250::Command;

    // Runs one command to its ending status (or returns the status of initial selection when
    // that is not zero).
    emu::UnitStatus command(C cmd, std::vector<std::uint8_t> data = {},
                            std::optional<std::uint16_t> count = std::nullopt) {
        sub.clear_presented();
        const auto n = count ? *count : static_cast<std::uint16_t>(data.size());
        const emu::UnitStatus initial = sub.start(static_cast<std::uint8_t>(cmd), n, data);
        if (!initial.zero()) {
            return initial;
        }
        while (display.busy()) {
            next_event();
        }
        return sub.last_presented() ? sub.last_presented()->status : emu::UnitStatus{};
    }
    static std::vector<std::uint8_t> address(std::uint16_t a) {
        return {static_cast<std::uint8_t>(a >> 8), static_cast<std::uint8_t>(a)};
    }
    // Writes image at buffer address 0 and starts regeneration there (07, 01, 27, as GAM does).
    void load_and_start(const BufferImage& image, std::uint16_t start = 0) {
        command(C::set_address_stop, address(0));
        command(C::write_buffer, image.get());
        command(C::set_address_start, address(start));
    }
    // Fires events until the display has finished n more regenerations.
    void regenerations(std::uint64_t n) {
        const std::uint64_t target = display.regenerations() + n;
        for (int guard = 0; display.regenerations() < target && guard < 1'000'000; ++guard) {
            next_event();
        }
    }
    void run_for(emu::Ticks ns) { sub.run_until(sub.now() + ns); }
    void next_event() {
        if (sub.events().empty()) {
            return;
        }
        emu::Ticks when = sub.events().front().when_ns;
        for (const auto& e : sub.events()) {
            when = std::min(when, e.when_ns);
        }
        sub.run_until(when);
    }
    std::vector<std::uint8_t> sense() {
        command(C::sense, {}, 4);
        return sub.stored();
    }
    std::vector<std::uint8_t> manual_input() {
        command(C::read_manual_input, {}, 3);
        return sub.stored();
    }

    dev::Display2250 display;
    FakeSubchannel sub;
};

} // namespace test
