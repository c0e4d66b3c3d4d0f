// The animation system's data base on the 2314 packs: thesis fig 3.1 (the libraries A-H and the
// indexes IA-IH, IJ), R-F3, R-F4 (a halfword reference count in every index row), R-Q2 ("only
// the needed row ... is read into core, never the whole table") and R-S7 (deletion refused
// while the count is above 0, "DON'T MODIFY"; COPY then modify; "items can be put on tape").
// Byte layouts: docs/layouts.md sections 11 and 12. Every byte goes through the supervisor's
// dataset services (channel programs to the 2314, emulated time) or, for tapes, through
// channel programs to a 2401 (IBM standard labels, IBM OS Tape Labels GC28-6680). Nothing of
// a library is kept on the host between calls: each call reads what it needs. An index block is
// read by channel program into the index buffer in the resident region (layouts.md section 12,
// "The index buffer") and searched and decoded there through the charged view of core
// (emu::ChargedCore), so every row looked at is charged on the Model 44 cost model.
#pragma once

#include "animsys/library/index_rows.h"
#include "emulator/core/error.h"
#include "emulator/datasets/dataset_services.h"
#include "emulator/services/system_services.h"
#include "emulator/supervisor/charged_core.h"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace anim {

// A refusal because other items depend on this one (R-S7). The message names every dependant:
// "SPIC MAN IS USED BY SEQUENCE RUN, SEQUENCE WALK: DON'T MODIFY".
class ItemInUseError : public emu::InputError {
public:
    ItemInUseError(const ItemRef& item, std::vector<ItemRef> dependants, std::uint16_t refs);
    const std::vector<ItemRef>& dependants() const { return m_dependants; }

private:
    std::vector<ItemRef> m_dependants;
};

// Space for format(), in tracks (two 3520-byte blocks a track).
struct LibrarySpace {
    std::uint32_t library_tracks = 4;
    std::uint32_t library_secondary = 4;
    std::uint32_t index_tracks = 1;
    std::uint32_t index_secondary = 1;
};

// Blocks moved, so that tests can prove R-Q2.
struct LibraryCounters {
    std::uint64_t index_blocks_read = 0; // the eight indexes and ANIM.XREF
    std::uint64_t index_blocks_written = 0;
    std::uint64_t library_blocks_read = 0; // the item libraries and ANIM.SEQ.LIB
    std::uint64_t library_blocks_written = 0;
    std::uint64_t tape_blocks_written = 0; // labels and data
    std::uint64_t tape_blocks_read = 0;
};

// R-S7: what may become of an item of the same name already in the library. The thesis: "a
// DON'T MODIFY condition when COUNTER > 0 and MODIFY ALLOWED when COUNTER=0. To most users, most
// of the time, any change in a data item ... already being utilized by another data item
// (COUNTER>0) means that a new item must be created ... by a COPY operation preceding the
// modification" (l. 2377-2393). The user who means to change a shared item everywhere (R-S10,
// "changing a shared UPIC changes all its SPICs") says so.
enum class Replace : std::uint8_t {
    no,            // refused: the name is taken
    if_unused,     // allowed while REFS = 0; DON'T MODIFY (ItemInUseError) otherwise
    shared_change, // allowed even while used: every dependant sees the change (R-S10)
};

// What store() files an item under. KIND, NAME, NAME2 and the 8 index-specific bytes go into
// the row as given (section 11 says what each index keeps there).
struct StoreRequest {
    IndexId index = IndexId::upic;
    std::uint8_t kind = 0x01;
    std::string name{};
    std::string name2{};
    std::array<std::uint8_t, 8> specific{};
    Replace replace = Replace::no;
};

// A scene's two tables (section 10): the activity table in ACT.LIB, the camera table in
// CIT.LIB, each its 8-byte header and NU 52-byte rows.
struct SceneTables {
    Bytes activities;
    Bytes cameras;
    std::uint32_t codes = 0; // the fullword of codes (section 11)
};

class Libraries {
public:
    // The libraries on the pack of 2314 drive `drive` (mounted in services).
    Libraries(emu::SystemServices& installation, emu::DatasetServices& services, int drive);
    ~Libraries();
    Libraries(const Libraries&) = delete;
    Libraries& operator=(const Libraries&) = delete;

    // Allocates every dataset of section 12 (and ANIM.XREF) on the pack and writes each
    // index's control row; then they are open. InputError when one exists already.
    void format(const LibrarySpace& space = {});
    // Opens the existing datasets and checks every control row.
    void open();
    void close();

