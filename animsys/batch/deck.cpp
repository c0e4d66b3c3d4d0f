// The R-I6 batch deck as a whole (docs/batch-input.md): the cards in order, each control
// statement with the data cards that follow it, the END statement, and the checks across items
// of one deck (a name used twice, a SPIC hinge row that is not a hinge of a UPIC in the deck).
// The statement conventions are OS/360's utility control statements (GC28-6586); the data cards
// FORTRAN IV fixed fields (GC28-6515).
#include "animsys/batch/deck.h"

#include "animsys/batch/deck_cards.h"
#include "animsys/batch/deck_items.h"
#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>

namespace anim::batch {

using namespace detail;

namespace {

constexpr std::size_t card_columns = 80;

// A card that has the shape of a control statement but an unknown keyword: a word in columns
// 1-8, column 9 blank and an operand (an '=') in columns 10-71.
bool looks_like_statement(const Card& card) {
    return !statement_word(card).empty() &&
           columns(card, operand_column, last_operand_column).find('=') != std::string::npos;
}

// One name space of layouts.md section 1 within the deck: name -> the card that defined it.
class NameSpace {
public:
    explicit NameSpace(std::string what) : m_what(std::move(what)) {}
    void add(const std::string& name, const Statement& st, std::string_view key) {
        const auto [it, fresh] = m_names.emplace(name, st.card->number);
        if (!fresh) {
            const Operand* op = st.find(key);
            fail(*op->card, op->from, op->to, key,
                 m_what + " " + name + " IS ALREADY IN THIS DECK (card " +
                     std::to_string(it->second) + ")");
        }
    }

private:
    std::string m_what;
    std::map<std::string, int> m_names;
};

// The one check across items: a SPIC node's hinge row must be a hinge of the father's UPIC when
// that UPIC is in the same deck (rows 2..HU+1, layouts.md section 2). UPICs from the library
// are checked when the caller stores the SPIC.
void check_hinge_rows(const Deck& deck, std::span<const Card> cards) {
    std::map<std::string, const UpicItem*> upics;
    for (const UpicItem& u : deck.upics) {
        upics[u.a + "." + u.b] = &u;
    }
    const auto node_of = [](const SpicItem& spic, const std::string& b) -> const SpicNode* {
        for (const SpicNode& n : spic.nodes) {
            if (n.b == b) {
                return &n;
            }
        }
        return nullptr;
    };
    for (const SpicItem& spic : deck.spics) {
        for (const SpicNode& node : spic.nodes) {
            // The nearest ancestor that is not a label holds the hinge (parse_spic made sure
            // that one exists when the node has a hinge row).
            const SpicNode* holder = node.hinge == 0 ? nullptr : node_of(spic, node.father);
            while (holder != nullptr && holder->is_label) {
                holder = node_of(spic, holder->father);
            }
            if (holder == nullptr) {
                continue;
            }
            const std::string a = holder->a.empty() ? spic.name : holder->a;
            const auto it = upics.find(a + "." + holder->b);
            if (it == upics.end()) {
                continue;
            }
            const int hinges = std::max(1, static_cast<int>(it->second->hinges.size()));
            const int last_hinge_row = 1 + hinges;
            if (node.hinge > last_hinge_row) {
                const auto card = std::find_if(cards.begin(), cards.end(), [&](const Card& c) {
                    return c.number == node.card;
                });
                fail(*card, 22, 24, "HINGE",
                     "ROW " + std::to_string(node.hinge) + " IS NOT A HINGE OF UPIC " + a + "." +
                         holder->b + " (card " + std::to_string(it->second->card) +
                         "), WHOSE HINGES ARE ROWS 2-" + std::to_string(last_hinge_row));
            }
        }
    }
}

} // namespace

const char* sequence_code_mnemonic(SequenceCode code) {
    return sequence_mnemonic(code).data(); // the table's literals, each NUL-terminated
}

std::vector<Card> cards_from_text(std::string_view text) {
    std::vector<Card> cards;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        const std::size_t next = end == std::string_view::npos ? text.size() : end + 1;
        if (end == std::string_view::npos) {
            end = text.size();
        }
        std::string line(text.substr(start, end - start));
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        const int number = static_cast<int>(cards.size()) + 1;
        if (line.size() > card_columns) {
            throw emu::InputError("card " + std::to_string(number) + ", columns 81-" +
                                  std::to_string(line.size()) + ": A CARD HAS 80 COLUMNS");
        }
        line.resize(card_columns, ' ');
        cards.push_back({.number = number, .text = std::move(line)});
        start = next;
    }
    return cards;
}

Card card_from_image(int number, std::span<const std::uint8_t, 80> ebcdic) {
    return Card{.number = number, .text = emu::ebcdic_to_latin1(ebcdic)};
}

