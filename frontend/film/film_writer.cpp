// Film output of the CalComp 835; see film_writer.h and docs/plotter-835.md ("Film look",
// "Contact sheet", "MP4"). Film gauges: SMPTE 16 mm (7.62 mm pitch, one perforation a frame each
// side) and 35 mm (19 mm pitch, four perforations a frame each side).
#include "frontend/film/film_writer.h"

#include "emulator/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace front {

namespace {

constexpr int max_fine = 8;

// Distance-based exposure of one segment into energy (w x h, rows top to bottom).
void expose_segment(std::vector<float>& energy, int w, int h, float ax, float ay, float bx,
                    float by, float gain, float sigma) {
    const float radius = std::max(1.5f, 3.0f * sigma);
    const float inv_two_sigma2 = 1.0f / (2.0f * sigma * sigma);
    const int x_lo = std::max(0, static_cast<int>(std::floor(std::min(ax, bx) - radius)));
    const int x_hi = std::min(w - 1, static_cast<int>(std::ceil(std::max(ax, bx) + radius)));
    const int y_lo = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - radius)));
    const int y_hi = std::min(h - 1, static_cast<int>(std::ceil(std::max(ay, by) + radius)));
    const float dx = bx - ax, dy = by - ay;
    const float len2 = dx * dx + dy * dy;
    const float len = std::sqrt(len2);
    for (int y = y_lo; y <= y_hi; ++y) {
        const float py = y + 0.5f;
        int from = x_lo, to = x_hi;
        if (std::fabs(dy) > 1e-3f) {
            // The band of the line within radius of this row, widened by the slope.
            const float xc = ax + (py - ay) * dx / dy;
            const float half = radius * len / std::fabs(dy) + 1.0f;
            from = std::max(x_lo, static_cast<int>(std::floor(xc - half)));
            to = std::min(x_hi, static_cast<int>(std::ceil(xc + half)));
        }
        float* row = &energy[static_cast<std::size_t>(y) * static_cast<std::size_t>(w)];
        for (int x = from; x <= to; ++x) {
            const float px = x + 0.5f;
            float t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0f;
            t = std::clamp(t, 0.0f, 1.0f);
            const float ex = ax + t * dx - px, ey = ay + t * dy - py;
            const float d2 = ex * ex + ey * ey;
            if (d2 <= radius * radius) {
                row[x] += gain * std::exp(-d2 * inv_two_sigma2);
            }
        }
    }
}

void fill(Image& image, int x0, int y0, int x1, int y1, std::uint8_t value) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, image.width);
    y1 = std::min(y1, image.height);
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* p = image.at(x, y);
            for (int c = 0; c < image.channels; ++c) {
                p[c] = value;
            }
        }
    }
}

struct Gauge {
    double width_mm;
    double image_w_mm;
    double pitch_mm;
    int perforations;    // per frame, each side
    double perf_w_mm;    // across the film
    double perf_h_mm;    // along the film
    double perf_edge_mm; // from the film edge to the perforation's near side
};

Gauge gauge_for(dev::Lens lens) {
    if (lens == dev::Lens::mm16 || lens == dev::Lens::tv) {
        return {16.0, 10.26, 7.62, 1, 1.83, 1.27, 0.9};
    }
    return {35.0, 21.95, 19.0, 4, 2.8, 1.98, 2.0};
}

std::string duration_text(double seconds) {
    const auto total = static_cast<long long>(std::max(0.0, seconds) + 0.5);
    std::ostringstream out;
    out << total / 60 << ':' << std::setw(2) << std::setfill('0') << total % 60;
    return out.str();
}

} // namespace

