// The batch input of R-I6: "any data entity that can be created interactively can be created off
// line and input as batch data (cards)" (thesis chapter 1 and appendix A). A deck of 80-column
// cards, read by the 2540, describes UPICs, SPICs, angle tables, sequences, activity and camera
// tables, control curves, scenes and films (docs/layouts.md sections 1-10). The card format is
// docs/batch-input.md: OS/360 utility control statements (GC28-6586: keyword, operands in
// KEY=VALUE form, a non-blank column 72 continues a statement in column 16 of the next card) and
// FORTRAN IV fixed-field data cards (GC28-6515: F and I input fields).
//
// The parser builds plain host data only; it never touches core. Either the whole deck parses or
// emu::InputError "card N, columns a-b (FIELD): what is wrong" is thrown, so that the caller
// stores nothing from a bad deck.
#pragma once

#include "animsys/core/sequence_code.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace anim::batch {

// One card: 80 columns of text (already translated from EBCDIC), column 1 first, and its
// number in the deck, 1 first. Columns 73-80 are the card's ident (a sequence number): never
// parsed, quoted in messages.
struct Card {
    int number = 0;
    std::string text{};
};

// One card a line of host text (LF or CRLF); a short line is padded with blanks. A line longer
// than 80 columns is an error naming the card.
std::vector<Card> cards_from_text(std::string_view text);
// A card image as the 2540 reads it (80 EBCDIC bytes) translated to text.
Card card_from_image(int number, std::span<const std::uint8_t, 80> ebcdic);

// A FORTRAN F-format number: the text as punched (blanks removed; for a blank field the
// default's text, "0" or "1") and its value, the nearest double. The caller converts to short
// HFP with rounding (layouts.md section 0: card input is rounded).
struct Decimal {
    std::string text = "0";
    double value = 0.0;
};

// A picture in a sequence slot or a camera mask (layouts.md section 5 "PIC"): a UPIC A.B
// (a empty for a standalone UPIC, written .B), or a SPIC or frame set (is_upic false, b empty).
struct PicRef {
    std::string a{};
    std::string b{};
    bool is_upic = false;
    friend bool operator==(const PicRef&, const PicRef&) = default;
};

// ---- UPIC (layouts.md section 2) ----
struct UpicHinge {
    Decimal x{}, y{};
    bool visible = false; // I 1 = shown as a marker
    int card = 0;
};
struct UpicPoint {
    Decimal x{}, y{};
    int intensity = 0; // 0 beam off, 1 beam on, 2..32767 reserved (drawn as 1)
    int card = 0;
};
struct UpicItem {
    std::string a{}, b{};    // A.B; a empty for a standalone UPIC
    int points_estimate = 0; // flesh points allowed (POINTS=, at least the points given)
    int hinges_estimate = 0; // hinges allowed, the pivot included (HINGES=, at least 1)
    // hinges[0] is the pivot (row 2), hinges[k] row k+2. Empty: the default pivot (0, 0).
    std::vector<UpicHinge> hinges{};
    std::vector<UpicPoint> points{}; // flesh, in drawing order
    int card = 0;                    // the UPIC statement
};

// ---- SPIC (layouts.md section 3) ----
struct SpicNode {
    std::string b{};      // the node's B name, or the label's name
    std::string a{};      // the UPIC's A; empty = the SPIC's own name (always empty for a label)
    std::string father{}; // B or label name of an earlier node; empty for the principal node
    int hinge = 0;        // HFN: the hinge row in the father's UPIC (>= 2); 0 = none
    bool is_label = false;
    int card = 0;
};
struct SpicItem {
    std::string name{};
    int rows_estimate = 0;         // NA, row 1 included (ROWS=, at least the rows the nodes need)
    std::vector<SpicNode> nodes{}; // nodes[0] is the principal node
    int card = 0;
};

// ---- angle table (layouts.md section 4) ----
enum class AngleRowKind : std::uint8_t { segment = 0, xaxis = 1, yaxis = 2, rotate = 3, scale = 4 };
struct AngleRow {
    std::string name{};
    AngleRowKind kind = AngleRowKind::segment;
    bool free = false;             // hinge state F; locked (L or blank) is the default
    std::vector<Decimal> values{}; // exactly `keys` values; a blank field is 0 (SCALE: 1)
    int card = 0;
};
struct AngleTableItem {
    std::string name{};
    int keys = 0;          // NKU = NKA, key-frame columns
    int rows_estimate = 0; // NA (ROWS=, at least the rows given)
    std::vector<AngleRow> rows{};
    int card = 0;
};

// ---- sequence table (layouts.md section 5) ----
// The codes are the sequence table's (animsys/core/sequence_code.h).
const char* sequence_code_mnemonic(SequenceCode code);

