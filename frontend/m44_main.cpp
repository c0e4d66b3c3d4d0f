// m44: the command line of the Model 44 installation. `m44 --help` lists the subcommands.
#include "frontend/cmd_display.h"
#include "frontend/cmd_lib.h"
#include "frontend/cmd_pack.h"
#include "frontend/cmd_plot.h"
#include "frontend/cmd_tape.h"
#include "frontend/commands.h"

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Subcommand {
    std::string_view name;
    std::string_view usage;
    std::string_view summary;
    int (*run)(front::cli::Args);
};

constexpr Subcommand subcommands[] = {
    {.name = "run",
     .usage = "run [--out DIR] [--deck FILE] [--every N] [--skeletons] [--stick] [--no-film] "
              "[--window [--step]] "
              "[--storage SIZE]",
     .summary = "the main job: the MAN and WOMAN deck (embedded) loaded through the 2540 onto a "
                "fresh pack, RUN mapped onto WOMAN, both shown frame by frame on the 2250 and "
                "filmed on the 835, the per-frame report and the core map; images in DIR "
                "(m44-out)",
     .run = front::cli::run_command},
    {.name = "list",
     .usage = "list [--deck FILE] [--listing FILE] [--storage SIZE] [--console-script FILE|-]",
     .summary = "the first demonstration: list a card deck (the embedded demo deck by default) "
                "on the 1403, with the emulated times",
     .run = front::cli::list_command},
    {.name = "config",
     .usage = "config [--storage SIZE]",
     .summary = "print the installation's configuration chart and core map, and validate it",
     .run = front::cli::config_command},
    {.name = "plot",
     .usage = "plot TAPE OUTDIR [--tiff] [--fine N] [--lens 16mm|35mm|TV|full] "
              "[--raster 1024|4096] [--negative] [--contact-sheet] [--mp4]",
     .summary = "turn a CalComp 835 plot tape into film: frame images, a contact sheet, an MP4",
     .run = front::cli::plot_command},
    {.name = "pack",
     .usage = "pack init PACK VOLSER | pack ls PACK | pack put PACK DSNAME HOSTFILE | "
              "pack get PACK DSNAME[(MEMBER)] HOSTFILE | pack check PACK",
     .summary = "make, list, fill, read and check OS/360 volumes on 2314 pack images "
                "(Hercules CKD), as the operator's utilities did",
     .run = front::cli::pack_command},
    {.name = "tape",
     .usage = "tape init TAPE VOLSER | tape ls TAPE | tape put TAPE DSNAME HOSTFILE | "
              "tape get TAPE FILENO HOSTFILE",
     .summary = "make, list, fill and read 2400 tape images (AWS format, IBM standard labels), "
                "as the operator's utilities did",
     .run = front::cli::tape_command},
    {.name = "display",
     .usage = "display BUFFERFILE [--strokes] [--png OUT] [--window [--overlay FILE]]",
     .summary = "load a raw 2250 buffer image through a channel program, regenerate it, and "
                "report bytes, times, refresh rate and flicker",
     .run = front::cli::display_command},
    {.name = "lib",
     .usage = "lib format PACK | lib ls PACK [LIBRARY] | lib dump PACK LIBRARY NAME[.B] | "
              "lib load PACK DECK [--replace] [--core-map PNG] [--listing FILE]",
     .summary = "the librarian's view of the animation libraries on a 2314 pack: allocate "
                "them, list their indexes as the 2250 screens do, dump one item decoded, "
                "load a card deck of items (the batch input) with its core map",
     .run = front::cli::lib_command},
    {.name = "deck",
     .usage = "deck check FILE | deck punch FILE OUT",
     .summary = "check a card deck (80 columns, EBCDIC characters), or punch it into 80-byte "
                "EBCDIC card images",
     .run = front::cli::deck_command},
};

void print_help() {
    std::cout << "m44: an IBM System/360 Model 44 installation of about 1972\n\n"
                 "usage: m44 SUBCOMMAND [OPTIONS]\n\nsubcommands:\n";
    for (const auto& s : subcommands) {
        std::cout << "  " << s.usage << "\n      " << s.summary << "\n";
    }
    std::cout << "\n  --help     this list\n  --version  the version\n\n"
                 "SIZE is 32K, 64K, 128K or 256K (default 256K).\n";
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        print_help();
        return front::cli::exit_ok;
    }
    if (args[0] == "--version") {
        std::cout << "m44 0.1.0\n";
        return front::cli::exit_ok;
    }
    for (const auto& s : subcommands) {
        if (args[0] == s.name) {
            try {
                return s.run(front::cli::Args(args).subspan(1));
            } catch (const std::exception& error) {
                std::cerr << "m44 " << s.name << ": " << error.what() << "\n";
                return front::cli::exit_failure;
            }
        }
    }
    std::cerr << "m44: unknown subcommand '" << args[0] << "'; m44 --help lists them\n";
    return front::cli::exit_usage;
}
