// The 2250's face as a picture: a software rasteriser that draws a regeneration's stroke list
// into an image of the 12 x 12 inch face with a phosphor look (bright core, soft glow, additive
// light, antialiased lines, dots for points) and persistence between regenerations. Follows
// docs/display-rendering.md (devices give strokes, never pixels; the phosphor colour, glow and
// decay model; every constant there is "reconstructed").
// Host pixel maths only: nothing here is emulated time, and the same strokes give the same bytes.
#pragma once

#include "devices/display_2250/display_2250_types.h"
#include "emulator/core/ticks.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace front {

// An 8-bit image: rows top to bottom, channels interleaved (3 = RGB, 4 = RGBA), sRGB encoded.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 3;
    std::vector<std::uint8_t> pixels;

    Image() = default;
    Image(int w, int h, int c = 3);

    std::uint8_t* at(int x, int y) { return &pixels[index(x, y)]; }
    const std::uint8_t* at(int x, int y) const { return &pixels[index(x, y)]; }
    bool operator==(const Image&) const = default;

private:
    std::size_t index(int x, int y) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x)) *
               static_cast<std::size_t>(channels);
    }
};

struct Rgb8 {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
    bool operator==(const Rgb8&) const = default;
};

// How the face looks. Lengths are in raster units (1 RU = 12/1024 in), so a picture looks the
// same at every image size; see docs/display-rendering.md for where each figure comes from.
struct PhosphorLook {
    float core_sigma_ru = 0.6f; // beam spot: Gaussian sigma of the line core
    float glow_sigma_ru = 4.0f; // halation in the faceplate glass
    float glow_gain = 0.3f;     // glow energy relative to the core's
    float point_gain = 1.8f;    // a point dwells (1 us intensify) and so shines brighter
    float min_level = 0.2f;     // brightness of intensity 0 relative to intensity 255
    float exposure = 2.6f;      // energy to light: out = 1 - exp(-exposure * weight * energy)
    std::array<float, 3> phosphor_weights{0.20f, 1.0f, 0.55f}; // P31 green, linear RGB
    Rgb8 background{0, 0, 0};                                  // the unlit face
    emu::Ticks half_life_ns = 20 * emu::ns_per_ms; // persistence: brightness halves in this time
};

// Working space kept between exposures so that a screen allocates nothing per regeneration.
struct ExposureScratch {
    std::vector<float> cells_a;
    std::vector<float> cells_b;
    std::vector<int> cell_index;
    std::vector<float> cell_weight;
};

// The energy (linear light before tone mapping) one regeneration's strokes put on each pixel of
// a size x size face, rows top to bottom (raster y = 1023 is the top row). Deterministic.
std::vector<float> expose_strokes(std::span<const dev::Stroke> strokes, int size,
                                  const PhosphorLook& look = {});
// The same into energy (resized and overwritten), reusing scratch.
void expose_strokes_into(std::vector<float>& energy, std::span<const dev::Stroke> strokes, int size,
                         const PhosphorLook& look, ExposureScratch& scratch);

// The phosphor's saturating response, energy to sRGB bytes (bright cores whiten), as a table.
class ToneCurve {
public:
    explicit ToneCurve(const PhosphorLook& look);
    // Writes a size x size image of energy into out (reshaped to channels 3 or 4).
    void apply(std::span<const float> energy, int size, Image& out, int channels = 3) const;

private:
    std::vector<std::array<std::uint8_t, 3>> m_table;
};

Image tone_map(std::span<const float> energy, int size, const PhosphorLook& look = {},
               int channels = 3);

// Stateless: one regeneration drawn on a dark face, no persistence.
Image render(std::span<const dev::Stroke> strokes, int size, const PhosphorLook& look = {});

// A face with memory. Each expose() first fades what is on the face by the time since the
// previous regeneration began (started_ns; the report's refresh_period_ns when start times do
// not advance), then lights the new strokes: a pixel keeps the larger of its faded glow and its
// fresh excitation, so a steady picture looks exactly like render() and a picture that moves
// leaves a fading trail.
class PhosphorScreen {
public:
    explicit PhosphorScreen(int size, PhosphorLook look = {});

    void expose(const dev::Regeneration& regeneration);
    // Fade by elapsed emulated time without new strokes.
    void fade(emu::Ticks elapsed_ns);
    void clear();

    int size() const { return m_size; }
    const PhosphorLook& look() const { return m_look; }
    const std::vector<float>& energy() const { return m_energy; }
    Image image(int channels = 3) const;
    void image_into(Image& out, int channels = 3) const;
    std::uint64_t exposures() const { return m_exposures; }

private:
    int m_size;
    PhosphorLook m_look;
    ToneCurve m_tone;
    std::vector<float> m_energy;
    std::vector<float> m_fresh;
    ExposureScratch m_scratch;
    std::uint64_t m_exposures = 0;
    emu::Ticks m_last_start_ns = 0;
};

// The fraction of brightness left after elapsed_ns with the look's half-life.
double persistence_factor(emu::Ticks elapsed_ns, const PhosphorLook& look = {});

// The face framed by a dark bezel of bezel px on each side (a square of face.width + 2 bezel).
Image frame_face(const Image& face, int bezel);

} // namespace front
