// The card level of the R-I6 batch deck (docs/batch-input.md): columns, FORTRAN IV F and I input
// fields (GC28-6515, "FORMAT statement": F and I conversion on input), six-character names
// (docs/layouts.md section 1) and OS/360 utility control statements (GC28-6586, "Utility Control
// Statements": operation and operand fields, continuation in column 72, resumed in column 16).
// Internal to animsys/batch: deck.cpp and deck_items.cpp build the items from these pieces.
#pragma once

#include "animsys/batch/deck.h"

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace anim::batch::detail {

// Columns 1-72 carry data; 73-80 are the ident (GC28-6586: "columns 73 through 80 ... may be
// used for identification").
inline constexpr int last_data_column = 72;
inline constexpr int continuation_column = 72;
inline constexpr int operand_column = 10;      // operands of a control statement
inline constexpr int continued_column = 16;    // operands of a continuation card
inline constexpr int last_operand_column = 71; // column 72 is the continuation mark

// emu::InputError "card N, columns a-b (FIELD): WHAT", with the card's ident when it has one.
[[noreturn]] void fail(const Card& card, int from, int to, std::string_view field,
                       std::string_view what);

char column(const Card& card, int c); // 1 first; blank past the card's text
std::string columns(const Card& card, int from, int to);
bool blank(const Card& card, int from, int to);
bool is_comment(const Card& card); // `*` in column 1
// Everything in columns from..to that is punched must be blank (a stray or shifted field).
void expect_blank(const Card& card, int from, int to);

// The thesis's names (layouts.md section 1): 1-6 characters, A-Z first, then A-Z or 0-9. The
// text is checked as given; the messages are those of anim::c6_name.
void check_name(const Card& card, int from, int to, std::string_view field, std::string_view name);
// A name field of columns from..from+5, left-justified. A name that runs on into the column
// after the field is read to its end and refused as longer than six characters. Empty = blank.
std::string name_field(const Card& card, int from, std::string_view field);
// A UPIC field (camera masks): A.B or .B, in columns from..to.
PicRef upic_field(const Card& card, int from, int to, std::string_view field);
// F input: blanks around the number are ignored; then an optional sign, digits and at most one
// decimal point (at least one digit). Nothing else: no embedded blank, no exponent. An empty
// (blank) field gives nullopt.
std::optional<Decimal> decimal_field(const Card& card, int from, int to, std::string_view field);
Decimal decimal_or(const Card& card, int from, int to, std::string_view field,
                   const Decimal& blank_value);
// I input: an optional sign and digits, right- or left-justified; nullopt when blank.
std::optional<int> integer_field(const Card& card, int from, int to, std::string_view field);
// Parses number text (already trimmed) under the F rules; false when it is not a number.
bool parse_decimal(std::string_view text, Decimal& out);

// The control statement keywords, columns 1-8 (docs/batch-input.md "Control statements").
bool is_keyword(std::string_view word);
// The keywords of a deck in the order the scan compares them.
inline constexpr std::size_t keyword_count = 13;
// The number of keywords a search of that table compares before it finds `word` (all of them
// when it is none).
std::size_t keywords_compared(std::string_view word);
// The word in columns 1-8 when the card has the shape of a control statement (a word of letters
// left-justified in columns 1-8, column 9 blank); empty otherwise. The word may be unknown.
std::string statement_word(const Card& card);

struct Value {
    std::string text;
    const Card* card = nullptr;
    int from = 0, to = 0; // columns on that card
};
struct Operand {
    std::string key;
    std::vector<Value> values; // one unless `list`
    bool list = false;         // written (A,B,...)
    const Card* card = nullptr;
    int from = 0, to = 0; // columns of KEY=VALUE on its first card
};
struct Statement {
    std::string keyword;
    const Card* card = nullptr; // the control card
    std::vector<Operand> operands;

    const Operand* find(std::string_view key) const;
    // Refuses an operand whose key is not in `keys`: "WHAT TAKES NO KEY= OPERAND".
    void allow_only(std::initializer_list<std::string_view> keys, std::string_view what) const;
    // The operand, or "WHAT NEEDS KEY=" naming the statement's operand field.
    const Operand& required(std::string_view key, std::string_view what) const;
    [[noreturn]] void fail_statement(std::string_view what) const;
};

// Reads the control statement at cards[i] and its continuation cards; i is left at the card
// after the statement.
Statement read_statement(std::span<const Card> cards, std::size_t& i);

// Operand values.
const Value& single(const Operand& op); // refuses a list
std::string name_value(const Operand& op);
std::string name_value(const Value& value, std::string_view field);
int int_value(const Operand& op, int low, int high);
// A picture (layouts.md section 5 "PIC"): A.B or .B is a UPIC, a bare name a SPIC or frame set.
PicRef pic_value(const Operand& op);
std::string pic_text(const PicRef& pic);

} // namespace anim::batch::detail
