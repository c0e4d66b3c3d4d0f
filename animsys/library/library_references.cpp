// Reference counts and what they protect: R-S7 ("if three sequences all use SPIC=MAN then the
// counter is set to 3", l. 2377-2379; deletion refused while it is above 0, "DON'T MODIFY",
// l. 2384; COPY then modify) and R-F4 (the halfword REFS of every index row, l. 4057-4061).
// REFS is the thesis's count; ANIM.XREF (the project's addition, index_rows.h) names who holds
// each reference, so that a refusal can name the dependants. Write order: REFS goes up before
// the XREF row is written and down after it is freed, so that a kill between can only leave a
// count too high (a refusal too many), never an item deletable while something uses it.
#include "animsys/core/routines.h"
#include "animsys/library/libraries.h"

#include <algorithm>

namespace anim {

std::vector<XrefRow> Libraries::xref_rows() {
    const emu::DatasetHandle h = handle(LibraryId::xref);
    const ControlRow c = read_control(h, "ANIM.XREF", "XREF");
    std::vector<XrefRow> out;
    walk_rows(h, c, [&](std::uint32_t at, std::uint32_t r) {
        // A never-written row: referee index X'00' (CLI and its BC).
        if (m_core.equal_u8(at, 0)) {
            return true;
        }
        // The row's fields are on byte boundaries only (index_rows.h), so IC a byte: bytes 0-26.
        std::array<std::uint8_t, index_row_bytes> bytes{};
        for (std::uint32_t i = 0; i < 27; ++i) {
            bytes[i] = m_core.load_u8(at + i);
        }
        XrefRow row = decode_xref_row(bytes, r);
        if (bytes[0] > 8 || bytes[13] < 1 || bytes[13] > 8) {
            throw emu::InputError("ANIM.XREF row " + std::to_string(r) +
                                  ": an index code field is not 1-8");
        }
        out.push_back(std::move(row));
        return true;
    });
    return out;
}

void Libraries::charge_item_compare() {
    // An item (index code and the two C6 names, 13 bytes) against another, both in the program's
    // fields on word boundaries: CLI of the code, C of the names' three words and CH of the last
    // halfword, with their BCs (docs/cost-model.md, "Charged by hand").
    static constexpr std::array<emu::OpCount, 4> compare{
        emu::OpCount{emu::Op::CLI, 1}, emu::OpCount{emu::Op::C, 3}, emu::OpCount{emu::Op::CH, 1},
        emu::OpCount{emu::Op::BC_not_taken, 5}};
    m_installation.supervisor().charge(compare);
}

void Libraries::put_xref_row(const XrefRow& row, std::optional<std::uint32_t> reuse) {
    const emu::DatasetHandle h = handle(LibraryId::xref);
    if (reuse) {
        const Patch patch{(*reuse % rows_per_block) * index_row_bytes, encode_xref_row(row)};
        patch_table(h, *reuse / rows_per_block, std::span(&patch, 1));
        return;
    }
    ControlRow c = read_control(h, "ANIM.XREF", "XREF");
    append_row(h, c, encode_xref_row(row));
}

void Libraries::change_refs(const ItemRef& item, int delta) {
    IndexRow row = require(item);
    const int refs = int{row.refs} + delta;
    if (refs < 0 || refs > 0xFFFF) {
        throw emu::InputError(row_where(item.index, row) + ": REFS field " +
                              std::to_string(row.refs) + " cannot change by " +
                              std::to_string(delta));
    }
    // LH of REFS, AH of the change, CH against 0 and 32767 with their BCs, STH back.
    static constexpr std::array<emu::OpCount, 5> count_ops{
        emu::OpCount{emu::Op::LH, 1}, emu::OpCount{emu::Op::AH, 1}, emu::OpCount{emu::Op::CH, 2},
        emu::OpCount{emu::Op::BC_not_taken, 2}, emu::OpCount{emu::Op::STH, 1}};
    m_installation.supervisor().charge(count_ops);
    row.refs = static_cast<std::uint16_t>(refs);
    write_row(item.index, row);
}

void Libraries::add_reference(const ItemRef& referee, const ItemRef& referrer,
                              bool referrer_filed) {
    const Entry called(m_installation.supervisor(), Group::library);
    if (referee == referrer) {
        throw emu::InputError(item_text(referee) + " cannot refer to itself");
    }
    const IndexRow used = require(referee);
    if (referrer_filed) {
        require(referrer);
    }
    const std::vector<XrefRow> rows = xref_rows();
    std::optional<std::uint32_t> reuse;
    for (const XrefRow& row : rows) {
        charge_item_compare();
        if ((row.flags & row_free) != 0) {
            reuse = reuse ? reuse : row.row;
        } else if (row.referee == referee && row.referrer == referrer) {
            throw emu::InputError("ANIM.XREF row " + std::to_string(row.row) + ": " +
                                  item_text(referrer) + " already refers to " + item_text(referee) +
                                  " (one count for each referring item)");
        }
    }
    if (used.refs >= 0x7FFF) { // a halfword, two's complement (layouts.md section 0)
        throw emu::InputError(row_where(referee.index, used) + ": REFS field is at 32767");
    }
    change_refs(referee, +1);
    put_xref_row(XrefRow{.row = 0, .referee = referee, .referrer = referrer, .flags = 0}, reuse);
}

void Libraries::drop_reference(const ItemRef& referee, const ItemRef& referrer) {
    const Entry called(m_installation.supervisor(), Group::library);
    const std::vector<XrefRow> rows = xref_rows();
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const XrefRow& row) {
        charge_item_compare();
        return (row.flags & row_free) == 0 && row.referee == referee && row.referrer == referrer;
    });
    if (it == rows.end()) {
        throw emu::InputError("ANIM.XREF: " + item_text(referrer) + " does not refer to " +
                              item_text(referee));
    }
    const IndexRow used = require(referee);
    if (used.refs == 0) {
        throw emu::InputError(row_where(referee.index, used) +
                              ": REFS field is 0, but ANIM.XREF row " + std::to_string(it->row) +
                              " names " + item_text(referrer));
    }
    XrefRow freed = *it;
    freed.flags = row_free;
    put_xref_row(freed, freed.row);
    change_refs(referee, -1);
}