    // Files an item: appended at its library's high-water mark, or, replacing an item of the
    // same or larger size, rewritten in place (read-modify-write of the blocks it touches
    // only). The data are written before the row that names them. UPIC, SPIC, ANGT, CC (the
    // library by KIND: TCC.LIB for 1-2, RSCC.LIB for 3-4) and FLM; sequences, scenes and
    // frame sets have calls of their own.
    IndexRow store(const StoreRequest& request, const Bytes& item);
    // One index search (a block at a time), then only the blocks the item touches (R-Q2). A
    // frame set (SEQFS) is followed to its picture-index row.
    Bytes fetch(IndexId index, const std::string& name, const std::string& name2 = {});
    // R-Q2: `length` bytes from `offset` of the item (a frame of a frame set): the index search,
    // then only the library blocks those bytes touch. emu::InputError when they are not inside
    // the item's LEN.
    Bytes fetch_part(IndexId index, const std::string& name, std::uint32_t offset,
                     std::uint32_t length, const std::string& name2 = {});
    std::optional<IndexRow> find(IndexId index, const std::string& name,
                                 const std::string& name2 = {});
    // Every row in use, in row order (for `m44 lib ls`).
    std::vector<IndexRow> list(IndexId index);
    ControlRow control(IndexId index);

    // Sequences (section 5): the entry's 1-3 rows of 20 bytes (primary row NAME and CODE as
    // given), placed so that it never straddles a SEQ.LIB block; ADDR = its first row, LEN
    // its row count, bytes 24-25 the frames.
    IndexRow store_sequence(const std::string& name, std::uint8_t code,
                            const std::vector<Bytes>& rows, std::uint16_t frames,
                            Replace replace = Replace::no);
    // One index search and one SEQ.LIB block read (R-Q2).
    std::vector<Bytes> fetch_sequence(const std::string& name);
    // R-Q1, R-T1: "some sequences are cyclic (the user's responsibility)": the user's
    // declaration, kept in the SEQ.INDEX row (byte 26, seq_cyclic) and kept when the entry is
    // replaced. One index search and the row rewritten. A sequence not in the index is refused.
    IndexRow declare_cyclic(const std::string& name, bool cyclic);

    // Scenes (section 10): one SCN.INDEX row; ADDR the activity table in ACT.LIB, the LEN field
    // the camera table in CIT.LIB; bytes 24-27 the two NUs, 28-31 the codes.
    IndexRow store_scene(const std::string& name, const SceneTables& tables,
                         Replace replace = Replace::no);
    SceneTables fetch_scene(const std::string& name);

    // A frame set (section 6): its item is already in UPIC.INDEX (structured: SPIC.INDEX)
    // under `name` with KIND X'02'; the SEQFS.INDX row points at that row (ADDR = its row
    // number, LEN = its bytes, NAME2 = the base SPIC) and counts as one reference to it.
    IndexRow add_frame_set(const std::string& name, const std::string& base_spic, bool structured);

    // Reference counts (R-S7, R-F4): REFS of referee + 1 and an ANIM.XREF row naming referrer.
    // One count for each referring item (a second add of the same pair is refused).
    // referrer_filed false: the referrer is about to be filed (its references are raised first,
    // so that a kill between leaves a count too high, never too low).
    void add_reference(const ItemRef& referee, const ItemRef& referrer, bool referrer_filed = true);
    void drop_reference(const ItemRef& referee, const ItemRef& referrer);
    std::vector<ItemRef> dependants(const ItemRef& item);
    // What the item refers to (ANIM.XREF), in row order.
    std::vector<ItemRef> references_of(const ItemRef& item);
    // Refused (ItemInUseError) while REFS > 0. Otherwise the item's own references are
    // dropped and its row freed (FLAGS X'80', on the free chain).
    void remove(const ItemRef& item);
    // COPY (then modify): the item under a new name, REFS 0, using what the original uses.
    IndexRow copy(const ItemRef& from, const std::string& name, const std::string& name2 = {});

    // R-S7, "items can be put on tape": an item with REFS 0 is written as one standard-labelled
    // file to the tape on tape drive `tape_drive` (its volume serial must be ANIMnn); the row
    // gets FLAGS X'40' with ADDR = (nn, file number) and its library space is given up.
    IndexRow put_on_tape(const ItemRef& item, int tape_drive);
    // Reads it back from that tape into its library and clears X'40'.
    IndexRow read_from_tape(const ItemRef& item, int tape_drive);

    const LibraryCounters& counters() const { return m_counters; }
    // Where an index block is read into (3520 bytes in the resident region).
    std::uint32_t index_buffer() const { return m_index_buffer; }

private:
    struct Search {
        ControlRow control;
        std::optional<IndexRow> found;
    };
    // A row image to put at a byte offset of a block.
    struct Patch {
        std::uint32_t offset = 0;
        std::array<std::uint8_t, index_row_bytes> row{};
    };