Image render_frame(const dev::FilmFrame& frame, int fine, FilmLook look,
                   const FilmExposure& exposure) {
    if (fine < 1 || fine > max_fine) {
        throw emu::ConfigError("film: --fine " + std::to_string(fine) + " must be 1 to 8");
    }
    const dev::LensMask mask = dev::LensMask::for_lens(frame.lens);
    const double px_per_unit = static_cast<double>(frame.raster) * fine / dev::plot_units;
    const int w = static_cast<int>(std::lround(mask.width * px_per_unit));
    const int h = static_cast<int>(std::lround(mask.height * px_per_unit));
    const double top_px = (mask.bottom + mask.height) * px_per_unit;
    const double left_px = mask.left * px_per_unit;
    const float sigma = exposure.spot_sigma_ru * static_cast<float>(frame.raster) * fine / 1'024;
    std::vector<float> energy(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0f);
    for (const dev::FilmStroke& s : frame.strokes) {
        const auto x = [&](std::uint16_t v) {
            return static_cast<float>((v + 0.5) * fine - left_px);
        };
        const auto y = [&](std::uint16_t v) {
            return static_cast<float>(top_px - (v + 0.5) * fine);
        };
        float gain =
            exposure.level_gain[std::min<std::uint8_t>(s.level, dev::intensity_levels - 1)];
        if (s.x0 == s.x1 && s.y0 == s.y1) {
            gain *= exposure.point_gain;
        }
        expose_segment(energy, w, h, x(s.x0), y(s.y0), x(s.x1), y(s.y1), gain, sigma);
    }
    Image image(w, h, 3);
    for (std::size_t i = 0; i < energy.size(); ++i) {
        const float density = 1.0f - std::exp(-exposure.exposure * energy[i]);
        float value = 255.0f * density;
        if (look == FilmLook::negative) {
            value = exposure.negative_base -
                    density * (exposure.negative_base - exposure.negative_dense);
        }
        const auto byte = static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 255.0f)));
        image.pixels[i * 3] = image.pixels[i * 3 + 1] = image.pixels[i * 3 + 2] = byte;
    }
    return image;
}

Image reduce(const Image& image, int width) {
    width = std::max(1, std::min(width, image.width));
    const int height = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(image.height) * width / image.width)));
    Image out(width, height, image.channels);
    for (int y = 0; y < height; ++y) {
        const int sy0 = y * image.height / height;
        const int sy1 = std::max(sy0 + 1, (y + 1) * image.height / height);
        for (int x = 0; x < width; ++x) {
            const int sx0 = x * image.width / width;
            const int sx1 = std::max(sx0 + 1, (x + 1) * image.width / width);
            for (int c = 0; c < image.channels; ++c) {
                unsigned sum = 0;
                for (int yy = sy0; yy < sy1; ++yy) {
                    for (int xx = sx0; xx < sx1; ++xx) {
                        sum += image.at(xx, yy)[c];
                    }
                }
                const auto n = static_cast<unsigned>((sy1 - sy0) * (sx1 - sx0));
                out.at(x, y)[c] = static_cast<std::uint8_t>((sum + n / 2) / n);
            }
        }
    }
    return out;
}

