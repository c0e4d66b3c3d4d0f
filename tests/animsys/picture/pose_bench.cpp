// Benchmark of the frame computation (issue 7): host frames a second computing SPST frames of a
// 16-limb figure of 250 points (the deck's MAN, its UPICs given more flesh points), and the
// emulated 360/44 time each frame costs on the cost model. docs/performance.md records both.
#include "animsys/batch/deck_loader.h"
#include "animsys/core/angle_table.h"
#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "animsys/library/libraries.h"
#include "animsys/picture/pose.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/machine/installation.h"
#include "tapes/embedded_decks.h"
#include "tests/support/animsys_area.h"
#include "tests/support/pack_tools.h"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <sstream>
#include <unistd.h>

namespace {

struct Figure {
    std::ostringstream paper;
    std::ostringstream typewriter;
    emu::Installation machine{anim::test::animation_config(),
                              emu::HostBindings{.printer_paper = &paper,
                                                .console_paper = &typewriter,
                                                .console_keyboard = nullptr}};
    std::filesystem::path pack = std::filesystem::temp_directory_path() /
                                 ("m44_pose_bench_" + std::to_string(::getpid()) + ".2314");
    emu::DatasetServices services{machine};
    anim::Libraries libraries{machine, services, 0};
    anim::ArrayArea area{machine.supervisor()};
    std::optional<anim::SpicArray> man;
    std::optional<anim::AngleTable> runa;
    int points = 0;

    Figure() {
        emu::test::init_volume(pack);
        machine.disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        libraries.format();
        const anim::batch::LoadReport loaded = anim::batch::load_deck(
            machine, area, libraries,
            anim::batch::parse_deck(anim::batch::cards_from_text(emu::embedded_manwoman_deck())),
            {.replace = false, .keep_in_core = true});
        std::vector<anim::UpicArray> man_upics;
        for (const anim::batch::StoredItem& item : loaded.items) {
            if (item.kind == "SPIC" && item.name == "MAN") {
                man.emplace(area, item.arrays.at(0).handle);
            } else if (item.kind == "ANGT") {
                runa.emplace(area, item.arrays.at(0).handle);
            } else if (item.kind == "UPIC" && item.name.starts_with("MAN.")) {
                man_upics.emplace_back(area, item.arrays.at(0).handle);
            }
        }
        // More flesh, round the limbs, until the figure has 250 points (hinges included).
        for (const anim::UpicArray& u : man_upics) {
            points += u.point_count();
        }
        for (std::size_t i = 0; points < 250; ++i, ++points) {
            anim::UpicArray& u = man_upics[i % man_upics.size()];
            const anim::UpicPoint last = u.point(u.rows_used());
            u.add_point({.x = last.x + 0.01, .y = last.y, .intensity = 1});
        }
    }
    ~Figure() {
        machine.disk(0).unmount();
        std::filesystem::remove(pack);
    }
};

void BM_SpstFrame16Limbs250Points(benchmark::State& state) {
    Figure f;
    emu::Ticks cpu_ns = 0;
    std::int64_t frames = 0;
    int key = 1;
    for (auto _ : state) {
        const anim::FrameResult r = anim::compute_frame(f.area, *f.man, *f.runa, key, "BENCH");
        cpu_ns += r.cpu_ns;
        ++frames;
        anim::free_picture(f.area, r.picture);
        key = key % f.runa->key_frames_used() + 1;
    }
    state.SetItemsProcessed(frames);
    state.counters["points"] = f.points;
    state.counters["emulated ms/frame"] =
        static_cast<double>(cpu_ns) / 1e6 / static_cast<double>(std::max<std::int64_t>(frames, 1));
}
BENCHMARK(BM_SpstFrame16Limbs250Points)->Unit(benchmark::kMicrosecond);

} // namespace
