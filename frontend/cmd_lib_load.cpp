// `m44 lib load PACK DECK`: the batch load job of R-I6 on an emulated installation with the pack
// on 2314 drive 0: the deck is read by the 2540, checked, built in core and filed in the
// libraries (animsys/batch/deck_loader.h), the listing printed on the 1403. With --core-map the
// arrays stay in core after the load and the core map is drawn: storage, the resident program,
// the overlay area and every block of the array area with how much of it is used.
#include "animsys/batch/deck_loader.h"
#include "animsys/core/array_area.h"
#include "animsys/library/libraries.h"
#include "emulator/core/error.h"
#include "emulator/core/host_file.h"
#include "frontend/cmd_lib.h"
#include "frontend/image/image_file.h"
#include "frontend/lib/core_map_view.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace front::cli {

int lib_load(Args args) {
    const Options options(args, {"--core-map", "--listing"}, {"--replace"});
    const std::string& pack_path = options.words(2, "PACK and DECK")[0];
    const std::string& deck_path = options.words()[1];
    // The deck is checked card by card before the machine is built.
    const std::vector<dev::CardImage> deck =
        dev::parse_deck(emu::read_host_file(deck_path, "card deck"), deck_path);

    std::ostringstream paper;
    std::unique_ptr<emu::ReplacingFile> listing;
    if (const auto path = options.value("--listing")) {
        listing = std::make_unique<emu::ReplacingFile>(*path, "listing");
    }
    emu::Installation machine(
        animation_installation(),
        emu::HostBindings{.printer_paper =
                              listing ? &listing->stream() : static_cast<std::ostream*>(&paper),
                          .console_paper = &std::cout,
                          .console_keyboard = nullptr});
    machine.disk(0).mount(dev::CkdImage::open(pack_path, dev::CkdImage::Access::read_write));
    emu::DatasetServices services(machine);
    try {
        services.mount(0);
    } catch (const emu::InputError& error) {
        throw emu::InputError("pack " + pack_path + " holds no OS/360 volume (" + error.what() +
                              "): run m44 pack init");
    }
    anim::Libraries libraries(machine, services, 0);
    try {
        libraries.open();
    } catch (const emu::InputError& error) {
        throw emu::InputError("PACK " + pack_path + " HOLDS NO ANIMATION LIBRARIES (" +
                              std::string(error.what()) + "): RUN m44 lib format");
    }
    anim::ArrayArea area(machine.supervisor());
    const bool core_map = options.value("--core-map").has_value();
    const anim::batch::LoadJobReport report =
        anim::batch::run_load_job(machine, area, libraries, deck, deck_path,
                                  {.replace = options.flag("--replace"), .keep_in_core = core_map});
    libraries.close();
    machine.printer().flush();
    if (dev::CkdImage* pack = machine.disk(0).pack(); pack != nullptr) {
        pack->sync();
    }
    if (listing) {
        listing->commit();
        std::cout << "\n1403 printer output written to " << *options.value("--listing") << "\n";
    } else {
        std::cout << "\n1403 printer output:\n" << paper.str();
    }
    std::cout << "\n" << report.text();
    if (core_map) {
        const anim::CoreSnapshot snapshot = area.snapshot("AFTER THE LOAD");
        std::cout << "\n" << snapshot.text;
        const front::Image image = front::draw_core_map(front::core_map_picture(
            snapshot, "CORE MAP AFTER LOADING " +
                          std::filesystem::path(deck_path).filename().string() + ": " +
                          std::to_string(area.usage().arrays) + " ARRAYS"));
        const std::string png = *options.value("--core-map");
        if (const auto written = front::write_image(png, image); !written.ok()) {
            throw emu::InputError("core map " + png + ": " + written.error);
        }
        std::cout << "core map drawn in " << png << "\n";
    }
    if (!report.load) {
        // The refusal is in the listing and the report above; the reason goes to stderr too.
        std::cerr << "m44 lib load: " << deck_path << ": " << report.error << "\n";
    }
    return report.load ? exit_ok : exit_failure;
}

} // namespace front::cli
