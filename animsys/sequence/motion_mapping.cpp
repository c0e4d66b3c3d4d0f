// Motion mapping by sub-picture names; see motion_mapping.h.
#include "animsys/sequence/motion_mapping.h"

#include "animsys/core/angle_table.h"
#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/sequence_table.h"
#include "animsys/core/spic_array.h"
#include "emulator/core/error.h"

#include <algorithm>

namespace anim {

namespace {

SequenceEntry entry_of(emu::Supervisor& supervisor, Libraries& libraries, std::string_view name) {
    const std::vector<Bytes> rows = libraries.fetch_sequence(std::string(name));
    std::vector<std::uint8_t> bytes;
    for (const Bytes& row : rows) {
        bytes.insert(bytes.end(), row.begin(), row.end());
    }
    charges::sequence_decode(supervisor, bytes.size() / sequence_row_bytes);
    return decode(bytes);
}

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) {
        text += (text.empty() ? "" : ", ") + n;
    }
    return text.empty() ? "NONE" : text;
}

} // namespace

std::string MotionMapping::text() const {
    return "SEQUENCE " + sequence + " = SPST " + target_spic + " + " + angle_table + " (" +
           std::to_string(frames) + " FRAMES), MAPPED FROM " + source +
           "\n  ROWS MATCHED: " + joined(matched) + "\n  ROWS NAMING NOTHING IN " + target_spic +
           " (IGNORED): " + joined(unmatched_rows) + "\n  NODES OF " + target_spic +
           " NO ROW MOVES: " + joined(unmoved_nodes) + "\n";
}