Image contact_sheet(std::span<const Image> thumbnails, dev::Lens lens, FilmLook look,
                    int frames_per_strip) {
    constexpr std::uint8_t light_box = 255;
    const std::uint8_t base = look == FilmLook::print ? 8 : 226;
    const int thumb_w = thumbnails.empty() ? 160 : thumbnails.front().width;
    const int thumb_h = thumbnails.empty() ? 117 : thumbnails.front().height;
    const Gauge g = gauge_for(lens);
    const double px_per_mm = thumb_w / g.image_w_mm;
    const int strip_w = static_cast<int>(std::lround(g.width_mm * px_per_mm));
    const int pitch = std::max(thumb_h + 2, static_cast<int>(std::lround(g.pitch_mm * px_per_mm)));
    const int gap = std::max(8, strip_w / 6);
    const int count = static_cast<int>(thumbnails.size());
    frames_per_strip = std::max(1, frames_per_strip);
    const int strips = std::max(1, (count + frames_per_strip - 1) / frames_per_strip);
    const int rows = std::min(std::max(count, 1), frames_per_strip);
    Image sheet(gap + strips * (strip_w + gap), 2 * gap + rows * pitch, 3);
    fill(sheet, 0, 0, sheet.width, sheet.height, light_box);
    const int perf_w = std::max(2, static_cast<int>(std::lround(g.perf_w_mm * px_per_mm)));
    const int perf_h = std::max(2, static_cast<int>(std::lround(g.perf_h_mm * px_per_mm)));
    const int perf_edge = static_cast<int>(std::lround(g.perf_edge_mm * px_per_mm));
    for (int s = 0; s < strips; ++s) {
        const int left = gap + s * (strip_w + gap);
        const int in_strip = std::min(frames_per_strip, count - s * frames_per_strip);
        const int strip_rows = std::max(in_strip, 1);
        fill(sheet, left, gap, left + strip_w, gap + strip_rows * pitch, base);
        for (int r = 0; r < strip_rows; ++r) {
            const int top = gap + r * pitch;
            // Perforations, each side, evenly along the frame's pitch (light shines through).
            for (int p = 0; p < g.perforations; ++p) {
                const int py = top + (2 * p + 1) * pitch / (2 * g.perforations) - perf_h / 2;
                fill(sheet, left + perf_edge, py, left + perf_edge + perf_w, py + perf_h,
                     light_box);
                fill(sheet, left + strip_w - perf_edge - perf_w, py, left + strip_w - perf_edge,
                     py + perf_h, light_box);
            }
            const int index = s * frames_per_strip + r;
            if (index >= count) {
                continue;
            }
            const Image& t = thumbnails[static_cast<std::size_t>(index)];
            const int tx = left + (strip_w - t.width) / 2;
            const int ty = top + (pitch - t.height) / 2;
            for (int y = 0; y < t.height && ty + y < sheet.height; ++y) {
                for (int x = 0; x < t.width && tx + x < sheet.width; ++x) {
                    for (int c = 0; c < 3; ++c) {
                        sheet.at(tx + x, ty + y)[c] = t.at(x, y)[std::min(c, t.channels - 1)];
                    }
                }
            }
        }
    }
    return sheet;
}

std::optional<std::filesystem::path> find_on_path(std::string_view program) {
    const char* path = std::getenv("PATH");
    if (path == nullptr) {
        return std::nullopt;
    }
    std::string_view rest(path);
    while (!rest.empty()) {
        const std::size_t colon = rest.find(':');
        const std::string_view dir = rest.substr(0, colon);
        rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
        if (dir.empty()) {
            continue;
        }
        const std::filesystem::path candidate = std::filesystem::path(dir) / program;
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec) &&
            ::access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
    }
    return std::nullopt;
}

FilmWriter::FilmWriter(FilmWriterOptions options) : m_options(std::move(options)) {
    if (m_options.fine < 1 || m_options.fine > max_fine) {
        throw emu::ConfigError("film: --fine " + std::to_string(m_options.fine) +
                               " must be 1 to 8");
    }
    std::error_code ec;
    std::filesystem::create_directories(m_options.folder, ec);
    if (ec || !std::filesystem::is_directory(m_options.folder)) {
        throw emu::ConfigError("film: cannot make the output folder '" + m_options.folder.string() +
                               "'" + (ec ? ": " + ec.message() : ""));
    }
    m_started = m_last_report = std::chrono::steady_clock::now();
}

std::filesystem::path FilmWriter::frame_path(std::uint32_t number) const {
    std::array<char, 32> name{};
    std::snprintf(name.data(), name.size(), "frame_%05u.%s", number,
                  m_options.format == ImageFormat::tiff ? "tif" : "png");
    return m_options.folder / name.data();
}

std::filesystem::path FilmWriter::write(const dev::FilmFrame& frame) {
    const Image image = render_frame(frame, m_options.fine, m_options.look);
    const std::filesystem::path path = frame_path(frame.number);
    const ImageFileResult result = write_image(path.string(), image, m_options.format);
    if (!result.ok()) {
        throw emu::ConfigError("film: frame " + std::to_string(frame.number) + ": cannot write '" +
                               path.string() + "': " + result.error);
    }
    m_lens = frame.lens;
    ++m_summary.frames;
    if (frame.partial) {
        ++m_summary.partial_frames;
    }
    if (m_options.contact_sheet && m_thumbnails.size() < m_options.contact_sheet_limit) {
        m_thumbnails.push_back(reduce(image, m_options.thumb_width));
    }
    report(false);
    return path;
}

