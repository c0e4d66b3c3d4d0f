// Film output of the CalComp 835: each exposed frame (devices/plotter_835/film.h) as an image
// file through OpenImageIO (m44_image), a contact sheet of the frames as strips of developed
// film on a light box, and an MP4 assembled by ffmpeg when it is on PATH. The look of film is
// not the 2250's phosphor (frontend/raster): the 835's spot is exposed onto film with
// no glow or persistence, and the film's response saturates; docs/plotter-835.md ("Film
// look") gives the model. Host pixel maths only; the same frames give the same bytes.
#pragma once

#include "devices/plotter_835/film.h"
#include "frontend/image/image_file.h"
#include "frontend/raster/phosphor_raster.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace front {

// print: the projection print (bright lines on black, as the film was shown and as the tube
// face looked); negative: the camera original (dark lines on clear base).
enum class FilmLook : std::uint8_t { print, negative };

struct FilmExposure {
    float spot_sigma_ru = 0.8f; // the CRT spot, Gaussian sigma in units of the 1,024 raster
    float exposure = 2.4f;      // density = 1 - exp(-exposure * energy)
    // Relative beam energy of intensity levels 0-3.
    float level_gain[dev::intensity_levels] = {0.3f, 0.5f, 0.75f, 1.0f};
    float point_gain = 1.6f;          // a point dwells and exposes more
    std::uint8_t negative_base = 232; // clear base with fog, on a light box
    std::uint8_t negative_dense = 24; // fully exposed negative
};

// One frame as an image: the lens aperture's picture area, raster x fine pixels wide (fine 1 to
// 8), rows top to bottom, 3 channels (grey).
Image render_frame(const dev::FilmFrame& frame, int fine, FilmLook look,
                   const FilmExposure& exposure = {});

// Strips of developed film: thumbnails of thumb_width pixels, frames_per_strip a strip, the
// gauge's perforations and frame lines (16 mm for the 16 mm and TV lenses, 35 mm otherwise).
Image contact_sheet(std::span<const Image> thumbnails, dev::Lens lens, FilmLook look,
                    int frames_per_strip = 12);
// A box-filtered reduction to width pixels.
Image reduce(const Image& image, int width);

// The path of program in the PATH directories, if it is there and executable.
std::optional<std::filesystem::path> find_on_path(std::string_view program);

struct FilmWriterOptions {
    std::filesystem::path folder;
    ImageFormat format = ImageFormat::png;
    int fine = 1;
    FilmLook look = FilmLook::print;
    bool contact_sheet = false;
    bool mp4 = false;
    int frames_per_second = 24;
    std::ostream* progress = nullptr;  // progress lines (stderr in the command line)
    std::uint32_t expected_frames = 0; // for "time left"; 0 when unknown
    int thumb_width = 160;
    std::uint32_t contact_sheet_limit = 240; // frames shown on the sheet
};

struct FilmSummary {
    std::uint32_t frames = 0;
    std::uint32_t partial_frames = 0;
    std::optional<std::filesystem::path> contact_sheet;
    std::optional<std::filesystem::path> mp4;
    std::vector<std::string> notes; // what was not made, and why
};

class FilmWriter {
public:
    // Creates the folder (emu::ConfigError when it cannot); refuses fine outside 1-8.
    explicit FilmWriter(FilmWriterOptions options);

    // Writes one frame as FOLDER/frame_NNNNN.png (or .tif); throws emu::ConfigError naming the
    // file when it cannot be written. Returns its path.
    std::filesystem::path write(const dev::FilmFrame& frame);
    void write_all(std::span<const dev::FilmFrame> frames);
    // The contact sheet and the MP4 (when asked for), a last progress line; once.
    FilmSummary finish();

    std::uint32_t frames_written() const { return m_summary.frames; }
    std::filesystem::path frame_path(std::uint32_t number) const;

private:
    void report(bool last);

    FilmWriterOptions m_options;
    FilmSummary m_summary;
    std::vector<Image> m_thumbnails;
    dev::Lens m_lens = dev::Lens::mm16;
    std::chrono::steady_clock::time_point m_started;
    std::chrono::steady_clock::time_point m_last_report;
    bool m_finished = false;
};

} // namespace front
