// `m44 tape`: operator utilities for 2400-series tape reels held as AWSTAPE images, in the way of
// Hercules' hetinit, hetmap/tapemap, hetupd and hetget. They work on the image file directly (as
// a tape librarian's utility, not through the emulated channel): `init` writes a new labelled
// volume (VOL1 and IEHINITT's dummy HDR1), `ls` lists its files and labels, `put` appends a
// labelled data set, `get` extracts one. See docs/tape-2400.md.
#pragma once

#include "frontend/commands.h"

namespace front::cli {

// `m44 tape ARGS` through dispatch(), returning the exit code; tape_command_line() is its
// Command, the usage `m44 tape --help` prints.
int tape_command(Args args);
const Command& tape_command_line();

} // namespace front::cli
