// Overlay segments kept as binary card decks and read through the 2540.
// Until the 2314 packs are built (their own issue), the system device behind the overlay
// supervisor is the card reader: for each load the operator feeds the segment's deck, and a
// command-chained channel program reads each card straight to its load address (the way a
// 360/44 loaded a binary deck, Koning's account; docs/faithfulness.md, "Overlay supervisor").
// Every byte value has an EBCDIC punch code, so data mode 1 carries the object code as it is.
#pragma once

#include "devices/reader_2540/card_reader_2540.h"
#include "emulator/supervisor/overlay_supervisor.h"

#include <cstdint>

namespace emu {

class CardSegmentLibrary : public SegmentLibrary {
public:
    // ccw_area_cards bounds the largest deck (one CCW a card, in the resident region).
    CardSegmentLibrary(Supervisor& supervisor, dev::CardReader2540& reader,
                       DeviceAddress reader_address, std::uint32_t max_segment_bytes);

    std::string describe() const override;
    IoResult read_segment(Supervisor& supervisor, const SegmentImage& image,
                          std::uint32_t address) override;

private:
    dev::CardReader2540& m_reader;
    DeviceAddress m_address;
    std::uint32_t m_ccw_area = 0;
    std::uint32_t m_max_cards = 0;
};

} // namespace emu