    emu::DatasetHandle handle(LibraryId library) const;
    emu::DatasetHandle handle(IndexId index) const;

    // FB 32/3520 tables with a control row: the indexes and ANIM.XREF. A block is read into
    // the index buffer in core.
    void read_table_block(emu::DatasetHandle h, std::uint32_t block);
    void patch_table(emu::DatasetHandle h, std::uint32_t block, std::span<const Patch> patches);
    // Reads block 0 into the index buffer and decodes its control row (charged).
    ControlRow read_control(emu::DatasetHandle h, const std::string& dsname,
                            const std::string& short_name);
    // Visits rows 1 to control.rows - 1 in order, at their address in the index buffer, reading
    // each block as the walk enters it (block 0 is in the buffer, read with the control row just
    // before); stops when `visit` returns false. Each pass is charged its BXLE.
    using RowVisit = std::function<bool(std::uint32_t address, std::uint32_t row)>;
    void walk_rows(emu::DatasetHandle h, const ControlRow& control, const RowVisit& visit);
    // A row of the index buffer decoded through the charged view.
    IndexRow decode_row_at(std::uint32_t address, std::uint32_t row);
    std::uint32_t append_row(emu::DatasetHandle h, ControlRow& control,
                             const std::array<std::uint8_t, index_row_bytes>& image);
    Search search(IndexId index, const std::string& name, const std::string& name2);
    IndexRow require(const ItemRef& item, Search* out = nullptr);
    IndexRow read_row(IndexId index, std::uint32_t row);
    void write_row(IndexId index, const IndexRow& row);
    void write_control(IndexId index, const ControlRow& control);
    // A new row: the free chain's head or the high-water row, with the control row (and the
    // library high-water marks in s.control) rewritten. Returns the row number.
    std::uint32_t insert_row(IndexId index, Search& s, IndexRow row);
    std::string row_where(IndexId index, const IndexRow& row) const;
    // R-S7: refuses replacing `old` unless `replace` allows it at its REFS.
    void check_replace(const ItemRef& item, const IndexRow& old, Replace replace);

    // Library streams.
    LibraryId library_of(IndexId index, std::uint8_t kind) const;
    std::uint32_t library_blocks(LibraryId library) const;
    static std::uint32_t& high_water(ControlRow& control, IndexId index, LibraryId library);
    void check_item(IndexId index, const IndexRow& row, LibraryId library, std::uint32_t addr,
                    std::uint32_t len);
    // The frame-set row followed to its item's row (fetch and fetch_part).
    IndexRow item_row(IndexId index, const std::string& name, const std::string& name2,
                      IndexId& item_index);
    Bytes read_library_block(LibraryId library, std::uint32_t block);
    Bytes read_stream(LibraryId library, LibraryAddress at, std::uint32_t len);
    void write_stream(LibraryId library, LibraryAddress at, const Bytes& bytes);
    LibraryAddress after(LibraryAddress at, std::uint32_t len) const;
    // Gives up an item's library space: the high-water mark comes back when the item ends there.
    void release_space(IndexId index, const IndexRow& row);

    // References (library_references.cpp).
    std::vector<XrefRow> xref_rows();
    // Charges one compare of two items' index codes and names, as held in the program's fields.
    void charge_item_compare();
    void put_xref_row(const XrefRow& row, std::optional<std::uint32_t> reuse);
    void change_refs(const ItemRef& item, int delta);

    // Tape (library_tape.cpp).
    emu::IoResult tape_command(int drive, std::uint8_t command, std::uint16_t count,
                               std::uint8_t flags);
    Bytes tape_block(std::uint32_t length) const;
    std::string tape_volser(int drive);
    std::uint16_t append_position(int drive, const std::string& volser);
    void write_tape_file(int drive, const std::string& volser, std::uint16_t file,
                         const std::string& dsname, const Bytes& data);
    Bytes read_tape_file(int drive, const std::string& volser, std::uint16_t file,
                         const std::string& dsname, std::uint32_t len);

    emu::SystemServices& m_installation;
    emu::DatasetServices& m_services;
    int m_drive;
    emu::ChargedCore m_core;
    std::uint32_t m_index_buffer = 0; // in the resident region, for the index blocks
    std::array<std::optional<emu::DatasetHandle>, 8> m_indexes{};
    std::array<std::optional<emu::DatasetHandle>, library_count> m_libraries{};
    std::uint32_t m_tape_buffer = 0; // in the resident region, for the tape channel programs
    std::uint32_t m_tape_ccws = 0;
    LibraryCounters m_counters;
};

} // namespace anim
