// The phosphor rasteriser: stroke lists to face images; see phosphor_raster.h and
// docs/display-rendering.md (core + glow exposure, saturating P31 response, persistence).
#include "frontend/raster/phosphor_raster.h"

#include <algorithm>
#include <cmath>

namespace front {

namespace {

constexpr int exp_table_size = 256;
constexpr float core_radius_sigmas = 3.0f;
constexpr int tone_table_size = 4096;
constexpr float tone_max_energy = 16.0f;

float srgb_encode(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    if (linear <= 0.0031308f) {
        return 12.92f * linear;
    }
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
    if (encoded <= 0.04045f) {
        return encoded / 12.92f;
    }
    return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

std::uint8_t to_byte(float encoded) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(encoded, 0.0f, 1.0f) * 255.0f));
}

// Draws line cores into an energy buffer: a Gaussian across the beam's path with round caps,
// exp(-d^2 / 2 sigma^2) read from a table over d^2 in [0, R^2].
class CorePainter {
public:
    CorePainter(std::vector<float>& energy, int size, const PhosphorLook& look)
        : m_energy(energy), m_size(size), m_scale(static_cast<float>(size) / dev::raster_units) {
        const float true_sigma = look.core_sigma_ru * m_scale;
        const float sigma = std::max(true_sigma, 0.5f);
        // A spot narrower than a pixel spreads its light, not more of it, over the pixel.
        m_amplitude = true_sigma / sigma;
        m_radius = core_radius_sigmas * sigma;
        m_radius2 = m_radius * m_radius;
        m_table_step = m_radius2 / (exp_table_size - 1);
        m_inv_step = 1.0f / m_table_step;
        for (int i = 0; i < exp_table_size; ++i) {
            const float d2 = static_cast<float>(i) * m_table_step;
            m_table[static_cast<std::size_t>(i)] = std::exp(-d2 / (2.0f * sigma * sigma));
        }
        m_min_level = look.min_level;
        m_point_gain = look.point_gain;
    }

    void paint(const dev::Stroke& s) {
        const float level =
            m_amplitude * (m_min_level + (1.0f - m_min_level) * (s.intensity / 255.0f));
        const float ax = (s.x0 + 0.5f) * m_scale;
        const float ay = (dev::raster_units - 1 - s.y0 + 0.5f) * m_scale;
        const float bx = (s.x1 + 0.5f) * m_scale;
        const float by = (dev::raster_units - 1 - s.y1 + 0.5f) * m_scale;
        const float dx = bx - ax;
        const float dy = by - ay;
        const float len2 = dx * dx + dy * dy;
        if (len2 < 1e-6f) {
            paint_dot(ax, ay, level * m_point_gain);
            return;
        }
        const float inv_len2 = 1.0f / len2;
        const bool x_major = std::abs(dx) >= std::abs(dy);
        const float major_len = x_major ? std::abs(dx) : std::abs(dy);
        const float half_band = m_radius * std::sqrt(len2) / major_len + 1.0f;
        const float lo = (x_major ? std::min(ax, bx) : std::min(ay, by)) - m_radius;
        const float hi = (x_major ? std::max(ax, bx) : std::max(ay, by)) + m_radius;
        const int first = std::max(0, static_cast<int>(std::floor(lo)));
        const int last = std::min(m_size - 1, static_cast<int>(std::floor(hi)));
        for (int major = first; major <= last; ++major) {
            const float c = major + 0.5f;
            float t = x_major ? (c - ax) / dx : (c - ay) / dy;
            t = std::clamp(t, 0.0f, 1.0f);
            const float centre = x_major ? ay + t * dy : ax + t * dx;
            const int m0 = std::max(0, static_cast<int>(std::floor(centre - half_band)));
            const int m1 = std::min(m_size - 1, static_cast<int>(std::floor(centre + half_band)));
            for (int minor = m0; minor <= m1; ++minor) {
                const float px = (x_major ? major : minor) + 0.5f;
                const float py = (x_major ? minor : major) + 0.5f;
                float u = ((px - ax) * dx + (py - ay) * dy) * inv_len2;
                u = std::clamp(u, 0.0f, 1.0f);
                const float ex = px - (ax + u * dx);
                const float ey = py - (ay + u * dy);
                add(x_major ? major : minor, x_major ? minor : major, ex * ex + ey * ey, level);
            }
        }
    }

private:
    void paint_dot(float cx, float cy, float level) {
        const int x0 = std::max(0, static_cast<int>(std::floor(cx - m_radius)));
        const int x1 = std::min(m_size - 1, static_cast<int>(std::floor(cx + m_radius)));
        const int y0 = std::max(0, static_cast<int>(std::floor(cy - m_radius)));
        const int y1 = std::min(m_size - 1, static_cast<int>(std::floor(cy + m_radius)));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const float ex = x + 0.5f - cx;
                const float ey = y + 0.5f - cy;
                add(x, y, ex * ex + ey * ey, level);
            }
        }
    }

    void add(int x, int y, float d2, float level) {
        if (d2 >= m_radius2) {
            return;
        }
        const auto i = static_cast<std::size_t>(d2 * m_inv_step + 0.5f);
        m_energy[static_cast<std::size_t>(y) * static_cast<std::size_t>(m_size) +
                 static_cast<std::size_t>(x)] += level * m_table[std::min<std::size_t>(i, 255)];
    }

    std::vector<float>& m_energy;
    int m_size;
    float m_scale;
    float m_amplitude = 1.0f;
    float m_radius = 1.0f;
    float m_radius2 = 1.0f;
    float m_table_step = 1.0f;
    float m_inv_step = 1.0f;
    float m_min_level = 0.2f;
    float m_point_gain = 1.0f;
    std::array<float, exp_table_size> m_table{};
};

