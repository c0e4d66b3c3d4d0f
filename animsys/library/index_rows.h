// The rows of the animation system's indexes, byte for byte: thesis fig 3.1 (the indexes
// IA-IH, IJ beside their libraries), the reference counts of R-S7 and R-F4 ("a column (an
// integer halfword will suffice ...) which stores a count of the current number of
// references", l. 4057-4061) and the sequence index of R-Q2 (l. 2567-2578). The layout is
// docs/layouts.md section 11 (the 32-byte row, the *CTRL control row) and section 12 (DSNs,
// RECFM, the 3520-byte blocks). ANIM.XREF, the cross-reference of who uses what, is the
// project's addition: its row is defined here.
#pragma once

#include "animsys/core/library_address.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace anim {

using Bytes = std::vector<std::uint8_t>;

// The eight indexes of fig 3.1, in the order IA-IH, IJ; the value is the index's code in
// ANIM.XREF rows.
enum class IndexId : std::uint8_t {
    upic = 1,
    spic = 2,
    seq = 3,
    angt = 4,
    scn = 5,
    cc = 6,
    flm = 7,
    seqfs = 8,
};
inline constexpr std::array<IndexId, 8> all_indexes{IndexId::upic, IndexId::spic, IndexId::seq,
                                                    IndexId::angt, IndexId::scn,  IndexId::cc,
                                                    IndexId::flm,  IndexId::seqfs};

// The libraries of section 12 (and the project's ANIM.WORK and ANIM.XREF).
enum class LibraryId : std::uint8_t {
    upic,
    spic,
    seq,
    angt,
    act,
    tcc,
    rscc,
    cit,
    scnt,
    work,
    xref,
};
inline constexpr std::size_t library_count = 11;

inline constexpr std::uint32_t block_bytes = 3'520;      // every library and index (section 12)
inline constexpr std::uint32_t index_row_bytes = 32;     // FB 32/3520
inline constexpr std::uint32_t rows_per_block = 110;     // 3520 / 32
inline constexpr std::uint32_t seq_row_bytes = 20;       // FB 20/3520
inline constexpr std::uint32_t seq_rows_per_block = 176; // 3520 / 20
inline constexpr std::uint32_t seq_max_rows = 3;         // a primary row and two continuations

// FLAGS, byte 13 of an index row.
inline constexpr std::uint8_t row_free = 0x80;
inline constexpr std::uint8_t row_on_tape = 0x40;

// SEQ.INDEX, byte 26 (the third of the index-specific bytes): X'01' the user declared the
// sequence cyclic (R-Q1, R-T1; docs/layouts.md section 11).
inline constexpr std::size_t seq_motion_byte = 2;
inline constexpr std::uint8_t seq_cyclic = 0x01;

const char* index_dsname(IndexId index);     // ANIM.UPIC.INDEX ... ANIM.SEQFS.INDX
const char* index_short_name(IndexId index); // UPIC, SPIC, SEQ, ANGT, SCN, CC, FLM, SEQFS
// The word refusals use: UPIC, SPIC, SEQUENCE, ANGLE TABLE, SCENE, CONTROL CURVE, FILM,
// FRAME SET.
const char* index_item_word(IndexId index);
const char* library_dsname(LibraryId library);

// ADDR: relative block (H) and offset in the block (H).
// One 32-byte index row (section 11), as decoded from its bytes.
struct IndexRow {
    std::uint32_t row = 0; // its number in the index (0 is the control row)
    std::string name{};    // NAME, trailing blanks trimmed
    std::string name2{};   // NAME2
    std::uint8_t kind = 0;
    std::uint8_t flags = 0;
    std::uint16_t refs = 0;
    std::uint32_t addr = 0;
    std::uint32_t len = 0;
    std::array<std::uint8_t, 8> specific{};

    bool free() const { return (flags & row_free) != 0; }
    bool on_tape() const { return (flags & row_on_tape) != 0; }
};

// A SEQ.INDEX row's declaration (seq_cyclic).
inline bool sequence_cyclic(const IndexRow& row) {
    return (row.specific[seq_motion_byte] & seq_cyclic) != 0;
}

// The control row, row 0 of every index (and of ANIM.XREF).
struct ControlRow {
    std::string short_name{};
    std::uint32_t rows = 1; // rows in the index, the control row included (the high-water)
    std::uint32_t free = 0; // the first free row; 0 = none
    std::uint32_t high_water1 = 0;
    std::uint32_t high_water2 = 0;
};

// A row of ANIM.XREF (FB 32/3520; project's addition): "referrer uses referee".
//   0 X  referee index (IndexId)     13 X  referrer index     26 X  FLAGS (X'80' free row)
//   1 C6 referee NAME                14 C6 referrer NAME      27-31 zero
//   7 C6 referee NAME2               20 C6 referrer NAME2
// Row 0 is a control row as an index's (short name XREF; the free chain is not used: a free
// row is found by the scan every change makes anyway).
struct ItemRef {
    IndexId index = IndexId::upic;
    std::string name{};
    std::string name2{};
    bool operator==(const ItemRef&) const = default;
};
struct XrefRow {
    std::uint32_t row = 0;
    ItemRef referee{};
    ItemRef referrer{};
    std::uint8_t flags = 0;
};

// "SPIC MAN", "UPIC MAN1.LEG", "UPIC .TITLE" (a standalone UPIC).
std::string item_text(const ItemRef& item);

// Encoders and decoders of the rows. The decoders check only what makes a row readable; the
// control row's decoder throws emu::InputError naming the dataset, block 0 row 0 and the field
// when the row is not a *CTRL row of this index.
std::array<std::uint8_t, index_row_bytes> encode_index_row(const IndexRow& row);
IndexRow decode_index_row(std::span<const std::uint8_t> bytes, std::uint32_t row);
std::array<std::uint8_t, index_row_bytes> encode_control_row(const ControlRow& control);
ControlRow decode_control_row(std::span<const std::uint8_t> bytes, const std::string& dsname,
                              const std::string& short_name);
std::array<std::uint8_t, index_row_bytes> encode_xref_row(const XrefRow& row);
XrefRow decode_xref_row(std::span<const std::uint8_t> bytes, std::uint32_t row);
// True for a row never written (NAME X'00' x 6), as the unused rows of a block are.
bool row_unused(std::span<const std::uint8_t> bytes);

// C6 of a name for an index field: c6_name's rule (one to six characters, A-Z first); a
// refusal becomes an emu::InputError naming the dataset and the field.
std::array<std::uint8_t, 6> field_name(const std::string& name, const std::string& dsname,
                                       const char* field);

// Big-endian fields of host byte images.
void put_h(std::span<std::uint8_t> at, std::uint16_t value);
void put_f(std::span<std::uint8_t> at, std::uint32_t value);
std::uint16_t get_h(std::span<const std::uint8_t> at);
std::uint32_t get_f(std::span<const std::uint8_t> at);

} // namespace anim
