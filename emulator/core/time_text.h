// Decimal text of emulated times (and other fixed-point counts) in integer arithmetic only.
// Time is integer Ticks (docs/architecture.md, "Time"), so a time prints from its nanoseconds
// without passing through a double.
//
// Rounding rule (Rounding::nearest): the last digit printed is rounded to nearest. A remainder
// of exactly half a unit of that digit (1.2345 ms to three decimals) goes the way the binary
// double nearest the value lies from it: up when that double is above, down when below. That
// is what printf("%.3f", ns / 1e6) and an ostream of ns / 1e6, which these replace, printed, so
// every figure stays as it was ("1.234" for 1.2345, whose double is 1.23449999...; "0.445" for
// 0.4445); a double exactly on the tie (0.0625) goes to the even digit, as printf takes it.
// The direction is found in integers from the bits of the quotient past the 53rd, exactly for
// values below 2^53 (104 days of nanoseconds). Rounding::down cuts the digits after the last
// one off instead.
#pragma once

#include "emulator/core/ticks.h"

#include <cstdint>
#include <string>

namespace emu {

enum class Rounding { nearest, down };

// value / 10^scale_digits with `decimals` digits after the point ("12.346"; no point when
// decimals is 0). decimals above scale_digits pad with zeros.
std::string decimal_text(std::uint64_t value, unsigned scale_digits, unsigned decimals,
                         Rounding rounding = Rounding::nearest);

// Milliseconds, by default to the microsecond: "12.346".
inline std::string ms_text(Ticks ns, unsigned decimals = 3, Rounding rounding = Rounding::nearest) {
    return decimal_text(ns, 6, decimals, rounding);
}

// Microseconds to the nanosecond (exact): "12345.678".
inline std::string us_text(Ticks ns) {
    return decimal_text(ns, 3, 3);
}

// Milliseconds to `significant` significant digits with trailing zeros (and a trailing point)
// dropped, as an ostream's default format shows a double ("2345.68", "12.5", "40"); at least
// one digit before the point is kept, so a time of 10^significant ms or more shows whole.
std::string ms_significant_text(Ticks ns, unsigned significant = 6);

} // namespace emu
