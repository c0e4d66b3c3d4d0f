// The short (REAL*4) mathematical functions of the IBM System/360 FORTRAN IV library
// (IBM System/360 FORTRAN IV Library Subprograms, C28-6596, which covers FORTRAN IV G, H and
// the Model 44), reconstructed from the methods and constants in
// shared/reference/hfp-fortran.md section 3: SIN and COS (octant reduction in long precision,
// Chebyshev polynomials in short), ATAN and ATAN2 (reduction by 1/x and by 30 degrees, a
// rational approximation), SQRT (a first guess in fixed point and two Newton steps).
//
// Every step is an emulated instruction: the floating-point ones go through the Fpu (which
// charges them), the general-register ones (linkage, octant arithmetic, branches) are charged
// here, instruction by instruction and path by path. docs/cost-model.md ("FORTRAN library")
// lists each function's instruction mix; docs/faithfulness.md says what is reconstructed.
//
// Errors the library diagnoses (SIN/COS of |x| > X'45C90FDA', ATAN2(0,0), SQRT of a negative
// number) throw FortranLibraryError naming the function and the argument's image; the IBM
// library printed a message and went on with a fix-up value, which nothing here needs.
#pragma once

#include "emulator/hfp/real4.h"

#include <stdexcept>

namespace emu {

class FortranLibraryError : public std::domain_error {
public:
    using std::domain_error::domain_error;
};

class FortranLibrary {
public:
    explicit FortranLibrary(Fpu& fpu) : m_fpu(fpu) {}

    // Each call charges the whole call: the caller's LA/L/BALR, the routine's linkage and body.
    Real4 sin(Real4 x);
    Real4 cos(Real4 x);
    Real4 atan(Real4 x);
    Real4 atan2(Real4 y, Real4 x);
    Real4 sqrt(Real4 x);

private:
    Real4 sine_cosine(Real4 x, bool cosine);
    Real4 atan_core(Real4 magnitude);
    void enter(int arguments);
    void leave();
    void charge(Op op, std::uint64_t count = 1) { m_fpu.account().charge(op, count); }
    // A conditional branch: charged taken or not taken; returns the condition.
    bool branch(bool taken);

    Fpu& m_fpu;
};

} // namespace emu