std::vector<ItemRef> Libraries::dependants(const ItemRef& item) {
    const Entry called(m_installation.supervisor(), Group::library);
    std::vector<ItemRef> out;
    for (const XrefRow& row : xref_rows()) {
        charge_item_compare();
        if ((row.flags & row_free) == 0 && row.referee == item) {
            out.push_back(row.referrer);
        }
    }
    return out;
}

void Libraries::release_space(IndexId index, const IndexRow& row) {
    // Space in the middle of a library stays dead until a reorganisation (section 12); an
    // item that ends at the high-water mark gives its space back at once.
    if (index == IndexId::seqfs || row.on_tape()) {
        return;
    }
    ControlRow c = control(index);
    bool changed = false;
    auto give_back = [&](LibraryId library, std::uint32_t addr, std::uint32_t len) {
        std::uint32_t& mark = high_water(c, index, library);
        if (after(LibraryAddress::of(addr), len).packed() == mark) {
            mark = addr;
            changed = true;
        }
    };
    if (index == IndexId::seq) {
        if (row.addr + row.len == c.high_water1) {
            c.high_water1 = row.addr;
            changed = true;
        }
    } else if (index == IndexId::scn) {
        give_back(LibraryId::act, row.addr, 8 + 52 * std::uint32_t{get_h(row.specific)});
        give_back(LibraryId::cit, row.len,
                  8 + 52 * std::uint32_t{get_h(std::span(row.specific).subspan(2))});
    } else {
        give_back(library_of(index, row.kind), row.addr, row.len);
    }
    if (changed) {
        write_control(index, c);
    }
}

