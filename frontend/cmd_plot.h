// `m44 plot TAPE OUTDIR`: the CalComp 835's off-line controller turns a plot tape into film
// (devices/plotter_835/plot_controller.h, frontend/film/film_writer.h).
#pragma once

#include "frontend/commands.h"

namespace front::cli {

// `m44 plot ARGS` through dispatch(), returning the exit code; plot_command_line() is its
// Command, the usage `m44 plot --help` prints.
int plot_command(Args args);
const Command& plot_command_line();

} // namespace front::cli