struct FrameRange {
    int n0 = 0; // 0 = the default (1)
    int nf = 0; // 0 = the default (MAX(n))
    int nc = 0; // 0 = the default (1)
};
struct SequenceItem {
    std::string name{};
    SequenceCode code = SequenceCode::SA;
    // The row's P byte: IF (SA, SPSS, SPST, SPSB, SSS), j (SL), the name count (CSN, CSC, CSV),
    // the SSRP bits (X'01' replace branch X, X'02' take branch Y), otherwise 0.
    int p = 0;
    std::string frame_set{};          // SET=: SA, SPSS, SPSB
    std::string spic{};               // SPIC=: SPSS (base, may be empty), SPST, SPSB
    std::string angle_table{};        // ANGT=: SPST, SPSB
    PicRef pic{};                     // PIC= (SM, SSAP, SSRP) or FROM= (SL)
    PicRef pic_to{};                  // TO=: SL (a UPIC or a frame set)
    std::vector<std::string> names{}; // SEQS=: CSN, CSC, CSV (2-5)
    std::string sequence{};           // SEQ=: SSS, SSDP, SSAP, SSRP, SSRS, SSAS (SEQ-SV)
    std::string sequence_y{};         // SEQY=: SSRS, SSAS
    std::string node{};               // NODE= (SSDP, SSAP, SSRP, SSAS) or BRANCH= (SSRS): X
    std::string node_y{};             // YNODE= (SSRP) or YBRANCH= (SSRS, SSAS); empty = the root
    int hinge = 0;                    // HINGE=: SSAP, SSAS (required), SSRP, SSRS (0 = keep)
    FrameRange frames{};              // N0=, NF=, NC=
    int card = 0;
};

// ---- activity and camera tables (layouts.md sections 7 and 8) ----
// E0 or Ef: changes from the sequence's library state. A blank field is no change (0, scale 1).
struct Envelope {
    Decimal dx{}, dy{}, dtheta{};
    Decimal scale{"1", 1.0};
};
// The continuation row (`*CONT `): control curves, the tie-down point, a camera's mask.
struct ContinuationData {
    std::string tcc{}, rcc{}, scc{}, acc{};
    std::optional<Decimal> td_x{}, td_y{}; // tie-down point, inches on E0
    std::optional<PicRef> mask{};          // camera only: a UPIC
    int card = 0;
};
struct ActivityRow {
    std::string name{};
    int cel = 1;
    std::string sequence{};
    int f0 = 0, ff = 0;
    Envelope e0{};
    std::optional<Envelope> ef{}; // absent: resolved by the caller (R-T3 way 2)
    std::optional<ContinuationData> continuation{};
    int card = 0;
};
struct ActivityTableItem {
    std::string scene{};
    std::vector<ActivityRow> rows{}; // deck order; the caller keeps the table in f0 order
    int card = 0;
};
struct CameraRow {
    std::string name{};    // need not be unique
    std::string tracked{}; // an activity of the scene; empty = none
    int f0 = 0, ff = 0;
    Envelope e0{};
    std::optional<Envelope> ef{};
    std::optional<ContinuationData> continuation{};
    int card = 0;
};
struct CameraTableItem {
    std::string scene{};
    std::vector<CameraRow> rows{}; // ranges never overlap (checked)
    int card = 0;
};

// ---- control curves (layouts.md section 9) ----
enum class CurveKind : std::uint8_t { tcc = 1, acc = 2, rcc = 3, scc = 4 };
struct CurvePoint {
    Decimal x{}, y{};
    int card = 0;
};
struct CurveItem {
    CurveKind kind = CurveKind::tcc;
    std::string name{};
    int estimate = 0;                 // POINTS= (TCC, ACC) or VALUES= (RCC, SCC)
    std::vector<CurvePoint> points{}; // TCC, ACC: P1..Pn as sketched (absolute)
    std::vector<Decimal> values{};    // RCC: Dtheta(n) degrees; SCC: SCALE(n)
    int card = 0;
};

// ---- scenes and films (layouts.md section 10) ----
struct SceneItem {
    std::string name{};
    int card = 0;
};
struct FilmItem {
    std::string name{};
    std::vector<std::string> scenes{}; // in film order
    int card = 0;
};

enum class ItemKind : std::uint8_t {
    upic,
    spic,
    angle_table,
    sequence,
    activity_table,
    camera_table,
    curve,
    scene,
    film
};
// Where item k of the deck is: its kind and its index in that kind's vector.
struct DeckEntry {
    ItemKind kind = ItemKind::upic;
    std::size_t index = 0;
};

struct Deck {
    std::vector<UpicItem> upics{};
    std::vector<SpicItem> spics{};
    std::vector<AngleTableItem> angle_tables{};
    std::vector<SequenceItem> sequences{};
    std::vector<ActivityTableItem> activity_tables{};
    std::vector<CameraTableItem> camera_tables{};
    std::vector<CurveItem> curves{};
    std::vector<SceneItem> scenes{};
    std::vector<FilmItem> films{};
    std::vector<DeckEntry> order{}; // every item, in deck order
    int cards = 0;                  // cards read, the END statement included
};

// Parses a whole deck. Throws emu::InputError "card N, columns a-b (FIELD): what is wrong" at
// the first error; nothing is returned then.
Deck parse_deck(std::span<const Card> cards);

} // namespace anim::batch
