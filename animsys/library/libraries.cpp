// The libraries and indexes of thesis fig 3.1 on a 2314 pack: format and open, the index
// search a block at a time, items as byte streams across 3520-byte blocks, the sequence table
// (R-Q2), scenes and frame sets. docs/layouts.md sections 11 and 12. References and removal:
// library_references.cpp; tapes: library_tape.cpp.
#include "animsys/library/libraries.h"

#include "animsys/core/array_area.h"
#include "animsys/core/routines.h"

#include <algorithm>

namespace anim {

namespace {

constexpr std::size_t slot(IndexId index) {
    return static_cast<std::size_t>(index) - 1;
}

// A 32-byte row of an index (or the control row) in core, field by field through the charged
// view: L and LH of NAME, LH and L of NAME2, IC of KIND and FLAGS, LH of REFS, L of ADDR, LEN
// and the two words of the index-specific bytes (docs/cost-model.md, "Charged core access").
std::array<std::uint8_t, index_row_bytes> row_image(emu::ChargedCore& core, std::uint32_t at) {
    std::array<std::uint8_t, index_row_bytes> out{};
    const std::span<std::uint8_t> s(out);
    put_f(s.subspan(0), core.load_u32(at));
    put_h(s.subspan(4), core.load_u16(at + 4));
    put_h(s.subspan(6), core.load_u16(at + 6));
    put_f(s.subspan(8), core.load_u32(at + 8));
    out[12] = core.load_u8(at + 12);
    out[13] = core.load_u8(at + 13);
    put_h(s.subspan(14), core.load_u16(at + 14));
    for (const std::uint32_t word : {16U, 20U, 24U, 28U}) {
        put_f(s.subspan(word), core.load_u32(at + word));
    }
    return out;
}

// check_item's instructions (docs/cost-model.md, "Charged by hand"): the ADDR field split (LH of
// the block, LH of the offset), the offset against 3520 and the block against the dataset's
// count (CH, C), LEN tested (L, LTR), the position (MH by 3520 of the block, AR of the offset,
// AR of LEN) against the dataset's bytes (CR), each compare's BC not taken.
constexpr std::array<emu::OpCount, 9> check_item_profile{
    emu::OpCount{emu::Op::LH, 2},          emu::OpCount{emu::Op::CH, 1},
    emu::OpCount{emu::Op::C, 1},           emu::OpCount{emu::Op::L, 1},
    emu::OpCount{emu::Op::LTR, 1},         emu::OpCount{emu::Op::MH, 1},
    emu::OpCount{emu::Op::AR, 2},          emu::OpCount{emu::Op::CR, 1},
    emu::OpCount{emu::Op::BC_not_taken, 4}};

const emu::dasd::DatasetAttributes item_attributes{.dsorg = emu::dasd::dsorg_ps,
                                                   .recfm = emu::dasd::recfm_f,
                                                   .lrecl = block_bytes,
                                                   .blksize = block_bytes};
const emu::dasd::DatasetAttributes index_attributes{.dsorg = emu::dasd::dsorg_ps,
                                                    .recfm = emu::dasd::recfm_f |
                                                             emu::dasd::recfm_blocked,
                                                    .lrecl = index_row_bytes,
                                                    .blksize = block_bytes};
const emu::dasd::DatasetAttributes seq_attributes{.dsorg = emu::dasd::dsorg_ps,
                                                  .recfm =
                                                      emu::dasd::recfm_f | emu::dasd::recfm_blocked,
                                                  .lrecl = seq_row_bytes,
                                                  .blksize = block_bytes};

constexpr std::array<LibraryId, library_count> every_library{
    LibraryId::upic, LibraryId::spic, LibraryId::seq,  LibraryId::angt,
    LibraryId::act,  LibraryId::tcc,  LibraryId::rscc, LibraryId::cit,
    LibraryId::scnt, LibraryId::work, LibraryId::xref};

std::uint32_t scene_table_bytes(std::uint16_t rows) {
    return 8 + 52 * std::uint32_t{rows};
}

// A scene table as section 7 has it on disk: H NA, H NU, H 52, H 0, then NU rows.
std::uint16_t check_scene_table(const Bytes& table, const char* what, const std::string& name) {
    const std::string where = "ANIM.SCN.INDEX: scene " + name + ": the " + what + " table ";
    if (table.size() < 8) {
        throw emu::InputError(where + "has " + std::to_string(table.size()) +
                              " bytes, less than its 8-byte header");
    }
    const std::uint16_t nu = get_h(std::span(table).subspan(2));
    if (get_h(std::span(table).subspan(4)) != 52) {
        throw emu::InputError(where + "header's row width field is " +
                              std::to_string(get_h(std::span(table).subspan(4))) + ", not 52");
    }
    if (table.size() != scene_table_bytes(nu)) {
        throw emu::InputError(where + "has " + std::to_string(table.size()) + " bytes; NU " +
                              std::to_string(nu) +
                              " makes it 8 + 52 x NU = " + std::to_string(scene_table_bytes(nu)));
    }
    return nu;
}

} // namespace

ItemInUseError::ItemInUseError(const ItemRef& item, std::vector<ItemRef> dependants,
                               std::uint16_t refs)
    : emu::InputError([&] {
          std::string text = item_text(item) + " IS USED BY ";
          for (std::size_t i = 0; i < dependants.size(); ++i) {
              text += (i > 0 ? ", " : "") + item_text(dependants[i]);
          }
          if (dependants.size() < refs) {
              text += std::string(dependants.empty() ? "" : " AND ") +
                      std::to_string(refs - dependants.size()) + " ITEM(S) NOT NAMED IN ANIM.XREF";
          }
          return text + ": DON'T MODIFY";
      }()),
      m_dependants(std::move(dependants)) {}

Libraries::Libraries(emu::SystemServices& installation, emu::DatasetServices& services, int drive)
    : m_installation(installation), m_services(services), m_drive(drive),
      m_core(installation.supervisor()),
      // A work area of the resident program, fixed at link-edit (layouts.md section 12, "The
      // index buffer"): every Libraries of the job shares it, one search at a time.
      m_index_buffer(
          installation.supervisor().allocate_resident("ANIM index buffer", block_bytes)) {}

Libraries::~Libraries() {
    close();
}

void Libraries::format(const LibrarySpace& space) {
    const Entry called(m_installation.supervisor(), Group::library);
    // Check first: nothing is allocated when one of the datasets is there already.
    auto exists = [&](const std::string& dsname) {
        try {
            m_services.close(m_services.open(dsname));
            return true;
        } catch (const emu::InputError&) {
            return false;
        }
    };
    for (const IndexId index : all_indexes) {
        if (exists(index_dsname(index))) {
            throw emu::InputError(std::string("dataset ") + index_dsname(index) +
                                  " exists already: the libraries are formatted");
        }
    }
    for (const LibraryId library : every_library) {
        if (exists(library_dsname(library))) {
            throw emu::InputError(std::string("dataset ") + library_dsname(library) +
                                  " exists already: the libraries are formatted");
        }
    }
    const emu::dasd::SpaceRequest index_space{.unit = emu::dasd::SpaceUnit::tracks,
                                              .primary = space.index_tracks,
                                              .secondary = space.index_secondary};
    const emu::dasd::SpaceRequest library_space{.unit = emu::dasd::SpaceUnit::tracks,
                                                .primary = space.library_tracks,
                                                .secondary = space.library_secondary};
    for (const IndexId index : all_indexes) {
        m_services.allocate(m_drive, index_dsname(index), index_attributes, index_space);
    }
    for (const LibraryId library : every_library) {
        const auto& attributes = library == LibraryId::seq    ? seq_attributes
                                 : library == LibraryId::xref ? index_attributes
                                                              : item_attributes;
        m_services.allocate(m_drive, library_dsname(library), attributes,
                            library == LibraryId::xref ? index_space : library_space);
    }
    close();
    for (const IndexId index : all_indexes) {
        m_indexes[slot(index)] = m_services.open(index_dsname(index));
    }
    for (const LibraryId library : every_library) {
        m_libraries[static_cast<std::size_t>(library)] = m_services.open(library_dsname(library));
    }
    // Each index, and ANIM.XREF, starts as block 0 with its control row alone.
    auto first_block = [&](emu::DatasetHandle handle, const std::string& short_name) {
        Bytes block(block_bytes, 0);
        const auto row = encode_control_row(ControlRow{.short_name = short_name});
        std::copy(row.begin(), row.end(), block.begin());
        m_services.append_block(handle, block);
        ++m_counters.index_blocks_written;
    };
    for (const IndexId index : all_indexes) {
        first_block(handle(index), index_short_name(index));
    }
    first_block(handle(LibraryId::xref), "XREF");
}

void Libraries::open() {
    const Entry called(m_installation.supervisor(), Group::library);
    close();
    for (const IndexId index : all_indexes) {
        m_indexes[slot(index)] = m_services.open(index_dsname(index));
    }
    for (const LibraryId library : every_library) {
        m_libraries[static_cast<std::size_t>(library)] = m_services.open(library_dsname(library));
    }
    for (const IndexId index : all_indexes) {
        control(index);
    }
    xref_rows();
}

void Libraries::close() {
    const Entry called(m_installation.supervisor(), Group::library);
    for (auto& h : m_indexes) {
        if (h) {
            m_services.close(*h);
            h.reset();
        }
    }
    for (auto& h : m_libraries) {
        if (h) {
            m_services.close(*h);
            h.reset();
        }
    }
}

emu::DatasetHandle Libraries::handle(IndexId index) const {
    const auto& h = m_indexes.at(slot(index));
    if (!h) {
        throw emu::InputError(std::string(index_dsname(index)) +
                              ": the libraries are not open (format or open them first)");
    }
    return *h;
}

emu::DatasetHandle Libraries::handle(LibraryId library) const {
    const auto& h = m_libraries.at(static_cast<std::size_t>(library));
    if (!h) {
        throw emu::InputError(std::string(library_dsname(library)) +
                              ": the libraries are not open (format or open them first)");
    }
    return *h;
}

// --- the indexes ---------------------------------------------------------------------------

void Libraries::read_table_block(emu::DatasetHandle h, std::uint32_t block) {
    ++m_counters.index_blocks_read;
    (void)m_services.read_into(h, block, block_bytes, m_index_buffer);
}

void Libraries::patch_table(emu::DatasetHandle h, std::uint32_t block,
                            std::span<const Patch> patches) {
    // Always on a fresh copy of the block in the buffer, so that no change made since it was
    // last read is written back over; a new block starts cleared.
    const bool exists = block < m_services.blocks(h);
    if (exists) {
        read_table_block(h, block);
    } else {
        m_core.fill(m_index_buffer, block_bytes, 0);
    }
    for (const Patch& patch : patches) {
        m_core.store_bytes(m_index_buffer + patch.offset, patch.row);
    }
    const auto image = m_core.storage().view(m_index_buffer, block_bytes);
    const Bytes bytes(image.begin(), image.end());
    ++m_counters.index_blocks_written;
    if (exists) {
        m_services.write_block(h, block, bytes);
    } else {
        m_services.append_block(h, bytes);
    }
}

void Libraries::walk_rows(emu::DatasetHandle h, const ControlRow& control, const RowVisit& visit) {
    std::uint32_t in_hand = 0;
    for (std::uint32_t r = 1; r < control.rows; ++r) {
        if (r / rows_per_block != in_hand) {
            in_hand = r / rows_per_block;
            read_table_block(h, in_hand);
        }
        m_core.loop_pass();
        if (!visit(m_index_buffer + (r % rows_per_block) * index_row_bytes, r)) {
            return;
        }
    }
}

IndexRow Libraries::decode_row_at(std::uint32_t address, std::uint32_t row) {
    return decode_index_row(row_image(m_core, address), row);
}

ControlRow Libraries::read_control(emu::DatasetHandle h, const std::string& dsname,
                                   const std::string& short_name) {
    read_table_block(h, 0);
    ControlRow control = decode_control_row(row_image(m_core, m_index_buffer), dsname, short_name);
    const std::uint32_t blocks = m_services.blocks(h);
    if (control.rows > blocks * rows_per_block) {
        throw emu::InputError(dsname + " block 0 row 0: rows field " +
                              std::to_string(control.rows) + " is past the index's " +
                              std::to_string(blocks) + " blocks (" +
                              std::to_string(blocks * rows_per_block) + " rows)");
    }
    return control;
}

std::uint32_t Libraries::append_row(emu::DatasetHandle h, ControlRow& control,
                                    const std::array<std::uint8_t, index_row_bytes>& image) {
    const std::uint32_t row = control.rows++;
    const std::uint32_t block = row / rows_per_block;
    const Patch row_patch{(row % rows_per_block) * index_row_bytes, image};
    const Patch control_patch{0, encode_control_row(control)};
    if (block == 0) {
        const std::array<Patch, 2> both{control_patch, row_patch};
        patch_table(h, 0, both);
    } else if (block >= m_services.blocks(h)) {
        // A new block: the row first, then the control row that counts it (a kill between
        // leaves a row beyond the high-water mark, which nothing reads).
        patch_table(h, block, std::span(&row_patch, 1));
        patch_table(h, 0, std::span(&control_patch, 1));
    } else {
        // The control row first: a kill before the row leaves an empty row counted, which a
        // search skips.
        patch_table(h, 0, std::span(&control_patch, 1));
        patch_table(h, block, std::span(&row_patch, 1));
    }
    return row;
}

Libraries::Search Libraries::search(IndexId index, const std::string& name,
                                    const std::string& name2) {
    const std::string dsname = index_dsname(index);
    const auto n1 = field_name(name, dsname, "NAME");
    const auto n2 = field_name(name2, dsname, "NAME2");
    // The twelve bytes of NAME and NAME2 in four registers: C of bytes 0-3, CH of 4-5 and 6-7,
    // C of 8-11, each with its BC; then TM of FLAGS for a free row. A never-written row (NAME
    // X'00') fails the first compare, as a name is never X'00' (c6_name).
    const std::array<std::uint8_t, 12> key = [&] {
        std::array<std::uint8_t, 12> k{};
        std::copy(n1.begin(), n1.end(), k.begin());
        std::copy(n2.begin(), n2.end(), k.begin() + 6);
        return k;
    }();
    const std::uint32_t w0 = get_f(std::span(key).subspan(0));
    const std::uint16_t h4 = get_h(std::span(key).subspan(4));
    const std::uint16_t h6 = get_h(std::span(key).subspan(6));
    const std::uint32_t w8 = get_f(std::span(key).subspan(8));
    Search out;
    const emu::DatasetHandle h = handle(index);
    out.control = read_control(h, dsname, index_short_name(index));
    walk_rows(h, out.control, [&](std::uint32_t at, std::uint32_t r) {
        if (!m_core.equal_u32(at, w0) || !m_core.equal_u16(at + 4, h4) ||
            !m_core.equal_u16(at + 6, h6) || !m_core.equal_u32(at + 8, w8) ||
            m_core.any_bits(at + 13, row_free)) {
            return true;
        }
        out.found = decode_row_at(at, r);
        return false;
    });
    return out;
}

IndexRow Libraries::require(const ItemRef& item, Search* out) {
    Search s = search(item.index, item.name, item.name2);
    if (!s.found) {
        throw emu::InputError(std::string(index_dsname(item.index)) + ": " + item_text(item) +
                              " is not in the index");
    }
    IndexRow row = *s.found;
    if (out != nullptr) {
        *out = std::move(s);
    }
    return row;
}

IndexRow Libraries::read_row(IndexId index, std::uint32_t row) {
    const emu::DatasetHandle h = handle(index);
    if (row / rows_per_block >= m_services.blocks(h)) {
        throw emu::InputError(std::string(index_dsname(index)) + ": row " + std::to_string(row) +
                              " is past the index's " + std::to_string(m_services.blocks(h)) +
                              " blocks");
    }
    read_table_block(h, row / rows_per_block);
    return decode_row_at(m_index_buffer + (row % rows_per_block) * index_row_bytes, row);
}

void Libraries::write_row(IndexId index, const IndexRow& row) {
    const Patch patch{(row.row % rows_per_block) * index_row_bytes, encode_index_row(row)};
    patch_table(handle(index), row.row / rows_per_block, std::span(&patch, 1));
}

void Libraries::write_control(IndexId index, const ControlRow& control) {
    const Patch patch{0, encode_control_row(control)};
    patch_table(handle(index), 0, std::span(&patch, 1));
}

std::uint32_t Libraries::insert_row(IndexId index, Search& s, IndexRow row) {
    const std::string dsname = index_dsname(index);
    if (s.control.free == 0) {
        row.row = append_row(handle(index), s.control, encode_index_row(row));
        return row.row;
    }
    // The free chain's head: the control row first (its new head), then the row itself. A
    // kill between leaves a free row off the chain, never a live row on it.
    const IndexRow head = read_row(index, s.control.free);
    if (!head.free()) {
        throw emu::InputError(dsname + " row " + std::to_string(head.row) +
                              ": on the free chain, but its FLAGS field is not X'80'");
    }
    if (head.addr >= s.control.rows) {
        throw emu::InputError(dsname + " row " + std::to_string(head.row) +
                              ": ADDR field (the next free row) " + std::to_string(head.addr) +
                              " is past the " + std::to_string(s.control.rows) + " rows");
    }
    row.row = head.row;
    s.control.free = head.addr;
    const Patch control_patch{0, encode_control_row(s.control)};
    const Patch row_patch{(row.row % rows_per_block) * index_row_bytes, encode_index_row(row)};
    if (row.row / rows_per_block == 0) {
        const std::array<Patch, 2> both{control_patch, row_patch};
        patch_table(handle(index), 0, both);
    } else {
        patch_table(handle(index), 0, std::span(&control_patch, 1));
        patch_table(handle(index), row.row / rows_per_block, std::span(&row_patch, 1));
    }
    return row.row;
}

std::optional<IndexRow> Libraries::find(IndexId index, const std::string& name,
                                        const std::string& name2) {
    const Entry called(m_installation.supervisor(), Group::library);
    return search(index, name, name2).found;
}

ControlRow Libraries::control(IndexId index) {
    return read_control(handle(index), index_dsname(index), index_short_name(index));
}

std::vector<IndexRow> Libraries::list(IndexId index) {
    const Entry called(m_installation.supervisor(), Group::library);
    const emu::DatasetHandle h = handle(index);
    const ControlRow c = read_control(h, index_dsname(index), index_short_name(index));
    std::vector<IndexRow> out;
    walk_rows(h, c, [&](std::uint32_t at, std::uint32_t r) {
        // A never-written row: NAME X'00' (C of the first word with zero, then CH of the rest).
        if (m_core.equal_u32(at, 0) && m_core.equal_u16(at + 4, 0)) {
            return true;
        }
        if (!m_core.any_bits(at + 13, row_free)) {
            out.push_back(decode_row_at(at, r));
        }
        return true;
    });
    return out;
}

void Libraries::check_replace(const ItemRef& item, const IndexRow& old, Replace replace) {
    if (replace == Replace::no) {
        throw emu::InputError(row_where(item.index, old) + ": " + item_text(item) +
                              " is already in the library (replacing was not asked)");
    }
    if (replace == Replace::if_unused && old.refs > 0) {
        throw ItemInUseError(item, dependants(item), old.refs);
    }
}

std::string Libraries::row_where(IndexId index, const IndexRow& row) const {
    return std::string(index_dsname(index)) + " row " + std::to_string(row.row) + " (" +
           item_text(ItemRef{index, row.name, row.name2}) + ")";
}

// --- the library streams -------------------------------------------------------------------

LibraryId Libraries::library_of(IndexId index, std::uint8_t kind) const {
    switch (index) {
    case IndexId::upic:
        return LibraryId::upic;
    case IndexId::spic:
        return LibraryId::spic;
    case IndexId::seq:
        return LibraryId::seq;
    case IndexId::angt:
        return LibraryId::angt;
    case IndexId::scn:
        return LibraryId::act;
    case IndexId::flm:
        return LibraryId::scnt;
    case IndexId::cc:
        if (kind == 0x01 || kind == 0x02) {
            return LibraryId::tcc; // TCC, ACC
        }
        if (kind == 0x03 || kind == 0x04) {
            return LibraryId::rscc; // RCC, SCC
        }
        throw emu::InputError("ANIM.CC.INDEX: KIND field X'" + std::to_string(kind) +
                              "' is not 1 TCC, 2 ACC, 3 RCC or 4 SCC");
    case IndexId::seqfs:
        break;
    }
    throw emu::InputError("ANIM.SEQFS.INDX has no library of its own: a frame set's item is in "
                          "UPIC.LIB or SPIC.LIB");
}

std::uint32_t Libraries::library_blocks(LibraryId library) const {
    return m_services.blocks(handle(library));
}

void Libraries::check_item(IndexId index, const IndexRow& row, LibraryId library,
                           std::uint32_t addr, std::uint32_t len) {
    m_installation.supervisor().charge(check_item_profile);
    const std::string where = row_where(index, row) + ": ";
    const std::string dsname = library_dsname(library);
    const LibraryAddress at = LibraryAddress::of(addr);
    const std::uint32_t blocks = library_blocks(library);
    if (at.offset >= block_bytes) {
        throw emu::InputError(where + "ADDR field offset " + std::to_string(at.offset) +
                              " is past a 3520-byte block");
    }
    if (at.block >= blocks) {
        throw emu::InputError(where + "ADDR field block " + std::to_string(at.block) +
                              " is past the end of " + dsname + " (" + std::to_string(blocks) +
                              " blocks)");
    }
    if (len == 0) {
        throw emu::InputError(where + "LEN field is 0");
    }
    if (at.position() + len > std::uint64_t{blocks} * block_bytes) {
        throw emu::InputError(where + "LEN field " + std::to_string(len) +
                              " runs past the end of " + dsname + " (to block " +
                              std::to_string((at.position() + len - 1) / block_bytes) + " of " +
                              std::to_string(blocks) + ")");
    }
}

Bytes Libraries::read_library_block(LibraryId library, std::uint32_t block) {
    ++m_counters.library_blocks_read;
    return m_services.read_block(handle(library), block);
}

LibraryAddress Libraries::after(LibraryAddress at, std::uint32_t len) const {
    const std::uint64_t end = at.position() + len;
    if (end / block_bytes > 0xFFFF) {
        throw emu::InputError("an item of " + std::to_string(len) +
                              " bytes would end past block 65535, beyond what ADDR can name");
    }
    return LibraryAddress{static_cast<std::uint16_t>(end / block_bytes),
                          static_cast<std::uint16_t>(end % block_bytes)};
}

Bytes Libraries::read_stream(LibraryId library, LibraryAddress at, std::uint32_t len) {
    Bytes out;
    out.reserve(len);
    const std::uint64_t start = at.position();
    const std::uint64_t end = start + len;
    for (std::uint64_t b = start / block_bytes; b * block_bytes < end; ++b) {
        const Bytes block = read_library_block(library, static_cast<std::uint32_t>(b));
        const std::uint64_t from = std::max(start, b * block_bytes) - b * block_bytes;
        const std::uint64_t to = std::min(end, (b + 1) * block_bytes) - b * block_bytes;
        out.insert(out.end(), block.begin() + static_cast<std::ptrdiff_t>(from),
                   block.begin() + static_cast<std::ptrdiff_t>(to));
    }
    return out;
}

void Libraries::write_stream(LibraryId library, LibraryAddress at, const Bytes& bytes) {
    // Read-modify-write of the blocks the bytes touch: a block is read only when it exists and
    // the bytes cover it in part; new blocks go after the last in one append.
    const emu::DatasetHandle h = handle(library);
    const std::uint32_t blocks = m_services.blocks(h);
    const std::uint64_t start = at.position();
    const std::uint64_t end = start + bytes.size();
    std::vector<Bytes> appended;
    for (std::uint64_t b = start / block_bytes; b * block_bytes < end; ++b) {
        const std::uint64_t from = std::max(start, b * block_bytes);
        const std::uint64_t to = std::min(end, (b + 1) * block_bytes);
        const bool whole = from == b * block_bytes && to == (b + 1) * block_bytes;
        Bytes block = b < blocks && !whole
                          ? read_library_block(library, static_cast<std::uint32_t>(b))
                          : Bytes(block_bytes, 0);
        std::copy(bytes.begin() + static_cast<std::ptrdiff_t>(from - start),
                  bytes.begin() + static_cast<std::ptrdiff_t>(to - start),
                  block.begin() + static_cast<std::ptrdiff_t>(from - b * block_bytes));
        if (b < blocks) {
            ++m_counters.library_blocks_written;
            m_services.write_block(h, static_cast<std::uint32_t>(b), block);
        } else {
            appended.push_back(std::move(block));
        }
    }
    if (!appended.empty()) {
        m_counters.library_blocks_written += appended.size();
        m_services.append_blocks(h, appended);
    }
}

std::uint32_t& Libraries::high_water(ControlRow& control, IndexId index, LibraryId library) {
    const bool second = (index == IndexId::cc && library == LibraryId::rscc) ||
                        (index == IndexId::scn && library == LibraryId::cit);
    return second ? control.high_water2 : control.high_water1;
}

// --- items -----------------------------------------------------------------------------------

IndexRow Libraries::store(const StoreRequest& request, const Bytes& item) {
    const Entry called(m_installation.supervisor(), Group::library);
    const IndexId index = request.index;
    const std::string dsname = index_dsname(index);
    if (index == IndexId::seq || index == IndexId::scn || index == IndexId::seqfs) {
        throw emu::InputError(dsname + ": sequences, scenes and frame sets are filed by "
                                       "store_sequence, store_scene and add_frame_set");
    }
    field_name(request.name, dsname, "NAME");
    field_name(request.name2, dsname, "NAME2");
    if (request.name.empty() && request.name2.empty()) {
        throw emu::InputError(dsname + ": NAME field is blank");
    }
    if (item.empty()) {
        throw emu::InputError(dsname + ": " +
                              item_text(ItemRef{index, request.name, request.name2}) +
                              ": an item of 0 bytes");
    }
    const LibraryId library = library_of(index, request.kind);
    Search s = search(index, request.name, request.name2);
    const auto len = static_cast<std::uint32_t>(item.size());
    IndexRow row{.row = 0,
                 .name = request.name,
                 .name2 = request.name2,
                 .kind = request.kind,
                 .flags = 0,
                 .refs = 0,
                 .addr = 0,
                 .len = len,
                 .specific = request.specific};
    if (s.found) {
        const IndexRow& old = *s.found;
        check_replace(ItemRef{index, old.name, old.name2}, old, request.replace);
        row.row = old.row;
        row.refs = old.refs; // its dependants still depend on it
        const bool in_place =
            !old.on_tape() && len <= old.len && library_of(index, old.kind) == library;
        if (in_place) {
            check_item(index, old, library, old.addr, old.len);
            write_stream(library, LibraryAddress::of(old.addr), item);
            row.addr = old.addr;
            write_row(index, row);
            return row;
        }
    }
    // At the high-water mark: the data, then the control row (the new mark), then the row.
    std::uint32_t& mark = high_water(s.control, index, library);
    const LibraryAddress at = LibraryAddress::of(mark);
    const LibraryAddress end = after(at, len);
    if (at.position() > std::uint64_t{library_blocks(library)} * block_bytes) {
        throw emu::InputError(dsname + " block 0 row 0: the high-water mark of " +
                              library_dsname(library) + " (block " + std::to_string(at.block) +
                              ") is past its end");
    }
    write_stream(library, at, item);
    mark = end.packed();
    row.addr = at.packed();
    if (s.found) {
        write_control(index, s.control);
        write_row(index, row);
    } else {
        row.row = insert_row(index, s, row);
    }
    return row;
}

IndexRow Libraries::item_row(IndexId index, const std::string& name, const std::string& name2,
                             IndexId& item_index) {
    const std::string dsname = index_dsname(index);
    if (index == IndexId::seq || index == IndexId::scn) {
        throw emu::InputError(dsname + ": sequences and scenes are read by fetch_sequence and "
                                       "fetch_scene");
    }
    IndexRow row = require(ItemRef{index, name, name2});
    item_index = index;
    if (index == IndexId::seqfs) {
        // A frame set: the row of its item in the picture index, read directly by number.
        item_index = row.kind == 0x02 ? IndexId::spic : IndexId::upic;
        const IndexRow item = read_row(item_index, row.addr);
        if (row_unused(encode_index_row(item)) || item.free() || item.kind != 0x02) {
            throw emu::InputError(row_where(index, row) + ": ADDR field names row " +
                                  std::to_string(row.addr) + " of " + index_dsname(item_index) +
                                  ", which is not a frame-set item");
        }
        row = item;
    }
    if (row.on_tape()) {
        throw emu::InputError(
            item_text(ItemRef{item_index, row.name, row.name2}) + " IS ON TAPE ANIM" +
            (row.addr >> 16 < 10 ? "0" : "") + std::to_string(row.addr >> 16) + " (FILE " +
            std::to_string(row.addr & 0xFFFF) + ") ONLY: READ IT BACK FROM TAPE FIRST");
    }
    check_item(item_index, row, library_of(item_index, row.kind), row.addr, row.len);
    return row;
}

Bytes Libraries::fetch(IndexId index, const std::string& name, const std::string& name2) {
    const Entry called(m_installation.supervisor(), Group::library);
    IndexId item_index = index;
    const IndexRow row = item_row(index, name, name2, item_index);
    return read_stream(library_of(item_index, row.kind), LibraryAddress::of(row.addr), row.len);
}

Bytes Libraries::fetch_part(IndexId index, const std::string& name, std::uint32_t offset,
                            std::uint32_t length, const std::string& name2) {
    const Entry called(m_installation.supervisor(), Group::library);
    IndexId item_index = index;
    const IndexRow row = item_row(index, name, name2, item_index);
    if (length == 0 || offset > row.len || length > row.len - offset) {
        throw emu::InputError(row_where(item_index, row) + ": " + std::to_string(length) +
                              " bytes from offset " + std::to_string(offset) +
                              " are not inside the item's LEN " + std::to_string(row.len));
    }
    // The part's address: ADDR moved on by the offset (A, then the division by 3520 into block
    // and offset: SRDA, D).
    const std::array<emu::OpCount, 3> address_ops{
        emu::OpCount{emu::Op::A, 1}, emu::OpCount{emu::Op::SRDA, 1}, emu::OpCount{emu::Op::D, 1}};
    m_installation.supervisor().charge(address_ops);
    const std::uint64_t at = LibraryAddress::of(row.addr).position() + offset;
    return read_stream(library_of(item_index, row.kind),
                       LibraryAddress{static_cast<std::uint16_t>(at / block_bytes),
                                      static_cast<std::uint16_t>(at % block_bytes)},
                       length);
}

// --- sequences (section 5; R-Q2) -------------------------------------------------------------

IndexRow Libraries::declare_cyclic(const std::string& name, bool cyclic) {
    const Entry called(m_installation.supervisor(), Group::library);
    Search s = search(IndexId::seq, name, {});
    if (!s.found) {
        throw emu::InputError(std::string(index_dsname(IndexId::seq)) + ": SEQUENCE " + name +
                              " IS NOT IN THE LIBRARY");
    }
    IndexRow row = *s.found;
    // The byte's bit set or cleared (IC, OR or NR, STC) before the row is written back.
    m_installation.supervisor().charge(
        std::vector<emu::OpCount>{{emu::Op::IC, 1}, {emu::Op::OR, 1}, {emu::Op::STC, 1}});
    row.specific[seq_motion_byte] =
        static_cast<std::uint8_t>(cyclic ? row.specific[seq_motion_byte] | seq_cyclic
                                         : row.specific[seq_motion_byte] & ~seq_cyclic);
    write_row(IndexId::seq, row);
    return row;
}

IndexRow Libraries::store_sequence(const std::string& name, std::uint8_t code,
                                   const std::vector<Bytes>& rows, std::uint16_t frames,
                                   Replace replace) {
    const Entry called(m_installation.supervisor(), Group::library);
    const std::string dsname = index_dsname(IndexId::seq);
    const auto c6 = field_name(name, dsname, "NAME");
    const std::string what = "sequence " + name + ": ";
    if (code < 0x01 || code > 0x0F) {
        throw emu::InputError(dsname + ": " + what + "CODE field X'" + std::to_string(code) +
                              "' is not a sequence code (X'01'-X'0F')");
    }
    if (rows.empty() || rows.size() > seq_max_rows) {
        throw emu::InputError(dsname + ": " + what + std::to_string(rows.size()) +
                              " rows; an entry has 1 to 3");
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::string at = "ANIM.SEQ.LIB: " + what + "row " + std::to_string(i + 1) + ": ";
        if (rows[i].size() != seq_row_bytes) {
            throw emu::InputError(at + std::to_string(rows[i].size()) + " bytes, not 20");
        }
        if (i == 0 && !std::equal(c6.begin(), c6.end(), rows[i].begin())) {
            throw emu::InputError(at + "NAME field is not " + name);
        }
        if (i == 0 && rows[i][6] != code) {
            throw emu::InputError(at + "CODE field differs from the code given");
        }
        if (i > 0 && (rows[i][0] != 0xFF || rows[i][1] != i)) {
            throw emu::InputError(at + "not a continuation row (X'FF', ORD " + std::to_string(i) +
                                  ")");
        }
    }
    Search s = search(IndexId::seq, name, {});
    const auto k = static_cast<std::uint32_t>(rows.size());
    IndexRow row{.row = 0, .name = name, .name2 = {}, .kind = code, .len = k};
    put_h(row.specific, frames);
    auto put_entry = [&](std::uint32_t first, std::uint32_t clear_to) {
        const std::uint32_t block = first / seq_rows_per_block;
        Bytes bytes = block < library_blocks(LibraryId::seq)
                          ? read_library_block(LibraryId::seq, block)
                          : Bytes(block_bytes, 0);
        for (std::uint32_t i = 0; i < clear_to; ++i) {
            const auto at = ((first + i) % seq_rows_per_block) * seq_row_bytes;
            std::fill_n(bytes.begin() + at, seq_row_bytes, 0);
            if (i < k) {
                std::copy(rows[i].begin(), rows[i].end(), bytes.begin() + at);
            }
        }
        write_stream(LibraryId::seq, LibraryAddress{static_cast<std::uint16_t>(block), 0}, bytes);
    };
    if (s.found) {
        const IndexRow& old = *s.found;
        check_replace(ItemRef{IndexId::seq, old.name, old.name2}, old, replace);
        row.row = old.row;
        row.refs = old.refs;
        // The user's declaration outlives a new entry of the same name (CONVERT's rewrite).
        row.specific[seq_motion_byte] = old.specific[seq_motion_byte];
        if (k <= old.len) {
            fetch_sequence(name); // checks the old entry's place
            row.addr = old.addr;
            put_entry(old.addr, old.len); // rows left over become free rows
            write_row(IndexId::seq, row);
            return row;
        }
    }
    // At the high-water row, or the next block's first row when the entry would straddle.
    std::uint32_t first = s.control.high_water1;
    if (first % seq_rows_per_block + k > seq_rows_per_block) {
        first = (first / seq_rows_per_block + 1) * seq_rows_per_block;
    }
    if (first / seq_rows_per_block > library_blocks(LibraryId::seq)) {
        throw emu::InputError(dsname + " block 0 row 0: the high-water row of ANIM.SEQ.LIB (" +
                              std::to_string(s.control.high_water1) + ") is past its end");
    }
    put_entry(first, k);
    s.control.high_water1 = first + k;
    row.addr = first;
    if (s.found) {
        write_control(IndexId::seq, s.control);
        write_row(IndexId::seq, row);
    } else {
        row.row = insert_row(IndexId::seq, s, row);
    }
    return row;
}

std::vector<Bytes> Libraries::fetch_sequence(const std::string& name) {
    const Entry called(m_installation.supervisor(), Group::library);
    const IndexRow row = require(ItemRef{IndexId::seq, name, {}});
    const std::string where = row_where(IndexId::seq, row) + ": ";
    if (row.len < 1 || row.len > seq_max_rows) {
        throw emu::InputError(where + "LEN field " + std::to_string(row.len) +
                              " is not 1 to 3 rows");
    }
    if (row.addr % seq_rows_per_block + row.len > seq_rows_per_block) {
        throw emu::InputError(where + "ADDR field row " + std::to_string(row.addr) + " and LEN " +
                              std::to_string(row.len) + " straddle a block of ANIM.SEQ.LIB");
    }
    const std::uint32_t block = row.addr / seq_rows_per_block;
    if (block >= library_blocks(LibraryId::seq)) {
        throw emu::InputError(where + "ADDR field row " + std::to_string(row.addr) +
                              " is past the end of ANIM.SEQ.LIB (" +
                              std::to_string(library_blocks(LibraryId::seq)) + " blocks)");
    }
    const Bytes bytes = read_library_block(LibraryId::seq, block);
    std::vector<Bytes> out;
    for (std::uint32_t i = 0; i < row.len; ++i) {
        const auto at = ((row.addr + i) % seq_rows_per_block) * seq_row_bytes;
        out.emplace_back(bytes.begin() + at, bytes.begin() + at + seq_row_bytes);
    }
    const auto c6 = field_name(name, index_dsname(IndexId::seq), "NAME");
    if (!std::equal(c6.begin(), c6.end(), out[0].begin())) {
        throw emu::InputError("ANIM.SEQ.LIB row " + std::to_string(row.addr) + ": NAME field is '" +
                              c6_text(std::span(out[0]).subspan(0, 6)) + "', but " + where +
                              "points there for " + name);
    }
    return out;
}

// --- scenes (section 10) and frame sets (section 6) ------------------------------------------

IndexRow Libraries::store_scene(const std::string& name, const SceneTables& tables,
                                Replace replace) {
    const Entry called(m_installation.supervisor(), Group::library);
    const std::string dsname = index_dsname(IndexId::scn);
    field_name(name, dsname, "NAME");
    const std::uint16_t act_nu = check_scene_table(tables.activities, "activity", name);
    const std::uint16_t cam_nu = check_scene_table(tables.cameras, "camera", name);
    Search s = search(IndexId::scn, name, {});
    IndexRow row{.row = 0, .name = name, .name2 = {}, .kind = 0x01};
    put_h(std::span(row.specific).subspan(0, 2), act_nu);
    put_h(std::span(row.specific).subspan(2, 2), cam_nu);
    put_f(std::span(row.specific).subspan(4, 4), tables.codes);
    std::optional<IndexRow> old = s.found;
    if (old) {
        check_replace(ItemRef{IndexId::scn, old->name, old->name2}, *old, replace);
    }
    bool marks_moved = false;
    // Each table in place when it is no longer than the one it replaces, else at its mark.
    auto place = [&](LibraryId library, const Bytes& table, std::optional<std::uint32_t> old_addr,
                     std::uint32_t old_len) {
        if (old_addr && table.size() <= old_len) {
            check_item(IndexId::scn, *old, library, *old_addr, old_len);
            write_stream(library, LibraryAddress::of(*old_addr), table);
            return *old_addr;
        }
        std::uint32_t& mark = high_water(s.control, IndexId::scn, library);
        const LibraryAddress at = LibraryAddress::of(mark);
        const LibraryAddress end = after(at, static_cast<std::uint32_t>(table.size()));
        write_stream(library, at, table);
        mark = end.packed();
        marks_moved = true;
        return at.packed();
    };
    std::optional<std::uint32_t> old_act, old_cit;
    std::uint32_t old_act_len = 0, old_cit_len = 0;
    if (old) {
        old_act = old->addr;
        old_cit = old->len;
        old_act_len = scene_table_bytes(get_h(std::span(old->specific).subspan(0, 2)));
        old_cit_len = scene_table_bytes(get_h(std::span(old->specific).subspan(2, 2)));
        row.row = old->row;
        row.refs = old->refs;
    }
    row.addr = place(LibraryId::act, tables.activities, old_act, old_act_len);
    row.len = place(LibraryId::cit, tables.cameras, old_cit, old_cit_len);
    if (old) {
        if (marks_moved) {
            write_control(IndexId::scn, s.control);
        }
        write_row(IndexId::scn, row);
    } else {
        row.row = insert_row(IndexId::scn, s, row);
    }
    return row;
}

SceneTables Libraries::fetch_scene(const std::string& name) {
    const Entry called(m_installation.supervisor(), Group::library);
    const IndexRow row = require(ItemRef{IndexId::scn, name, {}});
    const std::uint32_t act_len = scene_table_bytes(get_h(std::span(row.specific).subspan(0, 2)));
    const std::uint32_t cit_len = scene_table_bytes(get_h(std::span(row.specific).subspan(2, 2)));
    check_item(IndexId::scn, row, LibraryId::act, row.addr, act_len);
    check_item(IndexId::scn, row, LibraryId::cit, row.len, cit_len);
    SceneTables out;
    out.activities = read_stream(LibraryId::act, LibraryAddress::of(row.addr), act_len);
    out.cameras = read_stream(LibraryId::cit, LibraryAddress::of(row.len), cit_len);
    out.codes = get_f(std::span(row.specific).subspan(4, 4));
    return out;
}

IndexRow Libraries::add_frame_set(const std::string& name, const std::string& base_spic,
                                  bool structured) {
    const Entry called(m_installation.supervisor(), Group::library);
    const IndexId picture = structured ? IndexId::spic : IndexId::upic;
    const IndexRow item = require(ItemRef{picture, name, {}});
    if (item.kind != 0x02) {
        throw emu::InputError(row_where(picture, item) + ": KIND field is X'0" +
                              std::to_string(item.kind) + "', not X'02' (a frame-set item)");
    }
    field_name(base_spic, index_dsname(IndexId::seqfs), "NAME2");
    Search s = search(IndexId::seqfs, name, base_spic);
    if (s.found) {
        throw emu::InputError(row_where(IndexId::seqfs, *s.found) + ": frame set " + name +
                              " is already in the index");
    }
    IndexRow row{.row = 0,
                 .name = name,
                 .name2 = base_spic,
                 .kind = static_cast<std::uint8_t>(structured ? 0x02 : 0x01),
                 .addr = item.row,
                 .len = item.len};
    std::copy_n(item.specific.begin(), 2, row.specific.begin()); // H NF
    row.row = insert_row(IndexId::seqfs, s, row);
    add_reference(ItemRef{picture, name, {}}, ItemRef{IndexId::seqfs, name, base_spic});
    return row;
}

} // namespace anim
