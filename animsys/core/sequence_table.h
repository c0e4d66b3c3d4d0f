// The sequence table: thesis chapter 3 section C (fig 3.10 lost; the codes of l. 2870-3338) and
// docs/layouts.md section 5 (R-Q1-R-Q3). A 20-byte primary row (NAME C6, CODE X, P X, slots S1,
// S2) and, for some codes, continuation rows (X'FF', ORD, S3-S5 / S6-S8) directly after it. The
// in-core table (ArrayKind::sequence_table) is the 8-byte header H NA, H NU, H 20, H 0 and byte
// copies of SEQ.LIB rows. SequenceEntry is plain data for one entry; encode/decode turn it into
// and out of its 1-3 rows with every field checked.
#pragma once

#include "animsys/core/row_table.h"
#include "animsys/core/sequence_code.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace anim {

inline constexpr std::uint16_t sequence_row_bytes = 20;

// SSRP's P bits (layouts.md section 5).
inline constexpr int ssrp_replace_branch_x = 0x01;
inline constexpr int ssrp_take_branch_y = 0x02;

// FRAMES slot: n0, nf, NC, each 0 = the default (1, MAX(n), 1), l. 3066-3084.
struct SequenceRange {
    std::uint16_t n0 = 0;
    std::uint16_t nf = 0;
    std::uint16_t nc = 0;
    friend bool operator==(const SequenceRange&, const SequenceRange&) = default;
};

struct SequenceEntry {
    std::string name{};
    SequenceCode code = SequenceCode::SM;
    int p = 0;               // IF (signed), j, a name count or SSRP's bits; 0 otherwise
    std::vector<C6> slots{}; // S1..Sk: k = 2, 5 or 8 for 1, 2 or 3 rows

    // Typed slots (1 first). The entry grows to the slot; unset slots are blank.
    void set_name(int slot, std::string_view name);
    void set_pic(int slot, const PicName& pic); // slots `slot` and `slot` + 1
    void set_frames(int slot, const SequenceRange& frames);
    void set_hinge(int slot, std::uint16_t row);
    std::string name_at(int slot) const;
    PicName pic_at(int slot) const;
    SequenceRange frames_at(int slot) const;
    std::uint16_t hinge_at(int slot) const;

    // One factory for each code, filling its slots as layouts.md section 5's table says.
    static SequenceEntry sa(std::string_view name, std::string_view frame_set, int interpolation);
    static SequenceEntry sl(std::string_view name, const PicName& x, const PicName& y, int j);
    static SequenceEntry sm(std::string_view name, const PicName& picture);
    static SequenceEntry spss(std::string_view name, std::string_view frame_set,
                              std::string_view spic, int interpolation);
    static SequenceEntry spst(std::string_view name, std::string_view spic,
                              std::string_view angle_table, int interpolation);
    static SequenceEntry spsb(std::string_view name, std::string_view frame_set,
                              std::string_view spic, std::string_view angle_table,
                              int interpolation);
    static SequenceEntry sss(std::string_view name, std::string_view sub_sequence,
                             const SequenceRange& frames, int interpolation);
    // CSN, CSC or CSV of 2 to 5 names.
    static SequenceEntry concatenation(SequenceCode code, std::string_view name,
                                       const std::vector<std::string>& names);
    static SequenceEntry ssdp(std::string_view name, std::string_view sequence,
                              std::string_view node, const SequenceRange& frames);
    static SequenceEntry ssap(std::string_view name, std::string_view sequence,
                              std::string_view node_x, const PicName& added,
                              const SequenceRange& frames, std::uint16_t hinge);
    static SequenceEntry ssrp(std::string_view name, std::string_view sequence,
                              std::string_view node_x, const PicName& replacement,
                              const SequenceRange& frames, std::string_view node_y,
                              std::uint16_t hinge, int bits);
    static SequenceEntry ssrs(std::string_view name, std::string_view seq_sv,
                              std::string_view branch_x, std::string_view seq_y,
                              std::string_view branch_y, const SequenceRange& frames,
                              std::uint16_t hinge);
    static SequenceEntry ssas(std::string_view name, std::string_view seq_sv,
                              std::string_view node_x, std::string_view seq_y,
                              std::string_view branch_y, const SequenceRange& frames,
                              std::uint16_t hinge);

    friend bool operator==(const SequenceEntry&, const SequenceEntry&) = default;
};

// The rows an entry of this code takes (a concatenation: 1 for up to 2 names, 2 for 3-5).
int sequence_rows(SequenceCode code, int p);
// The entry's 1-3 rows, 20 bytes each. Every field is checked first (emu::InputError naming the
// sequence, the row and the field).
std::vector<std::uint8_t> encode(const SequenceEntry& entry);
// The entry of its rows (a multiple of 20 bytes): the row count, the continuation markers and
// ORD, P, the code and every slot are checked (emu::InputError naming the sequence, row, field).
SequenceEntry decode(std::span<const std::uint8_t> rows);

class SequenceTable : public RowTable {
public:
    static SequenceTable create(ArrayArea& area, std::string_view name, int rows);
    SequenceTable(ArrayArea& area, ArrayHandle handle);
    // The library form (header and NU rows) back into core; every row is checked before
    // anything is written.
    static SequenceTable load(ArrayArea& area, std::string_view name,
                              std::span<const std::uint8_t> bytes);

    // Appends the entry's rows (growing by copy when full); a name already in the table is
    // refused. Returns the primary row.
    int insert(const SequenceEntry& entry);
    std::optional<SequenceEntry> find(std::string_view name) const;
    int row_of(std::string_view name) const; // the primary row; 0 = not in the table
    // The entry's rows go; the rows after it move up.
    void remove(std::string_view name);
    std::vector<SequenceEntry> entries() const;
    int entry_count() const;
    // The entry's rows as they are in core, to be filed: found by name (the rows up to it
    // compared), its continuation rows (X'FF' in byte 1) counted after it, its rows copied out,
    // all charged. ArrayError when the table has no such entry. `row` receives its primary row.
    std::vector<std::vector<std::uint8_t>> entry_rows(std::string_view name,
                                                      int* row = nullptr) const;
};

// An entry that a routine makes to be filed (a mapped or converted sequence) made in core: put
// into a scratch sequence table (ZQFILE), its rows taken from there as entry_rows gives them,
// the table freed. So its fields are checked and stored by insert, as every entry's are.
std::vector<std::vector<std::uint8_t>> rows_made_in_core(ArrayArea& area,
                                                         const SequenceEntry& entry);

} // namespace anim
