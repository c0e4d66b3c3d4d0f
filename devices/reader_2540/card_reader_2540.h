// The reader side of the IBM 2540 Card Read Punch, attached through the IBM 2821 Control Unit.
// Commands, status and sense follow IBM 2821 Control Unit Component Description (GA24-3312),
// "Card Read Punch Commands" as summarised on the System/360 Reference Data card (GX20-1703,
// "2540 Card Read Punch, source GA24-3312"); the mechanism and the END OF FILE key follow IBM 2540
// Component Description and Operating Procedures (A21-9033), "Reader Controls".
// The reader reads 1,000 cards a minute, 80 columns, data mode 1 (EBCDIC); see
// docs/devices-unit-record.md for every reconstructed choice.
#pragma once

#include "devices/common/device_timer.h"
#include "emulator/channel/io_device.h"
#include "emulator/text/card_image.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace dev {

// One card image in EBCDIC, column 1 first.
using CardImage = emu::CardImage;

// Converts a host text deck to card images: one card a line (UTF-8, LF or CRLF line ends; a
// line shorter than 80 columns is padded with blanks; a final line end adds no card). Throws
// emu::InputError naming the deck (name), the card and, for a character EBCDIC cannot hold, the
// column; a line longer than 80 columns is an error too.
std::vector<CardImage> parse_deck(std::string_view text, std::string_view name);

class CardReader2540 final : public emu::IoDevice {
public:
    static constexpr std::size_t columns = 80;
    // 1,000 cards a minute (A21-9033, "Introduction"): one feed cycle is 60 ms.
    static constexpr emu::Ticks card_cycle_ns = 60 * emu::ns_per_s / 1'000;
    // When the card's image is ready for the channel, counted from the start of the feed cycle
    // (reconstructed: two thirds of the cycle, after the card has passed the read station; the
    // transfer then overlaps the rest of the cycle). See docs/devices-unit-record.md.
    static constexpr emu::Ticks read_station_ns = 40 * emu::ns_per_ms;
    // Stackers the read feed can select: R1, R2 and RP3 (the SS bits 00, 01, 10).
    static constexpr std::size_t stackers = 3;

    // The reader's command byte, SSDx cccc: SS stacker, D data mode 2 (column binary).
    enum class Command : std::uint8_t {
        read = 0x02, // SSD0 0010: feed, read, select stacker
        feed = 0x23, // SS10 0011: feed, select stacker (no data)
        no_operation = 0x03,
        sense = 0x04,
    };

    enum class Event : std::uint16_t {
        card_read = 1, // the card has passed the read station: its image goes to the channel
        read_ended,    // the channel has taken the image: channel end and device end
        feed_ended,    // a Feed has put the card in its stacker: device end
    };

    CardReader2540() = default;

    // Host side: the operator's actions.
    // Reads a host text deck (see parse_deck) and puts it behind the cards already in the
    // hopper. Throws emu::InputError naming the file, card and column for a line longer than 80
    // columns or a character EBCDIC cannot hold; nothing is loaded then.
    void load_deck(const std::filesystem::path& path);
    void load_cards(const std::vector<CardImage>& cards);
    // The END OF FILE key: pressed (the default), the read after the last card ends with unit
    // exception; released, an empty hopper is intervention required.
    void press_end_of_file(bool pressed) { m_end_of_file = pressed; }
    bool end_of_file_pressed() const { return m_end_of_file; }

    std::size_t cards_in_hopper() const { return m_hopper.size() - m_next_card; }
    // The operator takes the cards left in the hopper out (after a failed load); returns how
    // many.
    std::size_t empty_hopper();
    // Cards whose images were sent to the channel by Read commands.
    std::uint64_t cards_read() const { return m_cards_read; }
    std::uint64_t cards_in_stacker(std::size_t stacker) const;

    // emu::IoDevice
    std::string_view model() const override { return "2540"; }
    std::uint32_t data_rate_bytes_per_s() const override;
    emu::UnitStatus start(std::uint8_t command, emu::Subchannel& subchannel) override;
    bool busy() const override { return m_state != State::idle; }
    void on_event(std::uint16_t kind, std::uint32_t arg, emu::Subchannel& subchannel) override;
    void halt(emu::Subchannel& subchannel) override;
    void system_reset() override;
    void serialize(emu::StateArchive& archive) override;

private:
    enum class State : std::uint8_t { idle, reading, transferring, feeding };

    emu::UnitStatus start_feed_cycle(std::uint8_t command, State state,
                                     emu::Subchannel& subchannel);
    void stack_card_in_transit();

    std::vector<CardImage> m_hopper;
    std::size_t m_next_card = 0; // the cards before it have left the hopper
    bool m_end_of_file = true;

    State m_state = State::idle;
    CardImage m_card{}; // the card in the feed
    std::uint8_t m_stacker = 0;
    std::uint8_t m_sense = 0;
    std::array<std::uint64_t, stackers> m_stacked{};
    std::uint64_t m_cards_read = 0;
    emu::Ticks m_cycle_end_ns = 0;
    // Events carry the generation they were scheduled in; a reset makes older ones stale.
    DeviceTimer m_timer;
};

} // namespace dev
