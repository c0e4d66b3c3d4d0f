// The 2400's channel command codes as a program that writes its own CCWs (OS/360's EXCP level)
// takes them: from the IBM 2400-Series Magnetic Tape Units component description, the codes
// the drive itself decodes (devices/tape_2400/tape_2400.h; docs/tape-2400.md).
#pragma once

#include "devices/tape_2400/tape_2400.h"

namespace emu {

using TapeCommand = dev::Tape2400::Command;

} // namespace emu