void FilmWriter::write_all(std::span<const dev::FilmFrame> frames) {
    for (const auto& f : frames) {
        write(f);
    }
}

void FilmWriter::report(bool last) {
    if (m_options.progress == nullptr) {
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!last && now - m_last_report < std::chrono::seconds(1)) {
        return;
    }
    m_last_report = now;
    const double seconds = std::chrono::duration<double>(now - m_started).count();
    const double rate = seconds > 0 ? m_summary.frames / seconds : 0.0;
    std::ostream& out = *m_options.progress;
    out << "film: " << m_summary.frames;
    if (m_options.expected_frames > 0) {
        out << " of " << m_options.expected_frames;
    }
    out << " frames, " << std::fixed << std::setprecision(1) << rate << " frames/s";
    if (m_options.expected_frames > m_summary.frames && rate > 0) {
        out << ", about " << duration_text((m_options.expected_frames - m_summary.frames) / rate)
            << " left";
    } else if (last) {
        out << ", " << duration_text(seconds) << " in all";
    }
    out << "\n" << std::defaultfloat;
}

FilmSummary FilmWriter::finish() {
    if (m_finished) {
        return m_summary;
    }
    m_finished = true;
    report(true);
    if (m_options.contact_sheet) {
        const Image sheet = contact_sheet(m_thumbnails, m_lens, m_options.look);
        const std::filesystem::path path =
            m_options.folder /
            (m_options.format == ImageFormat::tiff ? "contact_sheet.tif" : "contact_sheet.png");
        const ImageFileResult result = write_image(path.string(), sheet, m_options.format);
        if (!result.ok()) {
            throw emu::ConfigError("film: cannot write the contact sheet '" + path.string() +
                                   "': " + result.error);
        }
        m_summary.contact_sheet = path;
        if (m_summary.frames > m_options.contact_sheet_limit) {
            m_summary.notes.push_back("the contact sheet shows the first " +
                                      std::to_string(m_options.contact_sheet_limit) + " of " +
                                      std::to_string(m_summary.frames) + " frames");
        }
    }
    if (m_options.mp4) {
        const std::string pattern =
            (m_options.folder /
             (m_options.format == ImageFormat::tiff ? "frame_%05d.tif" : "frame_%05d.png"))
                .string();
        const std::filesystem::path mp4 = m_options.folder / "film.mp4";
        const std::string rate = std::to_string(m_options.frames_per_second);
        const auto ffmpeg = find_on_path("ffmpeg");
        if (!ffmpeg) {
            m_summary.notes.push_back("no MP4: ffmpeg is not on PATH; the frames are " + pattern +
                                      "; with ffmpeg installed, run: ffmpeg -framerate " + rate +
                                      " -i " + pattern + " -c:v libx264 -pix_fmt yuv420p " +
                                      mp4.string());
        } else if (m_summary.frames == 0) {
            m_summary.notes.push_back("no MP4: no frames were exposed");
        } else {
            std::vector<std::string> args{ffmpeg->string(),
                                          "-hide_banner",
                                          "-loglevel",
                                          "error",
                                          "-y",
                                          "-framerate",
                                          rate,
                                          "-i",
                                          pattern,
                                          "-vf",
                                          "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                          "-c:v",
                                          "libx264",
                                          "-pix_fmt",
                                          "yuv420p",
                                          mp4.string()};
            std::vector<char*> argv;
            for (auto& a : args) {
                argv.push_back(a.data());
            }
            argv.push_back(nullptr);
            pid_t pid = 0;
            int status = 0;
            if (::posix_spawn(&pid, ffmpeg->c_str(), nullptr, nullptr, argv.data(), environ) != 0 ||
                ::waitpid(pid, &status, 0) != pid || !WIFEXITED(status) ||
                WEXITSTATUS(status) != 0) {
                m_summary.notes.push_back("no MP4: ffmpeg (" + ffmpeg->string() +
                                          ") failed; the frames are " + pattern);
            } else {
                m_summary.mp4 = mp4;
            }
        }
    }
    return m_summary;
}

} // namespace front
