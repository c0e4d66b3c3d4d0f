// The 2314 drives as the dataset services reach them: each drive's address (the UCB's) and the
// drive itself, for the size of the pack mounted on it (what OS/360's DEVTYPE and the VTOC's
// format-4 DSCB told a program) and for writing the pack image back to the host file. The
// installation provides them; nothing above the dataset services sees a drive.
#pragma once

#include "devices/disk_2314/disk_2314.h"
#include "emulator/channel/device_address.h"
#include "emulator/supervisor/supervisor.h"

namespace emu {

class DasdUnits {
public:
    virtual Supervisor& supervisor() = 0;
    virtual DeviceAddress disk_address(int n) const = 0;
    virtual dev::Disk2314& disk(int n) = 0;

protected:
    ~DasdUnits() = default;
};

} // namespace emu