// A running sum's leftovers (what adding then subtracting the same values leaves) are not
// light: drop them before they become denormals, which are slow and meaningless here.
float settle(double v) {
    return v < 1e-12 ? 0.0f : static_cast<float>(v);
}

// One pass of a box filter of width 2r + 1 along rows (outside the face counts as dark).
void box_rows(const std::vector<float>& src, std::vector<float>& dst, int size, int r) {
    const double inv = 1.0 / (2 * r + 1);
    for (int y = 0; y < size; ++y) {
        const float* in = &src[static_cast<std::size_t>(y) * static_cast<std::size_t>(size)];
        float* out = &dst[static_cast<std::size_t>(y) * static_cast<std::size_t>(size)];
        double acc = 0.0;
        for (int x = 0; x < std::min(r, size); ++x) {
            acc += in[x];
        }
        for (int x = 0; x < size; ++x) {
            if (x + r < size) {
                acc += in[x + r];
            }
            if (x - r - 1 >= 0) {
                acc -= in[x - r - 1];
            }
            out[x] = settle(acc * inv);
        }
    }
}

// The same down the columns, a row at a time so memory is read in order.
void box_columns(const std::vector<float>& src, std::vector<float>& dst, int size, int r) {
    const double inv = 1.0 / (2 * r + 1);
    const auto n = static_cast<std::size_t>(size);
    std::vector<double> acc(n, 0.0);
    auto row = [&](int y) { return &src[static_cast<std::size_t>(y) * n]; };
    for (int y = 0; y < std::min(r, size); ++y) {
        for (std::size_t x = 0; x < n; ++x) {
            acc[x] += row(y)[x];
        }
    }
    for (int y = 0; y < size; ++y) {
        if (y + r < size) {
            const float* add = row(y + r);
            for (std::size_t x = 0; x < n; ++x) {
                acc[x] += add[x];
            }
        }
        if (y - r - 1 >= 0) {
            const float* sub = row(y - r - 1);
            for (std::size_t x = 0; x < n; ++x) {
                acc[x] -= sub[x];
            }
        }
        float* out = &dst[static_cast<std::size_t>(y) * n];
        for (std::size_t x = 0; x < n; ++x) {
            out[x] = settle(acc[x] * inv);
        }
    }
}

