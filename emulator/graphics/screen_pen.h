// The pen of a graphics package, in REAL*4: where it is in the user's inches, its face point
// under the current viewport, and its buffer units when the last call computed them. The 2250
// package (display_library.h) and the film's trace (animsys/display/film_output.h) draw through
// one, so the film has the 2250's strokes to the unit, and a polyline maps and converts each of
// its points once, as a package keeping the last point in its work area does.
//
// Every step is on the caller's unit (Fpu): the map (ViewportMap::map), the scissor test
// (short_inside), the cut (short_clip_segment) and the units (to_units), charged as they run.
#pragma once

#include "emulator/hfp/short_clip.h"

#include <cstdint>
#include <optional>
#include <stdexcept>

namespace emu::graphics {

class GraphicsError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The mapping of table inches onto the 2250's buffer units (see the decisions above).
inline constexpr std::int32_t units_per_inch = 341;
inline constexpr std::int32_t centre_units = 2046;
inline constexpr std::int32_t face_units = 4092; // +6 in: the last raster unit, 1023
inline constexpr std::int32_t units_per_raster_unit = 4;
inline constexpr std::int32_t marker_half_units = 16; // 4 RU each way

// A rectangle in inches.
struct Rect {
    double left = 0;
    double bottom = 0;
    double right = 0;
    double top = 0;
    double width() const { return right - left; }
    double height() const { return top - bottom; }
    bool contains(double x, double y) const {
        return x >= left && x <= right && y >= bottom && y <= top;
    }
    bool operator==(const Rect&) const = default;
};

inline constexpr Rect face{-6.0, -6.0, 6.0, 6.0};

// The package's REAL*4 constants, as images (display_library_test checks each against
// Real4::constant): 341 units an inch, the centre 2046 with the 0.5 that makes IFIX round, and
// the face's edges.
inline constexpr Real4 units_per_inch_short = Real4::from_bits(0x4315'5000);  // 341 = X'155'
inline constexpr Real4 centre_and_half_short = Real4::from_bits(0x437F'E800); // X'7FE.8'
inline constexpr ShortRect face_short{.left = Real4::from_bits(0xC160'0000),  // -6
                                      .bottom = Real4::from_bits(0xC160'0000),
                                      .right = Real4::from_bits(0x4160'0000), // +6
                                      .top = Real4::from_bits(0x4160'0000)};
inline constexpr Rect picture_area{-6.0, -4.5, 6.0, 4.5};

// The user's data window mapped onto a rectangle of the face (GSP's SDATL and SGDSL), which is
// also the scissor rectangle (SSCIS). Every corner is a REAL*4 value.
struct Viewport {
    Rect window = picture_area; // user inches
    Rect screen = picture_area; // face inches
    bool operator==(const Viewport&) const = default;
};

// A viewport as SGDSL leaves it in the package's work area: per axis a scale and an offset, and
// the scissor rectangle, all REAL*4.
struct ViewportMap {
    Real4 scale_x;
    Real4 offset_x;
    Real4 scale_y;
    Real4 offset_y;
    ShortRect screen;
    // SGDSL's arithmetic, charged on fpu. GraphicsError when a corner has no exact short image.
    static ViewportMap compute(Fpu& fpu, const Viewport& viewport);
    // User inches to face inches: LE, ME, AE an axis.
    ShortPoint map(Fpu& fpu, ShortPoint user) const;
};

// Face inches to buffer units on the unit: ME 341, AE 2046.5, IFIX. Callers keep v on the face.
std::int32_t to_units(Fpu& fpu, Real4 face_inches);
// The same for a constant, exactly: floor(2046 + 341 v + 0.5) (for tests and instruments; equal
// to the unit's result wherever 341 v is exact in short).
std::int32_t to_units(double face_inches);

struct UnitPoint {
    std::int32_t x = 0;
    std::int32_t y = 0;
    friend constexpr bool operator==(UnitPoint, UnitPoint) = default;
};

struct UnitSegment {
    UnitPoint from;
    UnitPoint to;
};

class ScreenPen {
public:
    // At (0, 0) under the default viewport, the picture area onto itself: the package's DATA,
    // scale 1 and offset 0, nothing computed.
    ScreenPen();

    const ViewportMap& map() const { return m_map; }
    // A new viewport's map (SGDSL's, computed by the caller): what is known of the pen's face
    // point goes.
    void set_map(const ViewportMap& map);

    // The pen to a point with the beam off: nothing computed until a vector needs it.
    void move(ShortPoint user);
    // The vector from the pen to `user`, cut to the screen, in buffer units; nullopt when nothing
    // of it is left. `cut` says whether the scissor changed it. The pen ends at `user`.
    std::optional<UnitSegment> draw(Fpu& fpu, ShortPoint user, bool& cut);
    // The pen to `user` and its units; nullopt when it is off the screen.
    std::optional<UnitPoint> at(Fpu& fpu, ShortPoint user);

private:
    ShortPoint face(Fpu& fpu); // the pen's face point, mapped and tested when not yet known

    ViewportMap m_map;
    ShortPoint m_user{};
    bool m_face_known = false;
    ShortPoint m_face{};
    bool m_inside = false;
    bool m_units_known = false; // the units of the pen's face point (it is on the screen)
    UnitPoint m_units{};
};

// The default viewport's map as a constant (INGDS's DATA).
ViewportMap default_viewport_map();

} // namespace emu::graphics
