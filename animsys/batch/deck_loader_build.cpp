// Phase 2 of the R-I6 LOAD job (deck_loader.h): each item of a parsed deck (docs/batch-input.md)
// built in emulated core through its view (docs/layouts.md sections 2-10: UpicArray, SpicArray,
// AngleTable, SequenceTable, ActivityTable, CameraTable, ControlPathCurve, RotationScaleCurve,
// FilmTable), values rounded to short HFP as the views store card input (section 0). The
// library form is taken from those arrays only when the item is filed (library_form). What the
// views do not charge themselves is charged here (deck_loader_charges.h). This file sees only
// animsys/core; the libraries are deck_loader.cpp's, since film_table.h and index_rows.h each
// define anim::LibraryAddress.
#include "animsys/batch/deck_loader.h"
#include "animsys/batch/deck_loader_charges.h"
#include "animsys/batch/deck_sequences.h"
#include "animsys/core/activity_table.h"
#include "animsys/core/angle_table.h"
#include "animsys/core/control_curve.h"
#include "animsys/core/core_charges.h"
#include "animsys/core/film_table.h"
#include "animsys/core/sequence_table.h"
#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "emulator/core/error.h"

#include <algorithm>
#include <map>

namespace anim::batch::detail {

namespace {

// The name the in-core sequence table is created under when none is in core (project's choice).
constexpr const char* sequence_table_name = "SEQTAB";

void put_h(std::array<std::uint8_t, 8>& specific, int offset, int value) {
    specific[static_cast<std::size_t>(offset)] = static_cast<std::uint8_t>(value >> 8 & 0xFF);
    specific[static_cast<std::size_t>(offset) + 1] = static_cast<std::uint8_t>(value & 0xFF);
}

std::uint16_t h_at(std::span<const std::uint8_t> bytes, std::size_t offset) {
    return get_u16(bytes, offset);
}

anim::Envelope envelope_of(const Envelope& e) {
    return {e.dx.value, e.dy.value, e.dtheta.value, e.scale.value};
}

anim::Continuation continuation_of(const ContinuationData& c) {
    anim::Continuation out;
    if (c.mask) {
        out.mask = anim::PicName{c.mask->a, c.mask->b};
    }
    out.tcc = c.tcc;
    out.rcc = c.rcc;
    out.scc = c.scc;
    out.acc = c.acc;
    out.tie_down_x = c.td_x ? c.td_x->value : 0.0;
    out.tie_down_y = c.td_y ? c.td_y->value : 0.0;
    return out;
}

} // namespace

ArrayHandle Builder::track(ArrayHandle handle) {
    m_allocated.push_back(handle);
    return handle;
}

Built Builder::upic(const UpicItem& item) {
    // The estimates never lie below the cards (the parser checks), so no row grows here.
    anim::UpicArray u = anim::UpicArray::create(
        m_area, item.a, item.b, static_cast<std::uint16_t>(item.points_estimate),
        static_cast<std::uint16_t>(std::max(item.hinges_estimate, 1)));
    track(u.handle());
    for (std::size_t k = 0; k < item.hinges.size(); ++k) {
        const UpicHinge& h = item.hinges[k];
        const anim::UpicPoint p{.x = h.x.value,
                                .y = h.y.value,
                                .intensity = static_cast<std::int16_t>(h.visible ? 1 : 0)};
        if (k == 0) {
            // set_point charges nothing of its own: the pivot's row stored as add_hinge's is.
            charges::row_store(m_area, upic_row_bytes);
            u.set_point(anim::UpicArray::pivot_row, p);
        } else {
            (void)u.add_hinge(p);
        }
    }
    for (const UpicPoint& point : item.points) {
        (void)u.add_point(anim::UpicPoint{.x = point.x.value,
                                          .y = point.y.value,
                                          .intensity = static_cast<std::int16_t>(point.intensity)});
    }
    Built out;
    out.arrays.push_back({ArrayKind::upic, u.handle()});
    return out;
}

Built Builder::spic(const SpicItem& item) {
    anim::SpicArray s =
        anim::SpicArray::create(m_area, item.name, static_cast<std::uint16_t>(item.rows_estimate));
    track(s.handle());
    std::map<std::string, int> row_of; // node and label names -> their rows
    for (std::size_t k = 0; k < item.nodes.size(); ++k) {
        const SpicNode& node = item.nodes[k];
        const std::string a = node.a == item.name ? std::string{} : node.a;
        if (k == 0) {
            if (node.is_label) {
                throw emu::InputError("NODE " + node.b +
                                      ": THE PRINCIPAL NODE MUST BE A UPIC, NOT A LABEL");
            }
            s.set_principal(node.b, a);
            row_of[node.b] = anim::SpicArray::principal_row;
            continue;
        }
        // The father's row: the nodes so far searched by name, up to it (the parser admits
        // earlier fathers only).
        const auto up = std::find_if(item.nodes.begin(), item.nodes.begin() + k,
                                     [&](const SpicNode& n) { return n.b == node.father; });
        charges::names_compared(m_area.supervisor(),
                                static_cast<std::uint64_t>(up - item.nodes.begin()) + 1);
        const int father = row_of.at(node.father);
        if (node.is_label) {
            // add_label charges nothing of its own: the search and the row as add_son's.
            charges::header(m_area);
            charges::name_search(m_area, s.rows_used());
            charges::row_store(m_area, spic_row_bytes);
        }
        row_of[node.b] =
            node.is_label ? s.add_label(father, node.b) : s.add_son(father, node.b, a, node.hinge);
    }
    Built out;
    out.arrays.push_back({ArrayKind::spic, s.handle()});
    return out;
}

Built Builder::angle_table(const AngleTableItem& item) {
    const int rows = std::max<int>(item.rows_estimate, static_cast<int>(item.rows.size()));
    anim::AngleTable t = anim::AngleTable::create(m_area, item.name, std::max(rows, 1), item.keys);
    track(t.handle());
    for (int k = 0; k < item.keys; ++k) {
        (void)t.add_key_frame();
    }
    for (const AngleRow& row : item.rows) {
        const int r = t.add_row(row.name, row.free);
        loader_charges::values_stored(m_area.supervisor(), row.values.size());
        for (std::size_t k = 0; k < row.values.size(); ++k) {
            t.set_value(r, static_cast<int>(k) + 1, row.values[k].value);
        }
    }
    Built out;
    out.arrays.push_back({ArrayKind::angle_table, t.handle()});
    return out;
}

Built Builder::curve(const CurveItem& item) {
    Built out;
    if (item.kind == CurveKind::tcc || item.kind == CurveKind::acc) {
        const ArrayKind kind = item.kind == CurveKind::tcc ? ArrayKind::tcc : ArrayKind::acc;
        std::vector<anim::CurvePoint> points;
        for (const CurvePoint& p : item.points) {
            points.push_back({p.x.value, p.y.value});
        }
        const int n = static_cast<int>(points.size());
        const auto spare = static_cast<std::uint16_t>(std::max(item.estimate - n, 0));
        anim::ControlPathCurve c =
            anim::ControlPathCurve::create(m_area, kind, item.name, points, spare);
        track(c.handle());
        // create stores the first point by set_point, which charges nothing of its own.
        charges::row_store(m_area, upic_row_bytes);
        out.arrays.push_back({kind, c.handle()});
        return out;
    }
    const ArrayKind kind = item.kind == CurveKind::rcc ? ArrayKind::rcc : ArrayKind::scc;
    const int n = static_cast<int>(item.values.size());
    anim::RotationScaleCurve c =
        anim::RotationScaleCurve::create(m_area, kind, item.name, std::max({item.estimate, n, 1}));
    track(c.handle());
    loader_charges::values_stored(m_area.supervisor(), item.values.size());
    for (const Decimal& v : item.values) {
        (void)c.append(v.value);
    }
    out.arrays.push_back({kind, c.handle()});
    return out;
}

ArrayHandle Builder::sequence_table() {
    if (m_table) {
        return *m_table;
    }
    // R-Q2: one table in core holds the rows read; a table already in core is used.
    for (const BlockInfo& b : m_area.blocks()) {
        if (b.kind == ArrayKind::sequence_table) {
            m_table = m_area.handle_at(b.origin + block_header_bytes);
            if (m_table) {
                return *m_table;
            }
        }
    }
    m_table = track(anim::SequenceTable::create(m_area, sequence_table_name, 4).handle());
    m_table_created = true;
    return *m_table;
}

Built Builder::sequence(const SequenceItem& item) {
    const anim::SequenceEntry entry = sequence_card(item.code).entry(item);
    const std::vector<std::uint8_t> encoded = encode(entry); // checks every field first
    anim::SequenceTable table(m_area, sequence_table());
    if (table.row_of(item.name) != 0) {
        // A row read earlier (a replaced sequence): the library's new entry takes its place.
        const std::vector<std::uint8_t> rows = encode(*table.find(item.name));
        table.remove(item.name);
        m_displaced.push_back(rows);
    }
    (void)table.insert(entry);
    m_inserted.push_back(item.name);
    return {};
}

Built Builder::scene(const std::string& name, const ActivityTableItem* act,
                     const CameraTableItem* cam) {
    Built out;
    int act_rows = 0;
    if (act != nullptr) {
        for (const ActivityRow& r : act->rows) {
            act_rows += r.continuation ? 2 : 1;
        }
    }
    anim::ActivityTable a = anim::ActivityTable::create(m_area, name, std::max(act_rows, 1));
    track(a.handle());
    if (act != nullptr) {
        for (const ActivityRow& r : act->rows) {
            anim::Activity x;
            x.name = r.name;
            x.cel = static_cast<std::int16_t>(r.cel);
            x.sequence = r.sequence;
            x.f0 = static_cast<std::uint16_t>(r.f0);
            x.ff = static_cast<std::uint16_t>(r.ff);
            x.e0 = envelope_of(r.e0);
            // R-T3: without an EF card Ef = E0 (the sequence's own changes are not applied).
            x.ef = r.ef ? envelope_of(*r.ef) : x.e0;
            if (r.continuation) {
                x.cont = continuation_of(*r.continuation);
            }
            // add charges nothing of its own: the activities so far compared by name, the
            // row (and its continuation row) stored.
            charges::names_compared(m_area.supervisor(), a.activities().size());
            charges::row_store(m_area, activity_row_bytes * (r.continuation ? 2U : 1U));
            (void)a.add(x);
        }
    }
    int cam_rows = 0;
    if (cam != nullptr) {
        for (const CameraRow& r : cam->rows) {
            cam_rows += (r.continuation ? 2 : 1) + 2; // and at most two vacant gap rows
        }
    }
    anim::CameraTable c = anim::CameraTable::create(m_area, name, std::max(cam_rows, 1));
    track(c.handle());
    if (cam != nullptr) {
        for (const CameraRow& r : cam->rows) {
            anim::CameraInstruction x;
            x.name = r.name;
            x.tracked = r.tracked;
            x.f0 = static_cast<std::uint16_t>(r.f0);
            x.ff = static_cast<std::uint16_t>(r.ff);
            x.e0 = envelope_of(r.e0);
            x.ef = r.ef ? envelope_of(*r.ef) : x.e0;
            if (r.continuation) {
                x.cont = continuation_of(*r.continuation);
            }
            // add charges nothing of its own: F0 and FF of each instruction so far compared
            // with the new one's, the row (and its continuation row) stored.
            charges::field_check(m_area, 2 * c.instructions().size());
            charges::row_store(m_area, activity_row_bytes * (r.continuation ? 2U : 1U));
            (void)c.add(x);
        }
    }
    out.arrays.push_back({ArrayKind::activity_table, a.handle()});
    out.arrays.push_back({ArrayKind::camera_table, c.handle()});
    return out;
}

Built Builder::film(const FilmItem& item, const std::vector<FilmRow>& rows) {
    anim::FilmTable f =
        anim::FilmTable::create(m_area, item.name, std::max(static_cast<int>(rows.size()), 1));
    track(f.handle());
    for (const FilmRow& r : rows) {
        charges::row_store(m_area, film_row_bytes); // add charges nothing of its own
        (void)f.add(anim::FilmScene{.scene = r.scene,
                                    .last_frame = r.last_frame,
                                    .act = {static_cast<std::uint16_t>(r.act >> 16),
                                            static_cast<std::uint16_t>(r.act & 0xFFFF)},
                                    .cit = {static_cast<std::uint16_t>(r.cit >> 16),
                                            static_cast<std::uint16_t>(r.cit & 0xFFFF)}});
    }
    Built out;
    out.arrays.push_back({ArrayKind::film_table, f.handle()});
    return out;
}

void Builder::film_addresses(const Built& film, const std::vector<FilmRow>& rows) {
    anim::FilmTable f(m_area, film.arrays.front().handle);
    for (const FilmRow& r : rows) {
        // set_addresses charges nothing of its own: the rows searched by the scene's name,
        // each of them (a scene may come twice), and the row rewritten.
        charges::names_compared(m_area.supervisor(), f.rows_used());
        charges::row_store(m_area, film_row_bytes);
        f.set_addresses(
            r.scene,
            {static_cast<std::uint16_t>(r.act >> 16), static_cast<std::uint16_t>(r.act & 0xFFFF)},
            {static_cast<std::uint16_t>(r.cit >> 16), static_cast<std::uint16_t>(r.cit & 0xFFFF)});
    }
}

LibraryForm Builder::library_form(const Built& built) {
    emu::Supervisor& s = m_area.supervisor();
    LibraryForm out;
    const CoreArray& array = built.arrays.front();
    switch (array.kind) {
    case ArrayKind::upic: {
        const anim::UpicArray u(m_area, array.handle);
        out.bytes = u.item_bytes();
        loader_charges::specific_filled(s, 4);
        put_h(out.specific, 0, u.rows_used());
        put_h(out.specific, 2, u.hinges_used());
        put_h(out.specific, 4, u.rows_allowed());
        put_h(out.specific, 6, u.hinges_allowed());
        break;
    }
    case ArrayKind::spic: {
        out.bytes = anim::SpicArray(m_area, array.handle).item_bytes();
        // NU and NA from the item's header; its UPIC nodes counted by their KIND.
        int upic_nodes = 0;
        std::uint64_t rows = 0;
        for (std::size_t off = spic_row_bytes; off + spic_row_bytes <= out.bytes.size();
             off += spic_row_bytes) {
            const auto kind = static_cast<SpicRowKind>(out.bytes[off + 14]);
            upic_nodes += kind == SpicRowKind::upic || kind == SpicRowKind::frame_set ? 1 : 0;
            ++rows;
        }
        charges::rows_listed(s, rows, 0);
        loader_charges::specific_filled(s, 3);
        put_h(out.specific, 0, h_at(out.bytes, 2));
        put_h(out.specific, 2, upic_nodes);
        put_h(out.specific, 4, h_at(out.bytes, 0));
        break;
    }
    case ArrayKind::angle_table: {
        const anim::AngleTable t(m_area, array.handle);
        out.bytes = t.item_bytes();
        loader_charges::specific_filled(s, 2);
        put_h(out.specific, 0, t.rows_used());
        put_h(out.specific, 2, t.key_frames_used());
        break;
    }
    case ArrayKind::tcc:
    case ArrayKind::acc: {
        const anim::ControlPathCurve c(m_area, array.handle);
        out.bytes = c.upic().item_bytes();
        loader_charges::specific_filled(s, 1);
        put_h(out.specific, 0, c.point_count());
        break;
    }
    case ArrayKind::rcc:
    case ArrayKind::scc: {
        const anim::RotationScaleCurve c(m_area, array.handle);
        out.bytes = c.item_bytes();
        loader_charges::specific_filled(s, 1);
        put_h(out.specific, 0, c.rows_used());
        break;
    }
    case ArrayKind::activity_table:
        out.bytes = anim::ActivityTable(m_area, array.handle).item_bytes();
        out.bytes2 = anim::CameraTable(m_area, built.arrays.at(1).handle).item_bytes();
        break;
    case ArrayKind::film_table: {
        const anim::FilmTable f(m_area, array.handle);
        out.bytes = f.item_bytes();
        loader_charges::frames_summed(s, f.rows_used());
        loader_charges::specific_filled(s, 2);
        put_h(out.specific, 0, f.rows_used());
        put_h(out.specific, 2, f.total_frames());
        break;
    }
    default:
        throw ArrayError(std::string("no library form is filed from a ") +
                         array_kind_name(array.kind));
    }
    return out;
}

LibraryForm Builder::sequence_form(const SequenceItem& item) {
    // The entry's rows as they are in the in-core table (SequenceTable::entry_rows).
    const anim::SequenceTable table(m_area, sequence_table());
    LibraryForm out;
    out.rows = table.entry_rows(item.name, &out.sequence_row);
    return out;
}

void Builder::release(const Built& built) {
    for (const CoreArray& a : built.arrays) {
        if (m_area.live(a.handle)) {
            m_area.free(a.handle);
        }
        std::erase(m_allocated, a.handle);
    }
}

void Builder::undo() {
    if (m_table && !m_table_created && m_area.live(*m_table)) {
        anim::SequenceTable table(m_area, *m_table);
        for (const std::string& name : m_inserted) {
            if (table.row_of(name) != 0) {
                table.remove(name);
            }
        }
        for (const std::vector<std::uint8_t>& rows : m_displaced) {
            (void)table.insert(decode(rows));
        }
    }
    for (const ArrayHandle h : m_allocated) {
        if (m_area.live(h)) {
            m_area.free(h);
        }
    }
    m_allocated.clear();
    m_inserted.clear();
    m_displaced.clear();
    m_table.reset();
}

std::optional<ArrayHandle> Builder::finish(bool keep_in_core) {
    if (m_table && m_table_created && !keep_in_core) {
        m_area.free(*m_table);
        m_table.reset();
    }
    return m_table;
}

} // namespace anim::batch::detail

