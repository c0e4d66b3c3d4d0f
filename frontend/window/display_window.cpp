// The GLFW window of the 2250; see display_window.h and docs/display-rendering.md.
#include "frontend/window/display_window.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cstdlib>

namespace front {

namespace {

DisplayWindow* owner(GLFWwindow* w) {
    return static_cast<DisplayWindow*>(glfwGetWindowUserPointer(w));
}

// Function key shortcuts: F1-F8 are keys 0-7 (row 1), Shift+F1-F8 keys 8-15, Ctrl+F1-F8
// keys 16-23, Ctrl+Shift+F1-F8 keys 24-31: the modifier picks the row, F1-F8 the column.
int function_key_for(int key, int mods) {
    if (key < GLFW_KEY_F1 || key > GLFW_KEY_F8) {
        return -1;
    }
    const int column = key - GLFW_KEY_F1;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    const int row = (ctrl ? 2 : 0) + (shift ? 1 : 0);
    return row * function_key_columns + column;
}

} // namespace

WindowLayout window_layout(int framebuffer_width, int framebuffer_height) {
    WindowLayout l;
    l.framebuffer_width = framebuffer_width;
    l.framebuffer_height = framebuffer_height;
    // The face is as large as fits with a keyboard half its width beside it.
    const int side = std::max(1, std::min(framebuffer_height, framebuffer_width * 2 / 3));
    const int panel = side / 2;
    const int x0 = std::max(0, (framebuffer_width - side - panel) / 2);
    const int y0 = std::max(0, (framebuffer_height - side) / 2);
    l.face = {x0, y0, side, side};
    l.panel = {x0 + side, y0, panel, side};
    return l;
}

std::unique_ptr<DisplayWindow> DisplayWindow::open(const WindowOptions& options,
                                                   std::string& error) {
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0') {
        error = "no DISPLAY: the 2250 window needs an X display (run under xvfb-run -a)";
        return nullptr;
    }
    if (glfwInit() != GLFW_TRUE) {
        const char* why = nullptr;
        glfwGetError(&why);
        error = std::string("glfwInit failed: ") + (why ? why : "unknown error");
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    GLFWwindow* window =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (window == nullptr) {
        const char* why = nullptr;
        glfwGetError(&why);
        error = std::string("glfwCreateWindow failed: ") + (why ? why : "unknown error");
        glfwTerminate();
        return nullptr;
    }
    return std::unique_ptr<DisplayWindow>(new DisplayWindow(window, options));
}

DisplayWindow::DisplayWindow(GLFWwindow* window, const WindowOptions& options)
    : m_window(window), m_options(options) {
    glfwMakeContextCurrent(m_window);
    glfwSwapInterval(0); // the caller paces; never block on the display's refresh
    glfwSetWindowUserPointer(m_window, this);
    glfwSetMouseButtonCallback(m_window, [](GLFWwindow* w, int button, int action, int) {
        owner(w)->on_mouse_button(button, action);
    });
    glfwSetCursorPosCallback(m_window,
                             [](GLFWwindow* w, double x, double y) { owner(w)->on_cursor(x, y); });
    glfwSetKeyCallback(m_window, [](GLFWwindow* w, int key, int, int action, int mods) {
        owner(w)->on_key(key, action, mods);
    });
    glfwSetCharCallback(m_window, [](GLFWwindow* w, unsigned c) { owner(w)->on_char(c); });
    glfwSetFramebufferSizeCallback(m_window, [](GLFWwindow* w, int, int) { owner(w)->relayout(); });
    glGenTextures(2, m_textures);
    for (unsigned t : m_textures) {
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    relayout();
}

DisplayWindow::~DisplayWindow() {
    glfwMakeContextCurrent(m_window);
    glDeleteTextures(2, m_textures);
    glfwDestroyWindow(m_window);
    glfwTerminate();
}

void DisplayWindow::relayout() {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(m_window, &w, &h);
    m_layout = window_layout(w, h);
    m_keys = function_keyboard_layout(
        {0, 0, m_layout.panel.width, m_layout.panel.height}); // panel-local pixels
    if (!m_screen || m_screen->size() != m_layout.face.width) {
        // A new face size starts a new face; the last regeneration is put back on it.
        m_screen = std::make_unique<PhosphorScreen>(m_layout.face.width, m_options.look);
        if (m_have_last) {
            m_screen->expose(m_last);
        }
        m_screen->image_into(m_face);
    }
    rebuild_panel();
    m_uploaded = false;
    m_needs_redraw = true;
}

void DisplayWindow::rebuild_panel() {
    m_panel = Image(m_layout.panel.width, m_layout.panel.height);
    FunctionKeyboardView view = m_view;
    if (m_clicked_key >= 0) {
        view.held_key = m_clicked_key;
    }
    draw_function_keyboard(m_panel, m_keys, view);
}

void DisplayWindow::upload() {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const Image* images[2] = {&m_face, &m_panel};
    for (int i = 0; i < 2; ++i) {
        glBindTexture(GL_TEXTURE_2D, m_textures[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, images[i]->width, images[i]->height, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, images[i]->pixels.data());
    }
    m_uploaded = true;
}

void DisplayWindow::draw() {
    glfwMakeContextCurrent(m_window);
    if (!m_uploaded) {
        upload();
    }
    glViewport(0, 0, m_layout.framebuffer_width, m_layout.framebuffer_height);
    glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, m_layout.framebuffer_width, m_layout.framebuffer_height, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    const PixelRect rects[2] = {m_layout.face, m_layout.panel};
    for (int i = 0; i < 2; ++i) {
        const PixelRect& r = rects[i];
        glBindTexture(GL_TEXTURE_2D, m_textures[i]);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0);
        glVertex2i(r.x, r.y);
        glTexCoord2f(1, 0);
        glVertex2i(r.x + r.width, r.y);
        glTexCoord2f(1, 1);
        glVertex2i(r.x + r.width, r.y + r.height);
        glTexCoord2f(0, 1);
        glVertex2i(r.x, r.y + r.height);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
}

WindowInput DisplayWindow::poll() {
    glfwPollEvents();
    if (glfwWindowShouldClose(m_window)) {
        m_pending.close = true;
    }
    if (m_needs_redraw) {
        draw();
        glfwSwapBuffers(m_window);
        m_needs_redraw = false;
    }
    WindowInput out = std::move(m_pending);
    m_pending = WindowInput{};
    return out;
}

void DisplayWindow::show(const dev::Regeneration& regeneration,
                         const FunctionKeyboardView& keyboard) {
    m_screen->expose(regeneration);
    m_last = regeneration;
    m_have_last = true;
    m_screen->image_into(m_face);
    if (!(keyboard == m_view)) {
        m_view = keyboard;
        rebuild_panel();
    }
    m_uploaded = false;
    draw();
    glfwSwapBuffers(m_window);
    m_needs_redraw = false;
}

Image DisplayWindow::read_back() {
    draw();
    glFinish();
    const int w = m_layout.framebuffer_width;
    const int h = m_layout.framebuffer_height;
    Image gl(w, h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, gl.pixels.data());
    Image out(w, h);
    const auto row = static_cast<std::size_t>(w) * 3;
    for (int y = 0; y < h; ++y) { // GL's rows run bottom to top
        std::copy_n(&gl.pixels[static_cast<std::size_t>(h - 1 - y) * row], row,
                    &out.pixels[static_cast<std::size_t>(y) * row]);
    }
    m_needs_redraw = true;
    return out;
}

void DisplayWindow::to_framebuffer(double& x, double& y) const {
    int ww = 0;
    int wh = 0;
    glfwGetWindowSize(m_window, &ww, &wh);
    if (ww > 0 && wh > 0) {
        x *= static_cast<double>(m_layout.framebuffer_width) / ww;
        y *= static_cast<double>(m_layout.framebuffer_height) / wh;
    }
}

bool DisplayWindow::pen_at(double x, double y, PenEvent& pen) const {
    to_framebuffer(x, y);
    const PixelRect& f = m_layout.face;
    const double u = (x - f.x) / f.width;
    const double v = (y - f.y) / f.height;
    if (u < 0 || v < 0 || u >= 1 || v >= 1) {
        return false;
    }
    const int rx = std::clamp(static_cast<int>(u * dev::raster_units), 0, dev::raster_units - 1);
    const int ry = std::clamp(static_cast<int>(v * dev::raster_units), 0, dev::raster_units - 1);
    pen.x = static_cast<std::uint16_t>(rx);
    pen.y = static_cast<std::uint16_t>(dev::raster_units - 1 - ry);
    return true;
}

void DisplayWindow::on_mouse_button(int button, int action) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) {
        return;
    }
    double x = 0;
    double y = 0;
    glfwGetCursorPos(m_window, &x, &y);
    PenEvent pen;
    if (action == GLFW_PRESS) {
        if (pen_at(x, y, pen)) {
            pen.action = PenAction::press;
            m_pending.pen.push_back(pen);
            m_last_pen = pen;
            m_pen_down = true;
            return;
        }
        to_framebuffer(x, y);
        const int key = function_key_at(m_keys, static_cast<int>(x) - m_layout.panel.x,
                                        static_cast<int>(y) - m_layout.panel.y);
        if (key >= 0) {
            m_pending.function_keys.push_back(key);
            m_clicked_key = key;
            rebuild_panel();
            m_uploaded = false;
            m_needs_redraw = true;
        }
        return;
    }
    if (action == GLFW_RELEASE) {
        if (m_pen_down) {
            m_pen_down = false;
            if (!pen_at(x, y, pen)) { // released off the face: where it was last on it
                pen = m_last_pen;
            }
            pen.action = PenAction::release;
            m_pending.pen.push_back(pen);
        }
        if (m_clicked_key >= 0) {
            m_clicked_key = -1;
            rebuild_panel();
            m_uploaded = false;
            m_needs_redraw = true;
        }
    }
}

void DisplayWindow::on_cursor(double x, double y) {
    PenEvent pen;
    if (m_pen_down && pen_at(x, y, pen)) {
        pen.action = PenAction::drag;
        m_pending.pen.push_back(pen);
        m_last_pen = pen;
    }
}

void DisplayWindow::on_key(int key, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) {
        return;
    }
    if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL) != 0) {
        m_pending.close = true;
        return;
    }
    if (const int fk = function_key_for(key, mods); fk >= 0) {
        if (action == GLFW_PRESS) {
            m_pending.function_keys.push_back(fk);
        }
        return;
    }
    switch (key) {
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER:
        m_pending.keys.push_back({KeyKind::end, 0});
        break;
    case GLFW_KEY_ESCAPE:
        m_pending.keys.push_back({KeyKind::cancel, 0});
        break;
    case GLFW_KEY_BACKSPACE:
    case GLFW_KEY_LEFT:
        m_pending.keys.push_back({KeyKind::backspace, 0});
        break;
    case GLFW_KEY_RIGHT:
        m_pending.keys.push_back({KeyKind::advance, 0});
        break;
    case GLFW_KEY_TAB:
        m_pending.keys.push_back({KeyKind::jump, 0});
        break;
    default:
        break;
    }
}

void DisplayWindow::on_char(unsigned codepoint) {
    if (codepoint >= 0x20 && codepoint < 0x7F) {
        m_pending.keys.push_back({KeyKind::character, static_cast<char>(codepoint)});
    }
}

} // namespace front