namespace {

// One name space a kind of item (a name once in the deck).
struct DeckNames {
    NameSpace upics{"UPIC"}, spics{"SPIC"}, angle_tables{"ANGLE TABLE"}, sequences{"SEQUENCE"},
        curves{"CONTROL CURVE"}, scenes{"SCENE"}, films{"FILM"}, activity_tables{"ACT FOR SCENE"},
        camera_tables{"CAMERA FOR SCENE"};
};

// The card that opens a statement: 80 columns, after no END, not blank, a known keyword.
void check_statement_card(const Card& card, bool ended) {
    if (ended) {
        fail(card, 1, last_data_column, "", "A CARD FOLLOWS THE END STATEMENT");
    }
    if (blank(card, 1, last_data_column)) {
        fail(card, 1, last_data_column, "", "A BLANK CARD (A ZERO IS PUNCHED AS 0)");
    }
    const std::string word = statement_word(card);
    if (!is_keyword(word)) {
        fail(card, 1, 8, "KEYWORD",
             word.empty() ? "A CONTROL STATEMENT IS EXPECTED: A KEYWORD IN COLUMNS 1-8"
                          : "UNKNOWN KEYWORD " + word);
    }
}

// The data cards: every card up to the next control statement (comments skipped).
std::vector<const Card*> data_cards(std::span<const Card> cards, std::size_t& i,
                                    const Statement& st) {
    std::vector<const Card*> data;
    while (i < cards.size() && !is_keyword(statement_word(cards[i]))) {
        const Card& d = cards[i++];
        if (is_comment(d)) {
            continue;
        }
        if (d.text.size() > card_columns) {
            fail(d, 81, static_cast<int>(d.text.size()), "", "A CARD HAS 80 COLUMNS");
        }
        if (blank(d, 1, last_data_column)) {
            fail(d, 1, last_data_column, "", "A BLANK CARD (A ZERO IS PUNCHED AS 0)");
        }
        if (looks_like_statement(d)) {
            fail(d, 1, 8, "KEYWORD", "UNKNOWN KEYWORD " + statement_word(d));
        }
        data.push_back(&d);
    }
    const bool takes_data =
        st.keyword != "SEQ" && st.keyword != "SCENE" && st.keyword != "FILM" && st.keyword != "END";
    if (!takes_data && !data.empty()) {
        // A card that looked like a statement was refused above as an unknown keyword.
        fail(*data.front(), 1, 8, "KEYWORD", st.keyword + " TAKES NO DATA CARDS");
    }
    return data;
}

// The item of one statement (not END) into the deck, its name checked.
template <typename Item>
void add_item(Deck& deck, std::vector<Item>& items, ItemKind kind, NameSpace& names,
              const std::string& name, const Statement& st, const char* field, Item item) {
    names.add(name, st, field);
    deck.order.push_back({.kind = kind, .index = items.size()});
    items.push_back(std::move(item));
}

void add_statement(Deck& deck, DeckNames& n, const Statement& st, DataCards data) {
    const std::string& k = st.keyword;
    if (k == "UPIC") {
        UpicItem item = parse_upic(st, data);
        const std::string name = item.a + "." + item.b;
        add_item(deck, deck.upics, ItemKind::upic, n.upics, name, st, "NAME", std::move(item));
    } else if (k == "SPIC") {
        SpicItem item = parse_spic(st, data);
        const std::string name = item.name;
        add_item(deck, deck.spics, ItemKind::spic, n.spics, name, st, "NAME", std::move(item));
    } else if (k == "ANGT") {
        AngleTableItem item = parse_angle_table(st, data);
        const std::string name = item.name;
        add_item(deck, deck.angle_tables, ItemKind::angle_table, n.angle_tables, name, st, "NAME",
                 std::move(item));
    } else if (k == "SEQ") {
        SequenceItem item = parse_sequence(st);
        const std::string name = item.name;
        add_item(deck, deck.sequences, ItemKind::sequence, n.sequences, name, st, "NAME",
                 std::move(item));
    } else if (k == "ACT") {
        ActivityTableItem item = parse_activity_table(st, data);
        const std::string name = item.scene;
        add_item(deck, deck.activity_tables, ItemKind::activity_table, n.activity_tables, name, st,
                 "SCENE", std::move(item));
    } else if (k == "CAMERA") {
        CameraTableItem item = parse_camera_table(st, data);
        const std::string name = item.scene;
        add_item(deck, deck.camera_tables, ItemKind::camera_table, n.camera_tables, name, st,
                 "SCENE", std::move(item));
    } else if (k == "TCC" || k == "ACC" || k == "RCC" || k == "SCC") {
        const CurveKind kind = k == "TCC"   ? CurveKind::tcc
                               : k == "ACC" ? CurveKind::acc
                               : k == "RCC" ? CurveKind::rcc
                                            : CurveKind::scc;
        CurveItem item = parse_curve(st, kind, data);
        const std::string name = item.name;
        add_item(deck, deck.curves, ItemKind::curve, n.curves, name, st, "NAME", std::move(item));
    } else if (k == "SCENE") {
        SceneItem item = parse_scene(st);
        const std::string name = item.name;
        add_item(deck, deck.scenes, ItemKind::scene, n.scenes, name, st, "NAME", std::move(item));
    } else if (k == "FILM") {
        FilmItem item = parse_film(st);
        const std::string name = item.name;
        add_item(deck, deck.films, ItemKind::film, n.films, name, st, "NAME", std::move(item));
    }
}

} // namespace

Deck parse_deck(std::span<const Card> cards) {
    Deck deck;
    DeckNames names;
    bool ended = false;
    std::size_t i = 0;
    while (i < cards.size()) {
        const Card& card = cards[i];
        if (card.text.size() > card_columns) {
            fail(card, 81, static_cast<int>(card.text.size()), "", "A CARD HAS 80 COLUMNS");
        }
        if (is_comment(card)) {
            ++i;
            continue;
        }
        check_statement_card(card, ended);
        const Statement st = read_statement(cards, i);
        const std::vector<const Card*> data = data_cards(cards, i, st);
        if (st.keyword == "END") {
            st.allow_only({}, "END");
            ended = true;
            deck.cards = card.number;
        } else {
            add_statement(deck, names, st, data);
        }
    }
    if (!ended) {
        if (cards.empty()) {
            throw emu::InputError("THE DECK HAS NO CARDS: THE END STATEMENT IS MISSING");
        }
        fail(cards.back(), 1, 8, "END", "THE DECK ENDS WITHOUT AN END STATEMENT");
    }
    check_hinge_rows(deck, cards);
    return deck;
}

} // namespace anim::batch
