// The REAL*4 pen of the graphics packages; see screen_pen.h.
#include "emulator/graphics/screen_pen.h"

#include <cmath>
#include <string>

namespace emu::graphics {

std::int32_t to_units(double face_inches) {
    return static_cast<std::int32_t>(std::floor(centre_units + units_per_inch * face_inches + 0.5));
}

std::int32_t to_units(Fpu& fpu, Real4 face_inches) {
    const Real4 scaled =
        fpu.multiply(fpu.load(face_inches), units_per_inch_short, Operand::storage);
    return fpu.ifix(fpu.add(scaled, centre_and_half_short, Operand::storage));
}

ViewportMap ViewportMap::compute(Fpu& fpu, const Viewport& viewport) {
    const auto corner = [](double v, const char* which) {
        const Real4 e = Real4::constant(v);
        if (e.to_double() != v) {
            throw GraphicsError(std::string("SGDSL: the viewport's ") + which + " " +
                                std::to_string(v) + " is not a REAL*4 value");
        }
        return e;
    };
    const Rect& w = viewport.window;
    const Rect& s = viewport.screen;
    const ShortRect window{corner(w.left, "window left"), corner(w.bottom, "window bottom"),
                           corner(w.right, "window right"), corner(w.top, "window top")};
    const ShortRect screen{corner(s.left, "screen left"), corner(s.bottom, "screen bottom"),
                           corner(s.right, "screen right"), corner(s.top, "screen top")};
    // SX = (SR - SL) / (WR - WL); OX = SL - WL * SX; the same up the face; each stored.
    const auto axis = [&fpu](Real4 wl, Real4 wr, Real4 sl, Real4 sr, Real4& scale, Real4& offset) {
        const Real4 window_width = fpu.subtract(fpu.load(wr), wl, Operand::storage);
        const Real4 screen_width = fpu.subtract(fpu.load(sr), sl, Operand::storage);
        scale = fpu.store(fpu.divide(screen_width, window_width));
        const Real4 moved = fpu.multiply(fpu.load(wl), scale);
        offset = fpu.store(fpu.subtract(fpu.load(sl), moved));
    };
    ViewportMap map;
    axis(window.left, window.right, screen.left, screen.right, map.scale_x, map.offset_x);
    axis(window.bottom, window.top, screen.bottom, screen.top, map.scale_y, map.offset_y);
    map.screen = screen;
    return map;
}

ShortPoint ViewportMap::map(Fpu& fpu, ShortPoint user) const {
    const Real4 x = fpu.add(fpu.multiply(fpu.load(user.x), scale_x, Operand::storage), offset_x,
                            Operand::storage);
    const Real4 y = fpu.add(fpu.multiply(fpu.load(user.y), scale_y, Operand::storage), offset_y,
                            Operand::storage);
    return ShortPoint{.x = x, .y = y};
}

ViewportMap default_viewport_map() {
    const Rect& a = picture_area;
    return ViewportMap{.scale_x = Real4::from_bits(0x4110'0000), // 1.0
                       .offset_x = Real4{},
                       .scale_y = Real4::from_bits(0x4110'0000),
                       .offset_y = Real4{},
                       .screen = ShortRect::constant(a.left, a.bottom, a.right, a.top)};
}

ScreenPen::ScreenPen() : m_map(default_viewport_map()) {}

void ScreenPen::set_map(const ViewportMap& map) {
    m_map = map;
    m_face_known = m_units_known = false; // the pen is in user inches of the old window
}

void ScreenPen::move(ShortPoint user) {
    m_user = user;
    m_face_known = m_units_known = false;
}

ShortPoint ScreenPen::face(Fpu& fpu) {
    if (!m_face_known) {
        m_face = m_map.map(fpu, m_user);
        m_inside = short_inside(fpu, m_map.screen, m_face);
        m_face_known = true;
    }
    return m_face;
}

std::optional<UnitSegment> ScreenPen::draw(Fpu& fpu, ShortPoint user, bool& cut) {
    ShortPoint a = face(fpu);
    const bool a_inside = m_inside;
    const bool start_units_known = m_units_known && a_inside;
    const UnitPoint start_units = m_units;
    ShortPoint b = m_map.map(fpu, user);
    const bool b_inside = short_inside(fpu, m_map.screen, b);
    m_user = user;
    m_face = b;
    m_inside = b_inside;
    m_face_known = true;
    m_units_known = false;
    cut = !a_inside || !b_inside;
    if (cut && !short_clip_segment(fpu, m_map.screen, a, b)) {
        return std::nullopt;
    }
    // The start's units are those the last call computed when the pen has not been cut since.
    const UnitPoint from =
        start_units_known ? start_units : UnitPoint{to_units(fpu, a.x), to_units(fpu, a.y)};
    const UnitPoint to{to_units(fpu, b.x), to_units(fpu, b.y)};
    if (b_inside) {
        m_units_known = true;
        m_units = to;
    }
    return UnitSegment{.from = from, .to = to};
}

std::optional<UnitPoint> ScreenPen::at(Fpu& fpu, ShortPoint user) {
    move(user);
    const ShortPoint f = face(fpu);
    if (!m_inside) {
        return std::nullopt;
    }
    m_units = UnitPoint{to_units(fpu, f.x), to_units(fpu, f.y)};
    m_units_known = true;
    return m_units;
}

} // namespace emu::graphics
