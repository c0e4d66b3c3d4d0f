// `m44 plot TAPE OUTDIR`: the CalComp 835's off-line controller turns a plot tape into film
// (devices/plotter_835/plot_controller.h, frontend/film/film_writer.h).
#pragma once

#include "frontend/commands.h"

namespace front::cli {

// m44 plot TAPE OUTDIR [--tiff] [--fine N] [--lens 16mm|35mm|TV|full] [--raster 1024|4096]
//                      [--negative] [--contact-sheet] [--mp4]
int plot_command(Args args);
const Command& plot_command_line();

} // namespace front::cli
