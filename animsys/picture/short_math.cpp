// The geometry's REAL*4 arithmetic (short_math.h): each routine below is the sequence the
// FORTRAN IV (G) compiler made of one statement, every floating-point instruction executed on
// the emulated unit.
#include "animsys/picture/short_math.h"

#include "animsys/core/array_area.h"

#include <numbers>
#include <string>

namespace anim::geometry {

namespace {

// The compiler's constants, rounded to 6 hex digits.
const Real4 radian = Real4::constant(std::numbers::pi / 180.0); // X'3F477D1B'
const Real4 degree = Real4::constant(180.0 / std::numbers::pi); // X'42394BB8'

} // namespace

Real4 given(double value, const char* what) {
    try {
        return Real4::from_card(value);
    } catch (const std::domain_error&) {
        throw ArrayError(std::string(what) + ": " + std::to_string(value) +
                         " is not a short floating-point number");
    }
}

namespace {

// A library call, its refusal made the animation system's error.
template <class Call> Real4 library_call(Call&& call) {
    try {
        return call();
    } catch (const emu::FortranLibraryError& e) {
        throw ArrayError(std::string("the FORTRAN library refused the call: ") + e.what());
    }
}

} // namespace

SinCos ShortMath::sin_cos_degrees(Real4 degrees) {
    // LE F0,DEG ; ME F0,RADIAN ; STE F0,ARG
    const Real4 argument =
        m_fpu.store(m_fpu.multiply(m_fpu.load(degrees), radian, emu::Operand::storage));
    SinCos out;
    // CALL SIN ; STE F0,S ; CALL COS ; STE F0,C
    out.sin = m_fpu.store(library_call([&] { return m_library.sin(argument); }));
    out.cos = m_fpu.store(library_call([&] { return m_library.cos(argument); }));
    return out;
}

Real4 ShortMath::atan2_degrees(Real4 dy, Real4 dx) {
    // CALL ATAN2 ; ME F0,DEGREE ; STE F0,A
    const Real4 radians = library_call([&] { return m_library.atan2(dy, dx); });
    return m_fpu.store(m_fpu.multiply(radians, degree, emu::Operand::storage));
}

Real4 ShortMath::difference(Real4 a, Real4 b) {
    return m_fpu.store(m_fpu.subtract(m_fpu.load(a), b, emu::Operand::storage));
}

Real4 ShortMath::length(Real4 dx, Real4 dy) {
    // LE F0,DX ; MER F0,F0 ; LE F2,DY ; MER F2,F2 ; AER F0,F2 ; STE F0,T ; CALL SQRT
    const Real4 x = m_fpu.load(dx);
    const Real4 xx = m_fpu.multiply(x, x);
    const Real4 y = m_fpu.load(dy);
    const Real4 yy = m_fpu.multiply(y, y);
    const Real4 sum = m_fpu.store(m_fpu.add(xx, yy));
    return library_call([&] { return m_library.sqrt(sum); });
}

Real4 ShortMath::sqrt(Real4 a) {
    // CALL SQRT (the argument is in storage already)
    return library_call([&] { return m_library.sqrt(a); });
}

} // namespace anim::geometry
