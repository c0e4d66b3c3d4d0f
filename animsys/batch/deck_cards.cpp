// The card level of the R-I6 batch deck: columns, FORTRAN IV F and I input fields (GC28-6515),
// names (docs/layouts.md section 1) and OS/360 utility control statements (GC28-6586). See
// deck_cards.h and docs/batch-input.md.
#include "animsys/batch/deck_cards.h"

#include "emulator/core/error.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <system_error>

namespace anim::batch::detail {
namespace {

bool is_letter(char c) {
    return c >= 'A' && c <= 'Z';
}
bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

std::string trimmed(std::string_view text) {
    const auto first = text.find_first_not_of(' ');
    if (first == std::string_view::npos) {
        return {};
    }
    const auto last = text.find_last_not_of(' ');
    return std::string(text.substr(first, last - first + 1));
}

// The first nonblank column of from..to, or 0.
int first_punched(const Card& card, int from, int to) {
    for (int c = from; c <= to; ++c) {
        if (column(card, c) != ' ') {
            return c;
        }
    }
    return 0;
}

// A field's text after the F/I rules on blanks: left and right blanks go, an embedded blank is
// refused. FORTRAN IV would read an embedded blank as a zero (GC28-6515); the deck refuses it,
// because on a hand-punched card it is far more often a shifted field than a meant zero
// (reconstructed, docs/batch-input.md "Numbers").
std::string number_text(const Card& card, int from, int to, std::string_view field) {
    const std::string text = trimmed(columns(card, from, to));
    if (text.find(' ') != std::string::npos) {
        fail(card, from, to, field, "'" + text + "' HAS AN EMBEDDED BLANK");
    }
    return text;
}

struct Position {
    const Card* card = nullptr;
    int column = 0;
};

// Columns of text[begin, end) for a message: the span on the card where it starts.
void locate(const std::vector<Position>& pos, std::size_t begin, std::size_t end, const Card*& card,
            int& from, int& to) {
    const std::size_t top = pos.size() - 1; // pos is never empty here
    begin = std::min(begin, top);
    const std::size_t last = std::min(end > begin ? end - 1 : begin, top);
    card = pos[begin].card;
    from = pos[begin].column;
    to = pos[last].card == card ? pos[last].column : last_operand_column;
}

} // namespace

void fail(const Card& card, int from, int to, std::string_view field, std::string_view what) {
    std::string message = "card " + std::to_string(card.number) + ", ";
    message += from == to ? "column " + std::to_string(from)
                          : "columns " + std::to_string(from) + "-" + std::to_string(to);
    if (!field.empty()) {
        message += " (" + std::string(field) + ")";
    }
    message += ": " + std::string(what);
    const std::string ident = trimmed(columns(card, 73, 80));
    if (!ident.empty()) {
        message += " [" + ident + "]";
    }
    throw emu::InputError(message);
}

char column(const Card& card, int c) {
    const auto i = static_cast<std::size_t>(c - 1);
    return c >= 1 && i < card.text.size() ? card.text[i] : ' ';
}

std::string columns(const Card& card, int from, int to) {
    std::string text;
    for (int c = from; c <= to; ++c) {
        text += column(card, c);
    }
    return text;
}

bool blank(const Card& card, int from, int to) {
    return first_punched(card, from, to) == 0;
}

bool is_comment(const Card& card) {
    return column(card, 1) == '*';
}

void expect_blank(const Card& card, int from, int to) {
    const int first = first_punched(card, from, to);
    if (first == 0) {
        return;
    }
    int last = first;
    for (int c = first; c <= to; ++c) {
        if (column(card, c) != ' ') {
            last = c;
        }
    }
    fail(card, first, last, "",
         "'" + trimmed(columns(card, first, last)) + "' IS PUNCHED OUTSIDE EVERY FIELD");
}

void check_name(const Card& card, int from, int to, std::string_view field, std::string_view name) {
    if (name.empty()) {
        fail(card, from, to, field, "A NAME IS MISSING");
    }
    if (name.size() > 6) {
        fail(card, from, to, field, "NAME " + std::string(name) + " IS LONGER THAN 6 CHARACTERS");
    }
    for (std::size_t k = 0; k < name.size(); ++k) {
        if (!(is_letter(name[k]) || (k > 0 && is_digit(name[k])))) {
            fail(card, from, to, field,
                 "NAME " + std::string(name) + " IS NOT A NAME: A-Z FIRST, THEN A-Z OR 0-9");
        }
    }
}

std::string name_field(const Card& card, int from, std::string_view field) {
    const int to = from + 5;
    const int first = first_punched(card, from, to);
    if (first == 0) {
        return {};
    }
    if (first != from) {
        fail(card, from, to, field,
             "THE NAME MUST BEGIN IN COLUMN " + std::to_string(from) + " (LEFT-JUSTIFIED)");
    }
    int end = from; // one past the name's last column
    while (end <= last_data_column && column(card, end) != ' ') {
        ++end;
    }
    const std::string name = columns(card, from, end - 1);
    if (end - from > 6) {
        fail(card, from, end - 1, field, "NAME " + name + " IS LONGER THAN 6 CHARACTERS");
    }
    if (!blank(card, end, to)) {
        fail(card, from, to, field,
             "'" + trimmed(columns(card, from, to)) + "' HAS AN EMBEDDED BLANK");
    }
    check_name(card, from, to, field, name);
    return name;
}

PicRef upic_field(const Card& card, int from, int to, std::string_view field) {
    const std::string text = trimmed(columns(card, from, to));
    if (column(card, from) == ' ') {
        fail(card, from, to, field,
             "THE NAME MUST BEGIN IN COLUMN " + std::to_string(from) + " (LEFT-JUSTIFIED)");
    }
    const auto dot = text.find('.');
    if (dot == std::string::npos) {
        fail(card, from, to, field,
             text + " IS NOT A UPIC NAME: A UPIC IS A.B, OR .B WHEN IT BELONGS TO NO SPIC");
    }
    PicRef pic{.a = text.substr(0, dot), .b = text.substr(dot + 1), .is_upic = true};
    if (!pic.a.empty()) {
        check_name(card, from, to, field, pic.a);
    }
    check_name(card, from, to, field, pic.b);
    return pic;
}

bool parse_decimal(std::string_view text, Decimal& out) {
    std::size_t k = 0;
    if (k < text.size() && (text[k] == '+' || text[k] == '-')) {
        ++k;
    }
    int digits = 0;
    int points = 0;
    for (std::size_t j = k; j < text.size(); ++j) {
        if (is_digit(text[j])) {
            ++digits;
        } else if (text[j] == '.') {
            ++points;
        } else {
            return false;
        }
    }
    if (digits == 0 || points > 1) {
        return false;
    }
    // from_chars reads the decimal text to the nearest double; it takes no leading '+'.
    const std::string_view body = text[0] == '+' ? text.substr(1) : text;
    double value = 0.0;
    const auto result = std::from_chars(body.data(), body.data() + body.size(), value);
    if (result.ec != std::errc{} || result.ptr != body.data() + body.size()) {
        return false;
    }
    out.text = std::string(text);
    out.value = value;
    return true;
}

std::optional<Decimal> decimal_field(const Card& card, int from, int to, std::string_view field) {
    const std::string text = number_text(card, from, to, field);
    if (text.empty()) {
        return std::nullopt;
    }
    Decimal value;
    if (!parse_decimal(text, value)) {
        fail(card, from, to, field,
             "'" + text + "' IS NOT A NUMBER: A SIGN, DIGITS AND ONE DECIMAL POINT ONLY");
    }
    return value;
}

Decimal decimal_or(const Card& card, int from, int to, std::string_view field,
                   const Decimal& blank_value) {
    return decimal_field(card, from, to, field).value_or(blank_value);
}

std::optional<int> integer_field(const Card& card, int from, int to, std::string_view field) {
    const std::string text = number_text(card, from, to, field);
    if (text.empty()) {
        return std::nullopt;
    }
    const std::size_t k = text[0] == '+' || text[0] == '-' ? 1 : 0;
    const bool digits = k < text.size() && text.size() - k <= 9 &&
                        std::all_of(text.begin() + static_cast<std::ptrdiff_t>(k), text.end(),
                                    [](char c) { return is_digit(c); });
    if (!digits) {
        fail(card, from, to, field, "'" + text + "' IS NOT AN INTEGER");
    }
    return std::stoi(text);
}

constexpr std::array<std::string_view, keyword_count> keywords{
    "UPIC", "SPIC", "ANGT", "SEQ",   "ACT",  "CAMERA", "TCC",
    "ACC",  "RCC",  "SCC",  "SCENE", "FILM", "END"};

bool is_keyword(std::string_view word) {
    return std::find(keywords.begin(), keywords.end(), word) != keywords.end();
}

std::size_t keywords_compared(std::string_view word) {
    const auto at = std::find(keywords.begin(), keywords.end(), word);
    return at == keywords.end() ? keyword_count
                                : static_cast<std::size_t>(at - keywords.begin()) + 1;
}

std::string statement_word(const Card& card) {
    if (column(card, 9) != ' ' || !is_letter(column(card, 1))) {
        return {};
    }
    std::string word;
    int c = 1;
    while (c <= 8 && is_letter(column(card, c))) {
        word += column(card, c);
        ++c;
    }
    return blank(card, c, 8) ? word : std::string{};
}

const Operand* Statement::find(std::string_view key) const {
    for (const Operand& op : operands) {
        if (op.key == key) {
            return &op;
        }
    }
    return nullptr;
}

void Statement::allow_only(std::initializer_list<std::string_view> keys,
                           std::string_view what) const {
    for (const Operand& op : operands) {
        if (std::find(keys.begin(), keys.end(), op.key) == keys.end()) {
            fail(*op.card, op.from, op.to, op.key,
                 std::string(what) + " TAKES NO " + op.key + "= OPERAND");
        }
    }
}

const Operand& Statement::required(std::string_view key, std::string_view what) const {
    const Operand* op = find(key);
    if (op == nullptr) {
        fail_statement(std::string(what) + " NEEDS " + std::string(key) + "=");
    }
    return *op;
}

void Statement::fail_statement(std::string_view what) const {
    fail(*card, operand_column, last_operand_column, "OPERANDS", what);
}

namespace {

// The operand field of the statement at cards[i] and its continuation cards, one string, with
// the card and column of each character; i is left at the card after the statement.
std::string operand_text(std::span<const Card> cards, std::size_t& i, std::vector<Position>& pos) {
    std::string text;
    const Card* card = &cards[i];
    if (column(*card, operand_column) == ' ' &&
        !blank(*card, operand_column + 1, last_operand_column)) {
        fail(*card, operand_column, last_operand_column, "OPERANDS",
             "THE OPERANDS BEGIN IN COLUMN 10");
    }
    int first = operand_column;
    for (;;) {
        // The operand field runs to the first blank; what follows it is a comment (GC28-6586).
        for (int c = first; c <= last_operand_column && column(*card, c) != ' '; ++c) {
            text += column(*card, c);
            pos.push_back({card, c});
        }
        if (column(*card, continuation_column) == ' ') {
            break;
        }
        if (text.empty() || text.back() != ',') {
            fail(*card, first, last_operand_column, "OPERANDS",
                 "A CONTINUED STATEMENT MUST BREAK AFTER A COMMA");
        }
        ++i;
        if (i >= cards.size()) {
            fail(*card, continuation_column, continuation_column, "CONTINUATION",
                 "THE DECK ENDS IN A CONTINUED STATEMENT");
        }
        card = &cards[i];
        if (!blank(*card, 1, continued_column - 1)) {
            fail(*card, 1, continued_column - 1, "CONTINUATION",
                 "A CONTINUATION CARD IS BLANK IN COLUMNS 1-15");
        }
        if (column(*card, continued_column) == ' ') {
            fail(*card, continued_column, continued_column, "CONTINUATION",
                 "THE CONTINUED OPERANDS BEGIN IN COLUMN 16");
        }
        first = continued_column;
    }
    ++i;
    return text;
}

// The values after KEY=: one, or a list (V1,V2,...); k is left after them.
void operand_values(const std::string& text, const std::vector<Position>& pos, std::size_t begin,
                    std::size_t& k, Operand& op) {
    if (k < text.size() && text[k] == '(') {
        op.list = true;
        ++k;
        for (;;) {
            const std::size_t vb = k;
            while (k < text.size() && text[k] != ',' && text[k] != ')') {
                ++k;
            }
            Value v{.text = text.substr(vb, k - vb)};
            locate(pos, vb, k, v.card, v.from, v.to);
            op.values.push_back(v);
            if (k >= text.size()) {
                locate(pos, begin, k, op.card, op.from, op.to);
                fail(*op.card, op.from, op.to, op.key, "THE LIST HAS NO CLOSING )");
            }
            if (text[k++] == ')') {
                return;
            }
        }
    }
    const std::size_t vb = k;
    while (k < text.size() && text[k] != ',') {
        ++k;
    }
    Value v{.text = text.substr(vb, k - vb)};
    locate(pos, vb, k, v.card, v.from, v.to);
    op.values.push_back(v);
}

// One KEY=VALUE or KEY=(V1,V2,...) from text[k]; k is left at the comma after it, if any.
Operand read_operand(const std::string& text, const std::vector<Position>& pos, std::size_t& k) {
    const std::size_t begin = k;
    Operand op;
    while (k < text.size() && text[k] != '=' && text[k] != ',') {
        op.key += text[k++];
    }
    const bool has_equals = k < text.size() && text[k] == '=';
    std::size_t end = k;
    if (has_equals) {
        ++k; // '='
        operand_values(text, pos, begin, k, op);
        end = k;
    }
    locate(pos, begin, end, op.card, op.from, op.to);
    if (op.key.empty()) {
        fail(*op.card, op.from, op.to, "OPERANDS", "AN OPERAND IS MISSING (TWO COMMAS?)");
    }
    if (!has_equals) {
        fail(*op.card, op.from, op.to, "OPERANDS",
             "OPERAND " + op.key + " IS NOT OF THE FORM KEY=VALUE");
    }
    for (const Value& v : op.values) {
        if (v.text.empty()) {
            fail(*op.card, op.from, op.to, op.key, op.key + "= HAS AN EMPTY VALUE");
        }
    }
    if (k < text.size() && text[k] != ',') {
        fail(*op.card, op.from, op.to, op.key,
             "AFTER " + op.key + "=(...) A COMMA OR THE END OF THE OPERANDS MUST FOLLOW");
    }
    return op;
}

} // namespace

Statement read_statement(std::span<const Card> cards, std::size_t& i) {
    Statement st;
    st.card = &cards[i];
    st.keyword = statement_word(cards[i]);
    std::vector<Position> pos;
    const std::string text = operand_text(cards, i, pos);
    // KEY=VALUE or KEY=(V1,V2,...), separated by commas.
    std::size_t k = 0;
    while (k < text.size()) {
        Operand op = read_operand(text, pos, k);
        if (st.find(op.key) != nullptr) {
            fail(*op.card, op.from, op.to, op.key, "OPERAND " + op.key + "= IS GIVEN TWICE");
        }
        st.operands.push_back(op);
        if (k < text.size()) {
            ++k; // ','
            if (k == text.size()) {
                locate(pos, k - 1, k, op.card, op.from, op.to);
                fail(*op.card, op.from, op.to, "OPERANDS", "THE OPERANDS END WITH A COMMA");
            }
        }
    }
    return st;
}

const Value& single(const Operand& op) {
    if (op.list || op.values.size() != 1) {
        fail(*op.card, op.from, op.to, op.key, op.key + "= TAKES ONE VALUE, NOT A LIST");
    }
    return op.values.front();
}

std::string name_value(const Value& value, std::string_view field) {
    check_name(*value.card, value.from, value.to, field, value.text);
    return value.text;
}

std::string name_value(const Operand& op) {
    return name_value(single(op), op.key);
}

int int_value(const Operand& op, int low, int high) {
    const Value& v = single(op);
    const std::size_t k = v.text[0] == '+' || v.text[0] == '-' ? 1 : 0;
    const bool digits = k < v.text.size() && v.text.size() - k <= 9 &&
                        std::all_of(v.text.begin() + static_cast<std::ptrdiff_t>(k), v.text.end(),
                                    [](char c) { return is_digit(c); });
    if (!digits) {
        fail(*v.card, v.from, v.to, op.key, op.key + "=" + v.text + " IS NOT AN INTEGER");
    }
    const int n = std::stoi(v.text);
    if (n < low || n > high) {
        fail(*v.card, v.from, v.to, op.key,
             op.key + "=" + v.text + " IS OUT OF RANGE " + std::to_string(low) + " TO " +
                 std::to_string(high));
    }
    return n;
}

PicRef pic_value(const Operand& op) {
    const Value& v = single(op);
    const auto dot = v.text.find('.');
    if (dot == std::string::npos) {
        return PicRef{.a = name_value(v, op.key), .b = {}, .is_upic = false};
    }
    PicRef pic{.a = v.text.substr(0, dot), .b = v.text.substr(dot + 1), .is_upic = true};
    if (!pic.a.empty()) {
        check_name(*v.card, v.from, v.to, op.key, pic.a);
    }
    check_name(*v.card, v.from, v.to, op.key, pic.b);
    return pic;
}

std::string pic_text(const PicRef& pic) {
    return pic.is_upic ? pic.a + "." + pic.b : pic.a;
}

} // namespace anim::batch::detail
