// The live window against the headless raster (frontend/window/display_window.h):
// opens a hidden window, shows a known stroke list, reads the framebuffer back and compares
// the face with render() of the same strokes, and the panel with the software keyboard.
// Tolerance: at most 0.1 % of pixels may differ by more than 2 levels (docs/display-rendering.md;
// measured under Xvfb + llvmpipe: 0). Returns 77 (skipped) when there is no X display.
#include "frontend/window/display_window.h"

#include <cstdio>
#include <cstdlib>

namespace {

using namespace front;

constexpr int threshold = 2;
constexpr double max_fraction = 0.001;

struct Difference {
    std::size_t differing = 0;
    std::size_t pixels = 0;
    int worst = 0;
};

Difference compare(const Image& a, const Image& b) {
    Difference d;
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        d.differing = d.pixels = 1;
        return d;
    }
    d.pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    const auto ch = static_cast<std::size_t>(a.channels);
    for (std::size_t i = 0; i < d.pixels; ++i) {
        int w = 0;
        for (std::size_t c = 0; c < ch; ++c) {
            w = std::max(w, std::abs(a.pixels[i * ch + c] - b.pixels[i * ch + c]));
        }
        d.worst = std::max(d.worst, w);
        d.differing += w > threshold ? 1 : 0;
    }
    return d;
}

bool report(const char* what, const Difference& d) {
    const double fraction = static_cast<double>(d.differing) / static_cast<double>(d.pixels);
    std::printf("%s: %zu of %zu pixels differ by more than %d (%.4f %%), worst %d\n", what,
                d.differing, d.pixels, threshold, fraction * 100.0, d.worst);
    return fraction <= max_fraction;
}

dev::Stroke stroke(int x0, int y0, int x1, int y1, int intensity) {
    dev::Stroke s;
    s.x0 = static_cast<std::uint16_t>(x0);
    s.y0 = static_cast<std::uint16_t>(y0);
    s.x1 = static_cast<std::uint16_t>(x1);
    s.y1 = static_cast<std::uint16_t>(y1);
    s.intensity = static_cast<std::uint8_t>(intensity);
    return s;
}

} // namespace

int main() {
    std::string error;
    WindowOptions options;
    options.width = 900;
    options.height = 600;
    options.visible = false;
    auto window = DisplayWindow::open(options, error);
    if (!window) {
        std::printf("window_test: %s\n", error.c_str());
        const char* display = std::getenv("DISPLAY");
        return display == nullptr || *display == '\0' ? 77 : 1;
    }
    dev::Regeneration regen;
    regen.strokes = {stroke(100, 100, 900, 100, 255), stroke(900, 100, 900, 900, 200),
                     stroke(900, 900, 100, 100, 255), stroke(512, 700, 512, 700, 255),
                     stroke(0, 1023, 1023, 0, 80),    stroke(300, 600, 340, 640, 160)};
    regen.report.refresh_period_ns = 25 * emu::ns_per_ms;
    FunctionKeyboardView view;
    view.overlay_inserted = true;
    view.overlay_code = 0xA5;
    view.lamps = 0x80000003u;
    view.labels[0] = "GO";
    view.labels[31] = "END";

    const WindowInput input = window->poll();
    window->show(regen, view);
    const Image framebuffer = window->read_back();
    const WindowLayout layout = window->layout();
    std::printf("framebuffer %d x %d, face %d px square at (%d, %d)\n", framebuffer.width,
                framebuffer.height, layout.face.width, layout.face.x, layout.face.y);
    bool ok = layout.face.width == layout.face.height && layout.face.width > 0;
    ok = ok && input.pen.empty() && input.function_keys.empty() && input.keys.empty();

    const Image face = crop(framebuffer, layout.face);
    const Image headless = render(regen.strokes, layout.face.width);
    ok = report("face vs headless render", compare(face, headless)) && ok;

    Image panel(layout.panel.width, layout.panel.height);
    draw_function_keyboard(panel, function_keyboard_layout({0, 0, panel.width, panel.height}),
                           view);
    ok =
        report("keyboard vs software panel", compare(crop(framebuffer, layout.panel), panel)) && ok;
    std::printf("window_test: %s\n", ok ? "pass" : "FAIL");
    return ok ? 0 : 1;
}
