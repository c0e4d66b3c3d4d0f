// Card images written in a test: text placed at its columns, as a keypunch operator would punch
// a batch deck (docs/batch-input.md: control statements with the keyword in columns 1-8 and the
// operands from column 10; data cards in FORTRAN fixed fields).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

namespace anim::test {

// One card: each text placed at its column (1 first), blanks elsewhere.
inline std::string card(std::initializer_list<std::pair<int, std::string_view>> fields) {
    std::string text;
    for (const auto& [column, value] : fields) {
        const auto at = static_cast<std::size_t>(column - 1);
        if (text.size() < at + value.size()) {
            text.resize(at + value.size(), ' ');
        }
        text.replace(at, value.size(), value);
    }
    return text;
}

// A control statement: the keyword in columns 1-8, the operands from column 10.
inline std::string statement(std::string_view keyword, std::string_view operands) {
    return card({{1, keyword}, {10, operands}});
}

} // namespace anim::test