namespace {

[[noreturn]] void refuse(const MotionMapping& m, const std::string& why) {
    throw emu::InputError("MAP " + m.source + " ONTO " + m.target_spic + ": " + why);
}

// The names, the source (an SPST or SPSB: its angle table), the new name and the target SPIC
// checked before anything is read into core. Returns the source's entry.
SequenceEntry checked_source(ArrayArea& area, Libraries& libraries, MotionMapping& m) {
    for (const std::string& name : {m.source, m.target_spic, m.sequence}) {
        try {
            (void)c6_name(name);
        } catch (const ArrayError& e) {
            refuse(m, e.what());
        }
    }
    const auto source_row = libraries.find(IndexId::seq, m.source);
    if (!source_row) {
        refuse(m, "SEQUENCE " + m.source + " IS NOT IN THE LIBRARY");
    }
    if (libraries.find(IndexId::seq, m.sequence)) {
        refuse(m, "SEQUENCE " + m.sequence + " IS ALREADY IN THE LIBRARY");
    }
    const SequenceEntry from = entry_of(area.supervisor(), libraries, m.source);
    int angle_slot = 0;
    if (from.code == SequenceCode::SPST) {
        angle_slot = 2;
    } else if (from.code == SequenceCode::SPSB) {
        angle_slot = 3;
    } else {
        refuse(m, "SEQUENCE " + m.source + " IS " + std::string(sequence_mnemonic(from.code)) +
                      ", WITH NO ANGLE TABLE TO MAP; MEASURE ONE FROM IT FIRST (R-Q5)");
    }
    m.angle_table = from.name_at(angle_slot);
    m.frames = static_cast<std::uint16_t>(source_row->specific[0] << 8 | source_row->specific[1]);
    const auto spic_row = libraries.find(IndexId::spic, m.target_spic);
    if (!spic_row || spic_row->kind != 0x01) {
        refuse(m, "SPIC " + m.target_spic + " IS NOT IN THE LIBRARY");
    }
    return from;
}

// The SPIC's sub-picture names, read in core; the arrays are freed again whatever happens.
std::vector<std::string> node_names(ArrayArea& area, Libraries& libraries,
                                    const std::string& name) {
    std::vector<std::string> nodes;
    SpicArray spic = SpicArray::load(area, name, libraries.fetch(IndexId::spic, name));
    struct Freed {
        SpicArray& spic;
        ~Freed() { spic.free_arrays(); }
    } freed{spic};
    const std::vector<SpicNode> all = spic.nodes();
    for (const SpicNode& n : all) {
        if (n.kind == SpicRowKind::upic || n.kind == SpicRowKind::frame_set) {
            nodes.push_back(n.name);
        }
    }
    charges::rows_listed(area.supervisor(), all.size(), nodes.size());
    return nodes;
}

// The angle table's segment rows, read in core and freed again.
std::vector<std::string> segment_names(ArrayArea& area, Libraries& libraries,
                                       const std::string& name) {
    std::vector<std::string> rows;
    AngleTable table = AngleTable::load(area, name, libraries.fetch(IndexId::angt, name));
    struct Freed {
        ArrayArea& area;
        ArrayHandle handle;
        ~Freed() { area.free(handle); }
    } freed{area, table.handle()};
    for (int r = 1; r <= table.rows_used(); ++r) {
        if (table.row_kind(r) == AngleRowKind::segment) {
            rows.push_back(table.name(r));
        }
    }
    charges::rows_listed(area.supervisor(), static_cast<std::uint64_t>(table.rows_used()),
                         rows.size());
    return rows;
}

// The names compared by a search of `list` for `name` that stops at the first equal one.
std::uint64_t compared(const std::vector<std::string>& list, const std::string& name) {
    const auto at = std::find(list.begin(), list.end(), name);
    return static_cast<std::uint64_t>(at - list.begin()) + (at == list.end() ? 0 : 1);
}

void match(emu::Supervisor& supervisor, MotionMapping& m, const std::vector<std::string>& nodes,
           const std::vector<std::string>& rows) {
    std::uint64_t names = 0;
    for (const std::string& row : rows) {
        names += compared(nodes, row);
        (std::find(nodes.begin(), nodes.end(), row) != nodes.end() ? m.matched : m.unmatched_rows)
            .push_back(row);
    }
    for (const std::string& node : nodes) {
        names += compared(rows, node);
        if (std::find(rows.begin(), rows.end(), node) != rows.end()) {
            continue;
        }
        names += compared(m.unmoved_nodes, node);
        if (std::find(m.unmoved_nodes.begin(), m.unmoved_nodes.end(), node) ==
            m.unmoved_nodes.end()) {
            m.unmoved_nodes.push_back(node);
        }
    }
    charges::names_compared(supervisor, names);
    if (m.matched.empty()) {
        refuse(m, "NO ROW OF ANGLE TABLE " + m.angle_table + " NAMES A SUB-PICTURE OF " +
                      m.target_spic);
    }
}

// The new SPST filed, its references raised first.
void file_mapping(ArrayArea& area, Libraries& libraries, const MotionMapping& m,
                  const SequenceEntry& from) {
    const SequenceEntry made =
        SequenceEntry::spst(m.sequence, m.target_spic, m.angle_table, from.p);
    // The entry made in core (a sequence table's rows) and filed from there.
    const std::vector<Bytes> entry_rows = rows_made_in_core(area, made);
    // The references first, so that a kill before the entry is filed leaves counts too high,
    // never too low (layouts.md section 16); a failed filing takes them back.
    const ItemRef referrer{IndexId::seq, m.sequence, ""};
    libraries.add_reference({IndexId::spic, m.target_spic, ""}, referrer, false);
    libraries.add_reference({IndexId::angt, m.angle_table, ""}, referrer, false);
    try {
        libraries.store_sequence(m.sequence, static_cast<std::uint8_t>(made.code), entry_rows,
                                 m.frames);
    } catch (...) {
        libraries.drop_reference({IndexId::angt, m.angle_table, ""}, referrer);
        libraries.drop_reference({IndexId::spic, m.target_spic, ""}, referrer);
        throw;
    }
}

} // namespace

MotionMapping map_motion(ArrayArea& area, Libraries& libraries, std::string_view source,
                         std::string_view target_spic, std::string_view new_name) {
    const Entry called(area, Group::mapping);
    MotionMapping m;
    m.source = std::string(source);
    m.target_spic = std::string(target_spic);
    m.sequence = std::string(new_name);
    const SequenceEntry from = checked_source(area, libraries, m);
    const std::vector<std::string> nodes = node_names(area, libraries, m.target_spic);
    const std::vector<std::string> rows = segment_names(area, libraries, m.angle_table);
    match(area.supervisor(), m, nodes, rows);
    file_mapping(area, libraries, m, from);
    return m;
}

} // namespace anim
