// The live 2250: a GLFW window showing the face from each regeneration's strokes (the software
// phosphor raster uploaded as a texture, so it is the headless image pixel for pixel), the
// programmed function keyboard beside it, the mouse as the light pen and the host keyboard as
// the alphameric keyboard. Plain data in and out: no device class, no emulated time (the caller
// paces emulated time to real time). Controls: docs/display-rendering.md ("The window").
// GL 2.1 compatibility context (fixed function), which llvmpipe under Xvfb provides.
#pragma once

#include "devices/display_2250/display_2250_types.h"
#include "frontend/raster/function_keyboard.h"
#include "frontend/raster/phosphor_raster.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace front {

struct WindowOptions {
    int width = 1152; // window size in screen coordinates
    int height = 768;
    std::string title = "IBM 2250 Display Unit";
    bool visible = true; // false: a hidden window (tests read the framebuffer back)
    PhosphorLook look{};
};

enum class PenAction : std::uint8_t { press, drag, release };

// The light pen: the mouse over the face, in raster units (origin lower left). press is the
// tip switch closing (left button down), drag a move while it is held, release its opening.
struct PenEvent {
    PenAction action = PenAction::press;
    std::uint16_t x = 0;
    std::uint16_t y = 0;
    bool operator==(const PenEvent&) const = default;
};

// The alphameric keyboard. character carries printable ASCII (the caller maps it to EBCDIC).
enum class KeyKind : std::uint8_t { character, end, cancel, advance, backspace, jump };

struct KeyEvent {
    KeyKind kind = KeyKind::character;
    char character = 0;
    bool operator==(const KeyEvent&) const = default;
};

// Everything the person did since the previous poll(), in order within each list.
struct WindowInput {
    std::vector<PenEvent> pen;
    std::vector<KeyEvent> keys;
    std::vector<int> function_keys; // 0-31, pressed by click or shortcut
    bool close = false;             // the window's close button, or Ctrl+Q
};

// Where things are in the framebuffer (pixels, y down).
struct WindowLayout {
    int framebuffer_width = 0;
    int framebuffer_height = 0;
    PixelRect face;  // always square
    PixelRect panel; // the function keyboard
};

// Pure layout arithmetic, shared by drawing, hit testing and tests.
WindowLayout window_layout(int framebuffer_width, int framebuffer_height);

class DisplayWindow {
public:
    // Opens the window (one per process: it owns GLFW's initialisation). On failure returns
    // null and says why in error, e.g. "no DISPLAY: ..." when there is no X display.
    static std::unique_ptr<DisplayWindow> open(const WindowOptions& options, std::string& error);
    ~DisplayWindow();
    DisplayWindow(const DisplayWindow&) = delete;
    DisplayWindow& operator=(const DisplayWindow&) = delete;

    // Processes the host's events and returns what happened since the last poll.
    WindowInput poll();
    // Exposes one regeneration onto the face (with persistence) and presents it.
    void show(const dev::Regeneration& regeneration, const FunctionKeyboardView& keyboard);
    // Draws the current picture again into the back buffer and returns the framebuffer's
    // pixels (RGB, rows top to bottom) without presenting: what the next swap would show.
    Image read_back();

    WindowLayout layout() const { return m_layout; }
    // The face raster as last uploaded (the headless image of the same exposures).
    const Image& face_image() const { return m_face; }

private:
    explicit DisplayWindow(GLFWwindow* window, const WindowOptions& options);

    void relayout();
    void rebuild_panel();
    void upload();
    void draw();
    void on_mouse_button(int button, int action);
    void on_cursor(double x, double y);
    void on_key(int key, int action, int mods);
    void on_char(unsigned codepoint);
    bool pen_at(double x, double y, PenEvent& pen) const;
    void to_framebuffer(double& x, double& y) const;

    GLFWwindow* m_window;
    WindowOptions m_options;
    WindowLayout m_layout;
    FunctionKeyboardLayout m_keys;
    std::unique_ptr<PhosphorScreen> m_screen;
    dev::Regeneration m_last;
    bool m_have_last = false;
    FunctionKeyboardView m_view;
    Image m_face;
    Image m_panel;
    unsigned m_textures[2] = {0, 0};
    bool m_uploaded = false;
    bool m_pen_down = false;
    PenEvent m_last_pen;
    int m_clicked_key = -1;
    bool m_needs_redraw = true;
    WindowInput m_pending;
};

} // namespace front