namespace anim::batch {

ArrayHandle load_library_form(ArrayArea& area, ArrayKind kind, const ArrayName& name,
                              std::span<const std::uint8_t> bytes) {
    switch (kind) {
    case ArrayKind::upic:
    case ArrayKind::tcc:
    case ArrayKind::acc:
        return anim::UpicArray::load(area, name.a, name.b, bytes, kind).handle();
    case ArrayKind::spic:
        return anim::SpicArray::load(area, name.a, bytes).handle();
    case ArrayKind::angle_table:
        return anim::AngleTable::load(area, name.a, bytes).handle();
    case ArrayKind::sequence_table:
        return anim::SequenceTable::load(area, name.a, bytes).handle();
    case ArrayKind::activity_table:
        return anim::ActivityTable::load(area, name.a, bytes).handle();
    case ArrayKind::camera_table:
        return anim::CameraTable::load(area, name.a, bytes).handle();
    case ArrayKind::rcc:
    case ArrayKind::scc:
        return anim::RotationScaleCurve::load(area, kind, name.a, bytes).handle();
    case ArrayKind::film_table:
        return anim::FilmTable::load(area, name.a, bytes).handle();
    default:
        break;
    }
    throw ArrayError(std::string("no library form is loaded as a ") + array_kind_name(kind));
}

} // namespace anim::batch