std::vector<ItemRef> Libraries::references_of(const ItemRef& item) {
    const Entry called(m_installation.supervisor(), Group::library);
    std::vector<ItemRef> out;
    for (const XrefRow& x : xref_rows()) {
        charge_item_compare();
        if ((x.flags & row_free) == 0 && x.referrer == item) {
            out.push_back(x.referee);
        }
    }
    return out;
}

void Libraries::remove(const ItemRef& item) {
    const Entry called(m_installation.supervisor(), Group::library);
    const IndexRow row = require(item);
    if (row.refs > 0) {
        throw ItemInUseError(item, dependants(item), row.refs);
    }
    // What the item itself uses is let go first.
    for (const XrefRow& x : xref_rows()) {
        charge_item_compare();
        if ((x.flags & row_free) == 0 && x.referrer == item) {
            drop_reference(x.referee, item);
        }
    }
    // The row onto the free chain: the row first (X'80', ADDR = the old head), then the
    // control row naming it. A kill between leaves a free row off the chain.
    Search s;
    IndexRow freed = require(item, &s);
    const IndexRow old = freed;
    freed.flags = row_free;
    freed.refs = 0;
    freed.addr = s.control.free;
    write_row(item.index, freed);
    s.control.free = freed.row;
    write_control(item.index, s.control);
    release_space(item.index, old);
    if (item.index == IndexId::seq && !old.on_tape() && old.len >= 1 && old.len <= seq_max_rows &&
        old.addr / seq_rows_per_block < library_blocks(LibraryId::seq)) {
        // The entry's rows become free rows (NAME X'00').
        const std::uint32_t block = old.addr / seq_rows_per_block;
        Bytes bytes = read_library_block(LibraryId::seq, block);
        const auto at = (old.addr % seq_rows_per_block) * seq_row_bytes;
        std::fill_n(bytes.begin() + at,
                    std::min<std::uint32_t>(old.len * seq_row_bytes, block_bytes - at), 0);
        write_stream(LibraryId::seq, LibraryAddress{static_cast<std::uint16_t>(block), 0}, bytes);
    }
}

IndexRow Libraries::copy(const ItemRef& from, const std::string& name, const std::string& name2) {
    const Entry called(m_installation.supervisor(), Group::library);
    const IndexRow row = require(from);
    if (row.on_tape()) {
        throw emu::InputError(row_where(from.index, row) + ": " + item_text(from) +
                              " is on tape only: read it back before copying it");
    }
    const ItemRef to{from.index, name, name2};
    IndexRow made;
    switch (from.index) {
    case IndexId::seq: {
        std::vector<Bytes> rows = fetch_sequence(from.name);
        const auto c6 = field_name(name, index_dsname(IndexId::seq), "NAME");
        std::copy(c6.begin(), c6.end(), rows[0].begin());
        made = store_sequence(name, row.kind, rows, get_h(row.specific));
        break;
    }
    case IndexId::scn:
        made = store_scene(name, fetch_scene(from.name));
        break;
    case IndexId::seqfs:
        throw emu::InputError(row_where(from.index, row) +
                              ": a frame set is copied by copying its picture item");
    default: {
        const Bytes item = fetch(from.index, from.name, from.name2);
        // The item moved from the input buffer to the output buffer: the word loop when its
        // place in both blocks is the same modulo four, a byte loop otherwise (no MVC).
        made = store(StoreRequest{.index = from.index,
                                  .kind = row.kind,
                                  .name = name,
                                  .name2 = name2,
                                  .specific = row.specific,
                                  .replace = Replace::no},
                     item);
        m_core.charge_move(static_cast<std::uint32_t>(item.size()),
                           LibraryAddress::of(row.addr).offset % 4 ==
                               LibraryAddress::of(made.addr).offset % 4);
        break;
    }
    }
    // The copy uses what the original uses (sharing, R-S10).
    for (const XrefRow& x : xref_rows()) {
        charge_item_compare();
        if ((x.flags & row_free) == 0 && x.referrer == from) {
            add_reference(x.referee, to);
        }
    }
    return *find(to.index, to.name, to.name2);
}

} // namespace anim
