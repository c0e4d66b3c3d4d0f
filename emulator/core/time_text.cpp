// Decimal text of emulated times in integer arithmetic (time_text.h has the rounding rule).
#include "emulator/core/time_text.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace emu {

namespace {

std::uint64_t power_of_ten(unsigned digits) {
    if (digits > 9) {
        throw std::invalid_argument("decimal_text: more than 9 digits of scale");
    }
    std::uint64_t p = 1;
    for (unsigned i = 0; i < digits; ++i) {
        p *= 10;
    }
    return p;
}

// Where the binary double nearest value / divisor lies from it: above (1), below (-1), or on
// it (0, the quotient a binary fraction of 53 bits or fewer). The double keeps 53 bits; it lies
// above when the bits after them are more than half the last one kept, that is when the
// remainder of value * 2^k / divisor is more than half the divisor, with k the shift that
// leaves 53 bits before the point. (A remainder of exactly half cannot happen: the divisor is
// a power of ten.)
int double_side(std::uint64_t value, std::uint64_t divisor) {
    if (value == 0) {
        return 0;
    }
    int exponent = 0; // of the highest bit of value / divisor
    if (value >= divisor) {
        exponent = std::bit_width(value / divisor) - 1;
    } else {
        while ((value << -exponent) < divisor) {
            --exponent;
        }
    }
    std::uint64_t remainder = value % divisor;
    for (int k = 0; k < 52 - exponent; ++k) {
        remainder = remainder * 2 % divisor;
    }
    return remainder == 0 ? 0 : (2 * remainder > divisor ? 1 : -1);
}

// value / 10^drop, rounded by the rule; value / 10^scale is the number printed.
std::uint64_t drop_digits(std::uint64_t value, unsigned scale, unsigned drop, Rounding rounding) {
    if (drop == 0) {
        return value;
    }
    const std::uint64_t unit = power_of_ten(drop);
    const std::uint64_t kept = value / unit;
    const std::uint64_t rest = value % unit;
    if (rounding == Rounding::down || rest < unit / 2) {
        return kept;
    }
    if (rest > unit / 2) {
        return kept + 1;
    }
    // A tie: as the double lies; on it, to even (as printf rounds an exact tie).
    const int side = double_side(value, power_of_ten(scale));
    return side > 0 || (side == 0 && kept % 2 == 1) ? kept + 1 : kept;
}

// Digits from the first that is not zero ("0.0120" has three).
std::size_t significant_digits(const std::string& text) {
    const std::size_t first = text.find_first_of("123456789");
    if (first == std::string::npos) {
        return 1;
    }
    return static_cast<std::size_t>(std::count_if(text.begin() + static_cast<std::ptrdiff_t>(first),
                                                  text.end(),
                                                  [](char c) { return c >= '0' && c <= '9'; }));
}

} // namespace

std::string decimal_text(std::uint64_t value, unsigned scale_digits, unsigned decimals,
                         Rounding rounding) {
    const unsigned kept = decimals < scale_digits ? decimals : scale_digits;
    const std::uint64_t units = drop_digits(value, scale_digits, scale_digits - kept, rounding);
    const std::uint64_t per_one = power_of_ten(kept);
    std::string text = std::to_string(units / per_one);
    if (decimals == 0) {
        return text;
    }
    text += '.';
    if (kept > 0) {
        const std::string fraction = std::to_string(units % per_one);
        text.append(kept - fraction.size(), '0');
        text += fraction;
    }
    text.append(decimals - kept, '0');
    return text;
}

std::string ms_significant_text(Ticks ns, unsigned significant) {
    // The ms value's first digit stands at 10^(digits of ns - 7); its decimals follow from that.
    const int first = static_cast<int>(std::to_string(ns).size()) - 7;
    const int wanted = static_cast<int>(significant) - 1 - first;
    const unsigned decimals = wanted > 0 ? static_cast<unsigned>(wanted) : 0;
    std::string text = ms_text(ns, decimals);
    // Rounding can carry into one more digit (999.9996 to 1000.00): then one decimal fewer.
    if (decimals > 0 && significant_digits(text) > significant) {
        text = ms_text(ns, decimals - 1);
    }
    if (text.find('.') != std::string::npos) {
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.') {
            text.pop_back();
        }
    }
    return text;
}

} // namespace emu
