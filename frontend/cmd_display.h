// `m44 display`: load a raw 2250 buffer image (the bytes a channel program would write) into an
// IBM 2250 Display Unit Model 1 through a real channel program (Set Buffer Address and Stop,
// Write Buffer, Set Buffer Address and Start: X'07' X'01' X'27'), run emulated time for a few
// regenerations and print each regeneration's report. See docs/display-2250.md.
#pragma once

#include "frontend/commands.h"

namespace front::cli {

// `m44 display ARGS` through dispatch(), returning the exit code; display_command_line() is its
// Command, the usage `m44 display --help` prints.
int display_command(Args args);
const Command& display_command_line();

} // namespace front::cli
