// The installation as a program running on it sees it: the supervisor's services (I/O by
// channel program, the timer, storage, the overlay supervisor) and the unit table that says
// where each device is attached, as OS/360's UCBs did. The animation system reaches the
// machine through this interface and nothing else (docs/architecture.md, "Layers").
//
// Three things here are not a 360 program's, and are named as what they are: the operator
// putting a deck into the reader's hopper, the meter on the 1403 counting printed lines, and
// the instrument on the 2250 (regeneration figures). The jobs use them the way a person in the
// machine room would.
#pragma once

#include "devices/display_2250/display_2250_instrument.h"
#include "emulator/channel/device_address.h"
#include "emulator/supervisor/overlay_supervisor.h"
#include "emulator/supervisor/supervisor.h"
#include "emulator/text/card_image.h"

#include <cstdint>
#include <span>

namespace emu {

// Where each device is attached: channel number in the high byte, unit in the low byte.
struct DeviceAddresses {
    DeviceAddress console{0x009};
    DeviceAddress reader{0x00C};
    DeviceAddress printer{0x00E};
    // The 2314 facility's drives take consecutive units from here; the tape drives likewise.
    DeviceAddress first_disk{0x130};
    DeviceAddress first_tape{0x280};
    DeviceAddress display{0x260};
    DeviceAddress plotter{0x270};
};

class SystemServices {
public:
    virtual Supervisor& supervisor() = 0;
    virtual OverlaySupervisor& overlays() = 0;
    virtual CoreStorage& storage() = 0;
    // The unit table.
    virtual const DeviceAddresses& addresses() const = 0;
    virtual DeviceAddress disk_address(int n) const = 0;
    virtual DeviceAddress tape_address(int n) const = 0;

    // The operator: puts a deck into the 2540's hopper (behind any cards still there).
    virtual void operator_loads_reader(std::span<const CardImage> deck) = 0;
    // The meter on the 1403: lines printed since the machine was set up.
    virtual std::uint64_t printer_lines_printed() const = 0;
    // The instrument on the 2250.
    virtual const dev::Display2250Instrument& display_instrument() const = 0;

protected:
    ~SystemServices() = default;
};

} // namespace emu
