// `m44 scene PACK NAME [--from F] [--to T] [--by B] [--lens L] [--fill-gaps] [--out DIR]`: a
// scene's frames computed and shown on the 2250, as the thesis's preview of a scene segment
// (chapter 2, R-V5 "preview ... scene segments at will", FROM, TO, BY) through the camera of
// chapter 3 section E (R-K1-R-K4, R-D1-R-D3; docs/scenes.md, "The command"). The scene's two tables
// are read from ACT.LIB and CIT.LIB; each frame is computed at the last minute (SCENE), seen
// through the camera and its mask (SCENE), and shown on the 2250 (PLAY); the per-frame report
// says what it took, and whether the 360/44 kept up with 24 frames a second.
#include "animsys/core/activity_table.h"
#include "animsys/display/picture_display.h"
#include "animsys/library/libraries.h"
#include "animsys/scene/camera.h"
#include "animsys/scene/scene_frames.h"
#include "emulator/core/error.h"
#include "emulator/graphics/display_library.h"
#include "frontend/commands.h"
#include "frontend/image/image_file.h"
#include "frontend/raster/phosphor_raster.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace front::cli {

namespace {

constexpr int face_pixels = 768;
constexpr int bezel_pixels = 24;
constexpr emu::Ticks frame_ns = 41'666'667; // 1/24 s

int frame_option(const Options& options, std::string_view name, int fallback) {
    const std::optional<std::string> text = options.value(name);
    if (!text) {
        return fallback;
    }
    const std::optional<std::uint32_t> n = parse_number(*text);
    if (!n || *n < 1 || *n > 32'767) {
        throw UsageError(std::string(name) + " " + *text +
                         ": not a frame number (a whole number, 1 to 32767)");
    }
    return static_cast<int>(*n);
}

std::string ms(emu::Ticks ns) {
    char text[32];
    std::snprintf(text, sizeof text, "%llu.%03llu", static_cast<unsigned long long>(ns / 1'000'000),
                  static_cast<unsigned long long>(ns / 1'000 % 1'000));
    return text;
}

int scene(Args args) {
    const Options options(args, {"--from", "--to", "--by", "--out", "--lens", "--storage"},
                          {"--fill-gaps"});
    const std::vector<std::string>& words = options.words(2, "PACK and NAME");
    const std::string& pack_path = words[0];
    const std::string& name = words[1];
    const int from = frame_option(options, "--from", 1);
    const int by = frame_option(options, "--by", 1);
    const std::string lens_text = options.value("--lens").value_or("16mm");
    const std::optional<anim::scene::Lens> lens = anim::scene::lens_from_name(lens_text);
    if (!lens) {
        throw UsageError("--lens " + lens_text + ": not a lens (16mm, 35mm or TV)");
    }
    const emu::InstallationConfig config = installation_config(options);
    if (!std::filesystem::exists(pack_path)) {
        std::cerr << "m44 scene: " << pack_path << ": no such pack image\n";
        return exit_failure;
    }
    const std::string where = pack_path + ": scene " + name + ": ";
    std::ostringstream paper;
    emu::Installation installation(config, emu::HostBindings{.printer_paper = &paper,
                                                             .console_paper = &paper,
                                                             .console_keyboard = {}});
    installation.disk(0).mount(dev::CkdImage::open(pack_path, dev::CkdImage::Access::read_only));
    emu::DatasetServices services(installation);
    anim::ArrayArea area(installation.supervisor());
    emu::graphics::DisplayLibrary graphics(installation.supervisor(),
                                           installation.addresses().display,
                                           installation.display_instrument());
    try {
        services.mount(0);
        anim::Libraries libraries(installation, services, 0);
        libraries.open();
        (void)anim::c6_name(name);
        const anim::SceneTables tables = libraries.fetch_scene(name);
        const anim::ActivityTable acts = anim::ActivityTable::load(area, name, tables.activities);
        const anim::CameraTable cams = anim::CameraTable::load(area, name, tables.cameras);
        anim::scene::SceneFrames frames(area, libraries, acts);
        anim::scene::CameraFrames camera(area, libraries, cams, frames, *lens);
        const int last = frames.last_frame();
        const int to = frame_option(options, "--to", last);
        if (last == 0) {
            throw emu::InputError("ITS ACTIVITY TABLE IS EMPTY: NO FRAME TO SHOW");
        }
        if (from > to) {
            throw UsageError("--from " + std::to_string(from) + " is after --to " +
                             std::to_string(to));
        }
        if (to > last) {
            throw UsageError("--to " + std::to_string(to) + ": scene " + name + " ends at frame " +
                             std::to_string(last));
        }
        const std::optional<std::string> out = options.value("--out");
        if (out) {
            std::filesystem::create_directories(*out);
        }
        const std::string warning = camera.gap_warning();
        if (!warning.empty()) {
            std::cout << "WARNING: " << warning
                      << (options.flag("--fill-gaps") ? " (--fill-gaps: filled)\n"
                                                      : " (--fill-gaps fills them)\n");
        }
        const anim::scene::LensWindow window = anim::scene::lens_window(area, *lens);
        anim::PictureDisplay display(area, graphics);
        std::cout << pack_path << ": scene " << name << ", frames " << from << "-" << to << " by "
                  << by << ", lens " << anim::scene::lens_name(*lens) << "\n"
                  << "FRAME  ACTIVITIES  POINTS  LIST BYTES   CPU MS   LOAD MS  24/S\n";
        int shown = 0;
        int kept = 0;
        for (int f = from; f <= to; f += by) {
            emu::Supervisor& supervisor = installation.supervisor();
            const emu::Ticks before = supervisor.cpu().total_ns();
            std::vector<anim::scene::PlacedPicture> placed = frames.frame(f);
            const anim::scene::CameraView view = camera.view(f, options.flag("--fill-gaps"));
            if (!view.window) {
                std::printf("%5d  %10zu  NO CAMERA: %s\n", f, placed.size(), view.warning.c_str());
                anim::scene::free_placed(area, placed);
                continue;
            }
            const anim::Picture picture = anim::scene::view_pictures(
                area, placed, view, window, name + " " + std::to_string(f));
            const anim::PictureReport r = display.show(picture);
            const std::size_t active = placed.size();
            anim::scene::free_placed(area, placed);
            const emu::Ticks cpu = supervisor.cpu().total_ns() - before;
            const bool on_time = cpu + r.load_ns <= frame_ns;
            ++shown;
            kept += on_time ? 1 : 0;
            std::printf("%5d  %10zu  %6u  %10u  %8s  %8s  %s\n", f, active, r.vectors + r.moves,
                        r.buffer_bytes, ms(cpu).c_str(), ms(r.load_ns).c_str(),
                        on_time ? "KEPT UP" : "LATE");
            if (out) {
                const Image face = render(
                    installation.display_instrument().last_regeneration().strokes, face_pixels);
                char file[32];
                std::snprintf(file, sizeof file, "frame_%05d.png", f);
                const std::filesystem::path path = std::filesystem::path(*out) / file;
                if (const auto written = write_image(path.string(), frame_face(face, bezel_pixels));
                    !written.ok()) {
                    throw emu::ConfigError("2250 face " + path.string() + ": " + written.error);
                }
            }
        }
        std::cout << shown << " frames shown, " << kept << " within a 24th of a second\n";
        if (out) {
            std::cout << "2250 faces in " << *out << "\n";
        }
    } catch (const emu::InputError& e) {
        std::cerr << "m44 scene: " << where << e.what() << "\n";
        return exit_failure;
    } catch (const anim::ArrayError& e) {
        std::cerr << "m44 scene: " << where << e.what() << "\n";
        return exit_failure;
    }
    return exit_ok;
}

constexpr Command command_line{
    .name = "scene",
    .synopsis = "scene PACK NAME [--from F] [--to T] [--by B] [--lens 16mm|35mm|TV]\n"
                "      [--fill-gaps] [--out DIR] [--storage SIZE]",
    .summary = "show a scene's frames on the 2250 through its camera: each frame computed,\n"
               "seen through the lens and the mask, with a line a frame (activities, points,\n"
               "list bytes, CPU and load times, whether 24 a second kept up)",
    .run = scene,
    .notes = "NAME is a scene filed by a deck (SCENE, ACT and CAMERA cards). Frames FROM to TO,\n"
             "every BYth (default: all). A frame in a gap of the camera table has no camera and\n"
             "is skipped unless --fill-gaps fills it by linear interpolation. --out writes each\n"
             "frame's 2250 face as DIR/frame_NNNNN.png. The pack is only read.",
};

} // namespace

const Command& scene_command_line() {
    return command_line;
}

} // namespace front::cli