// The glow is smooth, so it is worked out on a coarser grid (cells of f x f pixels, with f
// about sigma / 1.5), blurred there by three box passes each way (a close Gaussian), and added
// back over the face, times gain, by bilinear interpolation. Outside the face counts as dark.
void add_glow(std::vector<float>& energy, int size, float sigma_px, float gain,
              ExposureScratch& scratch) {
    const int f = std::max(1, static_cast<int>(sigma_px / 1.5f));
    const int g = (size + f - 1) / f;
    const auto gn = static_cast<std::size_t>(g);
    const auto n = static_cast<std::size_t>(size);
    std::vector<float>& a = scratch.cells_a;
    std::vector<float>& b = scratch.cells_b;
    a.assign(gn * gn, 0.0f);
    b.assign(gn * gn, 0.0f);
    const float inv_area = 1.0f / static_cast<float>(f * f);
    for (int y = 0; y < size; ++y) {
        const float* in = &energy[static_cast<std::size_t>(y) * n];
        float* out = &a[static_cast<std::size_t>(y / f) * gn];
        for (int x = 0; x < size; ++x) {
            out[x / f] += in[x] * inv_area;
        }
    }
    const float sigma_cells = sigma_px / static_cast<float>(f);
    const int r =
        std::max(1, static_cast<int>(std::lround(
                        (std::sqrt(4.0f * sigma_cells * sigma_cells + 1.0f) - 1.0f) / 2)));
    for (int pass = 0; pass < 3; ++pass) {
        box_rows(a, b, g, r);
        std::swap(a, b);
    }
    for (int pass = 0; pass < 3; ++pass) {
        box_columns(a, b, g, r);
        std::swap(a, b);
    }
    // Pixel centre x + 0.5 sits at cell coordinate (x + 0.5) / f - 0.5.
    scratch.cell_index.resize(n);
    scratch.cell_weight.resize(n);
    for (int x = 0; x < size; ++x) {
        const float c = (static_cast<float>(x) + 0.5f) / static_cast<float>(f) - 0.5f;
        const float fl = std::floor(c);
        scratch.cell_index[static_cast<std::size_t>(x)] = static_cast<int>(fl);
        scratch.cell_weight[static_cast<std::size_t>(x)] = c - fl;
    }
    const std::vector<float>& cells = a;
    auto cell = [&](int cx, int cy) {
        if (cx < 0 || cy < 0 || cx >= g || cy >= g) {
            return 0.0f;
        }
        return cells[static_cast<std::size_t>(cy) * gn + static_cast<std::size_t>(cx)];
    };
    for (int y = 0; y < size; ++y) {
        const int cy = scratch.cell_index[static_cast<std::size_t>(y)];
        const float wy = scratch.cell_weight[static_cast<std::size_t>(y)];
        float* row = &energy[static_cast<std::size_t>(y) * n];
        for (int x = 0; x < size; ++x) {
            const int cx = scratch.cell_index[static_cast<std::size_t>(x)];
            const float wx = scratch.cell_weight[static_cast<std::size_t>(x)];
            const float top = cell(cx, cy) * (1 - wx) + cell(cx + 1, cy) * wx;
            const float bottom = cell(cx, cy + 1) * (1 - wx) + cell(cx + 1, cy + 1) * wx;
            row[x] += gain * (top * (1 - wy) + bottom * wy);
        }
    }
}

} // namespace

Image::Image(int w, int h, int c)
    : width(w), height(h), channels(c),
      pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
             static_cast<std::size_t>(c)) {}

void expose_strokes_into(std::vector<float>& energy, std::span<const dev::Stroke> strokes, int size,
                         const PhosphorLook& look, ExposureScratch& scratch) {
    size = std::max(size, 0);
    energy.assign(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0.0f);
    if (size == 0 || strokes.empty()) {
        return;
    }
    CorePainter painter(energy, size, look);
    for (const dev::Stroke& s : strokes) {
        painter.paint(s);
    }
    if (look.glow_gain > 0.0f) {
        const float sigma_px = look.glow_sigma_ru * static_cast<float>(size) / dev::raster_units;
        add_glow(energy, size, sigma_px, look.glow_gain, scratch);
    }
}

std::vector<float> expose_strokes(std::span<const dev::Stroke> strokes, int size,
                                  const PhosphorLook& look) {
    std::vector<float> energy;
    ExposureScratch scratch;
    expose_strokes_into(energy, strokes, size, look, scratch);
    return energy;
}

