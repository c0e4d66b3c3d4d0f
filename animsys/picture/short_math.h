// The REAL*4 arithmetic of the animation system's geometry, as a 360/44 FORTRAN IV program
// computed it: short hexadecimal floating point with the hardware's truncation (IBM System/360
// Principles of Operation, A22-6821, "Floating-Point Arithmetic"; emulator/hfp/real4.h) and
// the FORTRAN IV library's SIN, COS and ATAN2 (C28-6596; emulator/hfp/fortran_library.h).
//
// Every operation is an emulated instruction charged through the supervisor, so emulated time
// runs on by it. The loops' other instructions (LA, BCT, the halfword moves of misaligned
// operands) are the profiles of geometry_cost.h; the floating-point ones are charged here, as
// they are executed, and nowhere else.
//
// The constants of a routine (1.0, pi/180) are the compiler's: rounded, free at run time. The
// values the routines work on are read from the arrays as the images in core (UpicArray::
// point_e, AngleTable::value_e); a value handed in by a caller (a card's or a typed field's
// number) is taken as the library's input conversion leaves it: rounded (ERRATA 1).
#pragma once

#include "emulator/hfp/fortran_library.h"
#include "emulator/hfp/real4.h"
#include "emulator/supervisor/supervisor.h"

#include <cstdint>

namespace anim::geometry {

using emu::Real4;

inline constexpr Real4 short_zero = Real4::from_bits(0x0000'0000);
inline constexpr Real4 short_one = Real4::from_bits(0x4110'0000);

// A number handed to a routine, rounded to short (exact for a value that is already short).
// Throws ArrayError naming `what` when it has no short image.
Real4 given(double value, const char* what);

// SIN and COS of one angle, each a short result of the library.
struct SinCos {
    Real4 sin = short_zero;
    Real4 cos = short_one;
};

class ShortMath {
public:
    explicit ShortMath(emu::Supervisor& supervisor) : m_fpu(supervisor), m_library(m_fpu) {}
    ShortMath(const ShortMath&) = delete;
    ShortMath& operator=(const ShortMath&) = delete;

    emu::Fpu& fpu() noexcept { return m_fpu; }

    // Each routine below refuses what the library refuses (SIN or COS of an argument past its
    // limit, ATAN2(0, 0), SQRT of a negative number) with ArrayError naming the call and the
    // argument's image, as the library's message did.
    //
    // SIN and COS of an angle in degrees (R-A1's rotations): LE DEG; ME RADIAN; STE ARG; the
    // SIN call; STE; the COS call; STE.
    SinCos sin_cos_degrees(Real4 degrees);
    // ATAN2(DY, DX) in degrees, (-180, 180]: the library call, then ME by 180/pi and STE.
    Real4 atan2_degrees(Real4 dy, Real4 dx);
    // A - B: LE, SE, STE.
    Real4 difference(Real4 a, Real4 b);
    // SQRT(DX*DX + DY*DY): LE, MER, LE, MER, AER, STE, the SQRT call.
    Real4 length(Real4 dx, Real4 dy);
    // SQRT(A) of a value the caller has stored: the library call alone.
    Real4 sqrt(Real4 a);

    // Exponent overflows since construction: a result beyond short floating point.
    std::uint64_t overflows() const { return m_fpu.count(emu::HfpCondition::exponent_overflow); }

private:
    emu::Fpu m_fpu;
    emu::FortranLibrary m_library;
};

} // namespace anim::geometry
