// The item level of the R-I6 batch deck: one parser an item kind of docs/layouts.md (UPIC
// section 2, SPIC 3, angle table 4, sequence 5, activity and camera tables 7-8, control curves 9,
// scenes and films 10), each reading the FORTRAN fixed fields of docs/batch-input.md. Every
// check that needs no library is made here, before the caller stores anything.
#include "animsys/batch/deck_items.h"

#include "animsys/batch/deck_sequences.h"

#include <algorithm>
#include <array>
#include <set>
#include <string>

namespace anim::batch::detail {
namespace {

bool is_reserved_row(std::string_view name) {
    return name == "XAXIS" || name == "YAXIS" || name == "ROTATE" || name == "SCALE";
}

// The estimate operand (POINTS=, ROWS= ...): at least what the deck itself supplies.
int estimate(const Statement& st, std::string_view key, int low, int given, std::string_view what) {
    const Operand* op = st.find(key);
    if (op == nullptr) {
        return std::max(low, given);
    }
    const int n = int_value(*op, low, max_halfword);
    if (n < given) {
        fail(*op->card, op->from, op->to, op->key,
             std::string(key) + "=" + std::to_string(n) + " IS LESS THAN THE " +
                 std::to_string(given) + " " + std::string(what) + " THE DECK GIVES");
    }
    return n;
}

// A scale factor: a blank field is no change (1); zero or less is refused.
Decimal scale_field(const Card& card, int from, int to, std::string_view field) {
    const Decimal s = decimal_or(card, from, to, field, Decimal{"1", 1.0});
    if (s.value <= 0.0) {
        fail(card, from, to, field, "SCALE " + s.text + " MUST BE GREATER THAN 0");
    }
    return s;
}

// E0 or Ef in columns 31-70: Dx, Dy, Dtheta, S, F10 each (layouts.md section 7, columns 5-12).
Envelope envelope_fields(const Card& card, std::string_view which) {
    const std::string w(which);
    return Envelope{.dx = decimal_or(card, 31, 40, "DX" + w, Decimal{}),
                    .dy = decimal_or(card, 41, 50, "DY" + w, Decimal{}),
                    .dtheta = decimal_or(card, 51, 60, "DTHETA" + w, Decimal{}),
                    .scale = scale_field(card, 61, 70, "S" + w)};
}

// The frame range of an activity or camera main card: F0 I5 19-23, FF I5 25-29.
void frame_fields(const Card& card, int& f0, int& ff) {
    const auto first = integer_field(card, 19, 23, "F0");
    const auto last = integer_field(card, 25, 29, "FF");
    if (!first) {
        fail(card, 19, 23, "F0", "THE ENTRY FRAME F0 IS MISSING");
    }
    if (!last) {
        fail(card, 25, 29, "FF", "THE EXIT FRAME FF IS MISSING");
    }
    if (*first < 1 || *first > max_halfword) {
        fail(card, 19, 23, "F0", "F0 " + std::to_string(*first) + " IS NOT A FRAME (1-32767)");
    }
    if (*last < *first || *last > max_halfword) {
        fail(card, 19, 29, "F0-FF",
             "F0 " + std::to_string(*first) + " IS AFTER FF " + std::to_string(*last));
    }
    f0 = *first;
    ff = *last;
}

// The continuation (CC) card of docs/batch-input.md: layouts.md section 7's continuation row.
ContinuationData continuation_card(const Card& card, bool camera) {
    ContinuationData cc{.tcc = name_field(card, 11, "TCC"),
                        .rcc = name_field(card, 18, "RCC"),
                        .scc = name_field(card, 25, "SCC"),
                        .acc = name_field(card, 32, "ACC"),
                        .td_x = decimal_field(card, 39, 48, "TDX"),
                        .td_y = decimal_field(card, 49, 58, "TDY"),
                        .mask = std::nullopt,
                        .card = card.number};
    for (int c : {10, 17, 24, 31, 38, 59}) { // after the name fields: a long name is named
        expect_blank(card, c, c);
    }
    if (camera) {
        if (!blank(card, 60, 72)) {
            cc.mask = upic_field(card, 60, 72, "MASK");
        }
    } else if (!blank(card, 60, 72)) {
        fail(card, 60, 72, "MASK", "A MASK BELONGS TO A CAMERA INSTRUCTION, NOT AN ACTIVITY");
    }
    if (cc.td_x.has_value() != cc.td_y.has_value()) {
        fail(card, 39, 58, "TDX-TDY", "A TIE-DOWN POINT NEEDS BOTH X AND Y");
    }
    if (cc.td_x && cc.tcc.empty()) {
        fail(card, 39, 58, "TDX-TDY", "A TIE-DOWN POINT NEEDS A TCC");
    }
    if (cc.tcc.empty() && cc.rcc.empty() && cc.scc.empty() && cc.acc.empty() && !cc.mask) {
        fail(card, 8, 9, "CC", "THE CC CARD NAMES NO CONTROL CURVE AND NO MASK");
    }
    return cc;
}

// The EF and CC cards that follow a main card (activity or camera row).
template <typename Row> void follow_up_card(const Card& card, Row* row, bool camera) {
    const std::string tag = columns(card, 8, 9);
    if (!blank(card, 1, 7) || (tag != "EF" && tag != "CC")) {
        fail(card, 1, 9, "", "A TABLE CARD HAS A NAME IN COLUMNS 1-6, OR EF OR CC IN COLUMNS 8-9");
    }
    if (row == nullptr) {
        fail(card, 8, 9, tag, "THE " + tag + " CARD MUST FOLLOW ITS MAIN CARD");
    }
    if (tag == "EF") {
        if (row->ef || row->continuation) {
            fail(card, 8, 9, "EF", "ONE EF CARD, BEFORE THE CC CARD, FOR EACH ROW");
        }
        expect_blank(card, 10, 30);
        expect_blank(card, 71, 72);
        row->ef = envelope_fields(card, "F");
    } else {
        if (row->continuation) {
            fail(card, 8, 9, "CC", "ONE CC CARD FOR EACH ROW");
        }
        row->continuation = continuation_card(card, camera);
    }
}

// The columns every main card shares: F0, FF, E0, and the blanks between them.
template <typename Row> void main_card_common(const Card& card, Row& row) {
    for (int c : {7, 11, 18, 24, 30}) {
        expect_blank(card, c, c);
    }
    expect_blank(card, 71, 72);
    frame_fields(card, row.f0, row.ff);
    row.e0 = envelope_fields(card, "0");
    row.card = card.number;
}

} // namespace

UpicItem parse_upic(const Statement& st, DataCards data) {
    st.allow_only({"NAME", "POINTS", "HINGES"}, "UPIC");
    const Operand& name_op = st.required("NAME", "UPIC");
    const PicRef name = pic_value(name_op);
    if (!name.is_upic) {
        fail(*name_op.card, name_op.from, name_op.to, "NAME",
             "A UPIC IS NAMED A.B, OR .B WHEN IT BELONGS TO NO SPIC");
    }
    UpicItem item{.a = name.a, .b = name.b, .card = st.card->number};
    for (const Card* card : data) {
        expect_blank(*card, 27, last_data_column);
        const char kind = column(*card, 26);
        const Decimal x = decimal_or(*card, 1, 10, "X", Decimal{});
        const Decimal y = decimal_or(*card, 11, 20, "Y", Decimal{});
        const int i = integer_field(*card, 21, 25, "I").value_or(0);
        if (kind == 'H') {
            if (i != 0 && i != 1) {
                fail(*card, 21, 25, "I",
                     "A HINGE IS SHOWN (1) OR NOT (0), NOT " + std::to_string(i));
            }
            item.hinges.push_back({.x = x, .y = y, .visible = i == 1, .card = card->number});
        } else if (kind == ' ') {
            if (i < 0 || i > max_halfword) {
                fail(*card, 21, 25, "I",
                     "INTENSITY " + std::to_string(i) + " IS NOT 0 (OFF), 1 (ON) OR 2-32767");
            }
            item.points.push_back({.x = x, .y = y, .intensity = i, .card = card->number});
        } else {
            fail(*card, 26, 26, "KIND",
                 std::string("'") + kind + "' IS NEITHER BLANK (A POINT) NOR H (A HINGE)");
        }
    }
    item.points_estimate =
        estimate(st, "POINTS", 0, static_cast<int>(item.points.size()), "POINTS");
    item.hinges_estimate =
        estimate(st, "HINGES", 1, static_cast<int>(item.hinges.size()), "HINGES");
    if (1 + item.hinges_estimate + item.points_estimate > max_halfword) {
        st.fail_statement("THE UPIC WOULD HAVE MORE THAN 32767 ROWS");
    }
    return item;
}

namespace {

// A node card's fields: NODE, A, FATHER, the label mark; the name checked against the SPIC's.
SpicNode spic_node_card(const Card& card, const SpicItem& item) {
    SpicNode node{.b = name_field(card, 1, "NODE"),
                  .a = name_field(card, 8, "A"),
                  .father = name_field(card, 15, "FATHER"),
                  .hinge = 0,
                  .is_label = false,
                  .card = card.number};
    for (int c : {7, 14, 21, 25}) {
        expect_blank(card, c, c);
    }
    expect_blank(card, 27, last_data_column);
    const char label = column(card, 26);
    if (label != ' ' && label != 'L') {
        fail(card, 26, 26, "LABEL",
             std::string("'") + label + "' IS NEITHER BLANK (A UPIC NODE) NOR L (A LABEL)");
    }
    node.is_label = label == 'L';
    if (node.b.empty()) {
        fail(card, 1, 6, "NODE", "THE NODE'S NAME IS MISSING");
    }
    if (is_reserved_row(node.b)) {
        fail(card, 1, 6, "NODE", node.b + " IS RESERVED FOR ANGLE TABLES AND CANNOT NAME A NODE");
    }
    for (const SpicNode& other : item.nodes) {
        if (other.b == node.b) {
            fail(card, 1, 6, "NODE",
                 "NODE " + node.b + " IS ALREADY IN SPIC " + item.name + " (card " +
                     std::to_string(other.card) + ")");
        }
    }
    if (node.a == item.name) {
        node.a.clear(); // the SPIC's own name, written out: the same as blank
    }
    return node;
}

// The father, and whether a UPIC ancestor exists to hold the hinge (layouts.md 3, HFN).
bool upic_ancestor(const Card& card, const SpicItem& item, const SpicNode& node) {
    if (item.nodes.empty()) {
        if (!node.father.empty()) {
            fail(card, 15, 20, "FATHER", "THE FIRST NODE IS THE PRINCIPAL NODE AND HAS NO FATHER");
        }
        return false;
    }
    if (node.father.empty()) {
        fail(card, 15, 20, "FATHER", "ONLY THE FIRST NODE, THE PRINCIPAL NODE, HAS NO FATHER");
    }
    std::string up = node.father;
    for (;;) {
        const auto it = std::find_if(item.nodes.begin(), item.nodes.end(),
                                     [&](const SpicNode& n) { return n.b == up; });
        if (it == item.nodes.end()) {
            fail(card, 15, 20, "FATHER",
                 "FATHER " + node.father + " NAMES NO EARLIER NODE OF SPIC " + item.name);
        }
        if (!it->is_label) {
            return true;
        }
        if (it->father.empty()) {
            return false;
        }
        up = it->father;
    }
}

// HINGE, columns 22-24: none for a label or a node with no UPIC above it, else 2 or more.
void spic_hinge(const Card& card, SpicNode& node, std::optional<int> hinge,
                bool has_upic_ancestor) {
    if (node.is_label) {
        if (!node.a.empty()) {
            fail(card, 8, 13, "A", "A LABEL NAMES NO UPIC: COLUMNS 8-13 ARE BLANK");
        }
        if (hinge) {
            fail(card, 22, 24, "HINGE", "A LABEL HAS NO HINGE");
        }
    } else if (has_upic_ancestor) {
        if (!hinge) {
            fail(card, 22, 24, "HINGE",
                 "NODE " + node.b + " NEEDS THE ROW OF ITS HINGE IN THE FATHER'S UPIC");
        }
        if (*hinge < 2 || *hinge > max_halfword) {
            fail(card, 22, 24, "HINGE",
                 "HINGE ROW " + std::to_string(*hinge) +
                     " IS NOT A HINGE ROW: ROW 2 IS THE PIVOT, ROW 1 THE HEADER");
        }
        node.hinge = *hinge;
    } else if (hinge) {
        fail(card, 22, 24, "HINGE", "NODE " + node.b + " HAS NO UPIC ABOVE IT AND SO NO HINGE ROW");
    }
}

} // namespace

SpicItem parse_spic(const Statement& st, DataCards data) {
    st.allow_only({"NAME", "ROWS"}, "SPIC");
    SpicItem item{.name = name_value(st.required("NAME", "SPIC")), .card = st.card->number};
    std::set<std::string> foreign;
    for (const Card* card : data) {
        SpicNode node = spic_node_card(*card, item);
        const auto hinge = integer_field(*card, 22, 24, "HINGE"); // read before FATHER is checked
        const bool above = upic_ancestor(*card, item, node);
        spic_hinge(*card, node, hinge, above);
        if (!node.is_label && !node.a.empty()) {
            foreign.insert(node.a);
        }
        item.nodes.push_back(node);
    }
    if (item.nodes.empty()) {
        st.fail_statement("SPIC " + item.name + " HAS NO NODE CARDS");
    }
    // Row 1, a row a node and a prefix row for each foreign A (layouts.md section 3).
    const int rows = 1 + static_cast<int>(item.nodes.size() + foreign.size());
    item.rows_estimate = estimate(st, "ROWS", 2, rows, "ROWS (HEADER, NODES, PREFIXES)");
    return item;
}

AngleTableItem parse_angle_table(const Statement& st, DataCards data) {
    st.allow_only({"NAME", "KEYS", "ROWS"}, "ANGT");
    AngleTableItem item{.name = name_value(st.required("NAME", "ANGT")),
                        .keys = int_value(st.required("KEYS", "ANGT"), 1, 999),
                        .card = st.card->number};
    int next_value = 0; // index of the next value of the current row, across continuations
    for (const Card* card : data) {
        AngleRow* row = item.rows.empty() ? nullptr : &item.rows.back();
        if (blank(*card, 1, 8)) {
            if (row == nullptr) {
                fail(*card, 1, 8, "NAME", "A CONTINUATION CARD BEFORE THE FIRST ROW");
            }
        } else {
            AngleRow fresh{.name = name_field(*card, 1, "NAME"), .card = card->number};
            if (fresh.name.empty()) {
                fail(*card, 1, 6, "NAME", "THE ROW'S NAME IS MISSING");
            }
            for (const AngleRow& other : item.rows) {
                if (other.name == fresh.name) {
                    fail(*card, 1, 6, "NAME",
                         "ROW " + fresh.name + " IS ALREADY IN ANGLE TABLE " + item.name +
                             " (card " + std::to_string(other.card) + ")");
                }
            }
            constexpr std::array<std::string_view, 4> reserved{"XAXIS", "YAXIS", "ROTATE", "SCALE"};
            for (std::size_t k = 0; k < reserved.size(); ++k) {
                if (fresh.name == reserved[k]) {
                    fresh.kind = static_cast<AngleRowKind>(k + 1);
                }
            }
            const char state = column(*card, 8);
            if (fresh.kind != AngleRowKind::segment && state != ' ') {
                fail(*card, 8, 8, "STATE",
                     fresh.name + " IS A RESERVED ROW AND HAS NO HINGE STATE");
            }
            if (state != ' ' && state != 'L' && state != 'F') {
                fail(*card, 8, 8, "STATE",
                     std::string("'") + state + "' IS NOT A HINGE STATE: L (LOCKED) OR F (FREE)");
            }
            fresh.free = state == 'F';
            const Decimal blank_value =
                fresh.kind == AngleRowKind::scale ? Decimal{"1", 1.0} : Decimal{};
            fresh.values.assign(static_cast<std::size_t>(item.keys), blank_value);
            item.rows.push_back(fresh);
            row = &item.rows.back();
            next_value = 0;
        }
        // Eight F8 fields, columns 9-72 (FORTRAN 8F8.0).
        for (int k = 0; k < 8; ++k, ++next_value) {
            const int from = 9 + 8 * k;
            const std::string field = "V" + std::to_string(next_value + 1);
            const auto v = decimal_field(*card, from, from + 7, field);
            if (!v) {
                continue;
            }
            if (next_value >= item.keys) {
                fail(*card, from, from + 7, field,
                     "ROW " + row->name + " HAS MORE VALUES THAN THE " + std::to_string(item.keys) +
                         " KEYS");
            }
            if (row->kind == AngleRowKind::scale && v->value <= 0.0) {
                fail(*card, from, from + 7, field, "SCALE " + v->text + " MUST BE GREATER THAN 0");
            }
            row->values[static_cast<std::size_t>(next_value)] = *v;
        }
    }
    if (item.rows.empty()) {
        st.fail_statement("ANGLE TABLE " + item.name + " HAS NO ROWS");
    }
    item.rows_estimate = estimate(st, "ROWS", 1, static_cast<int>(item.rows.size()), "ROWS");
    return item;
}

SequenceItem parse_sequence(const Statement& st) {
    const Operand& code_op = st.required("CODE", "SEQ");
    const std::string mnemonic = single(code_op).text;
    const auto code = sequence_code_of(mnemonic);
    if (!code) {
        fail(*code_op.card, code_op.from, code_op.to, "CODE",
             "CODE=" + mnemonic + " IS NOT A SEQUENCE CODE: " + sequence_mnemonics());
    }
    SequenceItem item{
        .name = name_value(st.required("NAME", "SEQ")), .code = *code, .card = st.card->number};
    SequenceCard card{.st = st, .item = item, .what = mnemonic};
    sequence_card(*code).parse(card);
    return item;
}

ActivityTableItem parse_activity_table(const Statement& st, DataCards data) {
    st.allow_only({"SCENE"}, "ACT");
    ActivityTableItem item{.scene = name_value(st.required("SCENE", "ACT")),
                           .card = st.card->number};
    for (const Card* card : data) {
        if (blank(*card, 1, 6)) {
            follow_up_card(*card, item.rows.empty() ? nullptr : &item.rows.back(), false);
            continue;
        }
        ActivityRow row{.name = name_field(*card, 1, "NAME")};
        for (const ActivityRow& other : item.rows) {
            if (other.name == row.name) {
                fail(*card, 1, 6, "NAME",
                     "ACTIVITY " + row.name + " IS ALREADY IN SCENE " + item.scene + " (card " +
                         std::to_string(other.card) + ")");
            }
        }
        const auto cel = integer_field(*card, 8, 10, "CEL");
        if (!cel || *cel < 1) {
            fail(*card, 8, 10, "CEL", "THE CEL LEVEL IS 1 (THE FOREGROUND) OR MORE");
        }
        row.cel = *cel;
        row.sequence = name_field(*card, 12, "SEQ");
        if (row.sequence.empty()) {
            fail(*card, 12, 17, "SEQ", "AN ACTIVITY NAMES ITS SEQUENCE");
        }
        main_card_common(*card, row);
        item.rows.push_back(row);
    }
    if (item.rows.empty()) {
        st.fail_statement("THE ACTIVITY TABLE OF SCENE " + item.scene + " HAS NO ROWS");
    }
    return item;
}

CameraTableItem parse_camera_table(const Statement& st, DataCards data) {
    st.allow_only({"SCENE"}, "CAMERA");
    CameraTableItem item{.scene = name_value(st.required("SCENE", "CAMERA")),
                         .card = st.card->number};
    for (const Card* card : data) {
        if (blank(*card, 1, 6)) {
            follow_up_card(*card, item.rows.empty() ? nullptr : &item.rows.back(), true);
            continue;
        }
        CameraRow row{.name = name_field(*card, 1, "NAME")};
        expect_blank(*card, 8, 10);
        row.tracked = name_field(*card, 12, "TRACK");
        main_card_common(*card, row);
        // R-K3: frame ranges never overlap.
        for (const CameraRow& other : item.rows) {
            if (row.f0 <= other.ff && other.f0 <= row.ff) {
                fail(*card, 19, 29, "F0-FF",
                     "FRAMES " + std::to_string(row.f0) + "-" + std::to_string(row.ff) +
                         " OVERLAP CAMERA INSTRUCTION " + other.name + " (card " +
                         std::to_string(other.card) + ", FRAMES " + std::to_string(other.f0) + "-" +
                         std::to_string(other.ff) + ")");
            }
        }
        item.rows.push_back(row);
    }
    if (item.rows.empty()) {
        st.fail_statement("THE CAMERA TABLE OF SCENE " + item.scene + " HAS NO ROWS");
    }
    return item;
}

CurveItem parse_curve(const Statement& st, CurveKind kind, DataCards data) {
    const bool points = kind == CurveKind::tcc || kind == CurveKind::acc;
    const std::string what = st.keyword;
    st.allow_only({"NAME", points ? "POINTS" : "VALUES"}, what);
    CurveItem item{
        .kind = kind, .name = name_value(st.required("NAME", what)), .card = st.card->number};
    for (const Card* card : data) {
        if (points) {
            // X F10 1-10, Y F10 11-20: the points as sketched (layouts.md 9 stores differences).
            expect_blank(*card, 21, last_data_column);
            item.points.push_back({.x = decimal_or(*card, 1, 10, "X", Decimal{}),
                                   .y = decimal_or(*card, 11, 20, "Y", Decimal{}),
                                   .card = card->number});
            continue;
        }
        // Eight F8 fields, columns 1-64 (FORTRAN 8F8.0); the values end at the last punched one.
        expect_blank(*card, 65, last_data_column);
        int last = 0;
        for (int k = 0; k < 8; ++k) {
            if (!blank(*card, 1 + 8 * k, 8 + 8 * k)) {
                last = k + 1;
            }
        }
        for (int k = 0; k < last; ++k) {
            const int from = 1 + 8 * k;
            const std::string field = "V" + std::to_string(item.values.size() + 1);
            const auto v = decimal_field(*card, from, from + 7, field);
            if (!v) {
                fail(*card, from, from + 7, field,
                     "A BLANK FIELD BEFORE THE LAST VALUE OF THE CARD: PUNCH EVERY VALUE");
            }
            if (kind == CurveKind::scc && v->value <= 0.0) {
                fail(*card, from, from + 7, field, "SCALE " + v->text + " MUST BE GREATER THAN 0");
            }
            item.values.push_back(*v);
        }
    }
    const int given = static_cast<int>(points ? item.points.size() : item.values.size());
    if (points && given < 2) {
        st.fail_statement(what + " " + item.name + " NEEDS 2 POINTS OR MORE");
    }
    if (!points && given < 1) {
        st.fail_statement(what + " " + item.name + " HAS NO VALUES");
    }
    item.estimate =
        estimate(st, points ? "POINTS" : "VALUES", 1, given, points ? "POINTS" : "VALUES");
    return item;
}

SceneItem parse_scene(const Statement& st) {
    st.allow_only({"NAME"}, "SCENE");
    return SceneItem{.name = name_value(st.required("NAME", "SCENE")), .card = st.card->number};
}

FilmItem parse_film(const Statement& st) {
    st.allow_only({"NAME", "SCENES"}, "FILM");
    FilmItem item{.name = name_value(st.required("NAME", "FILM")), .card = st.card->number};
    for (const Value& v : st.required("SCENES", "FILM").values) {
        item.scenes.push_back(name_value(v, "SCENES"));
    }
    return item;
}

} // namespace anim::batch::detail