ToneCurve::ToneCurve(const PhosphorLook& look) : m_table(tone_table_size) {
    const float bg[3] = {srgb_decode(look.background.r / 255.0f),
                         srgb_decode(look.background.g / 255.0f),
                         srgb_decode(look.background.b / 255.0f)};
    // Indexed by sqrt(E / E_max): fine steps near black, where the glow's tail lives.
    for (int i = 0; i < tone_table_size; ++i) {
        const float f = static_cast<float>(i) / (tone_table_size - 1);
        const float e = f * f * tone_max_energy;
        for (int c = 0; c < 3; ++c) {
            const float lit = 1.0f - std::exp(-look.exposure * look.phosphor_weights[c] * e);
            m_table[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] =
                to_byte(srgb_encode(bg[c] + lit));
        }
    }
}

void ToneCurve::apply(std::span<const float> energy, int size, Image& out, int channels) const {
    const auto n = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
    const auto ch = static_cast<std::size_t>(channels);
    out.width = size;
    out.height = size;
    out.channels = channels;
    out.pixels.resize(n * ch);
    for (std::size_t i = 0; i < n; ++i) {
        const float e = i < energy.size() ? std::clamp(energy[i], 0.0f, tone_max_energy) : 0.0f;
        const auto k =
            static_cast<std::size_t>(std::sqrt(e / tone_max_energy) * (tone_table_size - 1) + 0.5f);
        std::uint8_t* p = &out.pixels[i * ch];
        p[0] = m_table[k][0];
        p[1] = m_table[k][1];
        p[2] = m_table[k][2];
        if (channels == 4) {
            p[3] = 255;
        }
    }
}

Image tone_map(std::span<const float> energy, int size, const PhosphorLook& look, int channels) {
    Image image;
    ToneCurve(look).apply(energy, size, image, channels);
    return image;
}

Image render(std::span<const dev::Stroke> strokes, int size, const PhosphorLook& look) {
    return tone_map(expose_strokes(strokes, size, look), size, look);
}

double persistence_factor(emu::Ticks elapsed_ns, const PhosphorLook& look) {
    if (look.half_life_ns == 0) {
        return 0.0;
    }
    return std::exp2(-static_cast<double>(elapsed_ns) / static_cast<double>(look.half_life_ns));
}

PhosphorScreen::PhosphorScreen(int size, PhosphorLook look)
    : m_size(size), m_look(look), m_tone(look),
      m_energy(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0.0f) {}

Image PhosphorScreen::image(int channels) const {
    Image out;
    image_into(out, channels);
    return out;
}

void PhosphorScreen::image_into(Image& out, int channels) const {
    m_tone.apply(m_energy, m_size, out, channels);
}

void PhosphorScreen::fade(emu::Ticks elapsed_ns) {
    const auto f = static_cast<float>(persistence_factor(elapsed_ns, m_look));
    for (float& e : m_energy) {
        e *= f;
    }
}

void PhosphorScreen::clear() {
    std::fill(m_energy.begin(), m_energy.end(), 0.0f);
    m_exposures = 0;
    m_last_start_ns = 0;
}

void PhosphorScreen::expose(const dev::Regeneration& regeneration) {
    if (m_exposures > 0) {
        // The face has been fading since the previous pass began.
        const emu::Ticks elapsed = regeneration.started_ns > m_last_start_ns
                                       ? regeneration.started_ns - m_last_start_ns
                                       : regeneration.report.refresh_period_ns;
        fade(elapsed);
    }
    expose_strokes_into(m_fresh, regeneration.strokes, m_size, m_look, m_scratch);
    for (std::size_t i = 0; i < m_energy.size(); ++i) {
        m_energy[i] = std::max(m_energy[i], m_fresh[i]);
    }
    m_last_start_ns = regeneration.started_ns;
    ++m_exposures;
}

Image frame_face(const Image& face, int bezel) {
    const int side = face.width + 2 * bezel;
    Image out(side, side, face.channels);
    const Rgb8 outer{46, 46, 50};
    const Rgb8 inner{20, 20, 22};
    const int lip = std::max(1, bezel / 6);
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            std::uint8_t* p = out.at(x, y);
            const int edge = std::min({x, y, side - 1 - x, side - 1 - y});
            const bool in_face = edge >= bezel;
            if (in_face) {
                const std::uint8_t* q = face.at(x - bezel, y - bezel);
                std::copy(q, q + face.channels, p);
                continue;
            }
            const Rgb8 c = edge >= bezel - lip ? inner : (edge < lip ? Rgb8{70, 70, 74} : outer);
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            if (face.channels == 4) {
                p[3] = 255;
            }
        }
    }
    return out;
}

} // namespace front
