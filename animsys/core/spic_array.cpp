// The SPIC array in core: thesis section 3 (l. 2129-2241, 2300-2320, 2536-2540) and
// docs/layouts.md section 3 (R-S1-R-S4, R-S10, R-U4 for SPICs). Rows are 16 bytes: N (C6), FN,
// SN, HFN, BN (halfwords), KIND, AREF. Row numbers are global along the continuation chain:
// array 1 holds rows 1..NA1 and row j >= 2 of the k-th array is NA1 + (NA2 - 1) + ... +
// (NA(k-1) - 1) + (j - 1). Every operation checks first and writes after, so a refused one
// leaves core as it was.
#include "animsys/core/spic_array.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/spic_rows.h"
#include "emulator/core/error.h"

#include <algorithm>
#include <cstdio>

namespace anim {

using namespace spic_rows;

const char* spic_row_kind_name(SpicRowKind kind) {
    // clang-format off
    switch (kind) {
    case SpicRowKind::upic: return "a UPIC node";
    case SpicRowKind::label: return "a label";
    case SpicRowKind::prefix: return "a prefix row";
    case SpicRowKind::frame_set: return "a frame-set node";
    case SpicRowKind::free: return "a free row";
    }
    // clang-format on
    return "an unknown kind";
}

// ---- creation and views ----

SpicArray SpicArray::create(ArrayArea& area, std::string_view name, std::uint16_t rows_estimate) {
    const Entry called(area, Group::array_io);
    const int na = std::max<int>(rows_estimate, 2);
    if (na > max_rows) {
        throw ArrayError("SPIC " + std::string(name) + " asks " + std::to_string(na) +
                         " rows; a row number is a halfword (at most 32767)");
    }
    const ArrayHandle handle =
        area.allocate(ArrayKind::spic, {.a = std::string(name), .b = "", .frame = 0},
                      static_cast<std::uint32_t>(na) * spic_row_bytes, spic_row_bytes);
    const std::uint32_t base = area.address(handle);
    area.storage().store_u16(base + 0, static_cast<std::uint16_t>(na));
    area.storage().store_u16(base + 2, 1); // the header row only
    return SpicArray(area, handle);
}

SpicArray::SpicArray(ArrayArea& area, ArrayHandle handle) : m_area(&area), m_handle(handle) {
    if (area.kind(handle) != ArrayKind::spic) {
        throw ArrayError("array " + area.name(handle) + " is not a SPIC");
    }
}

SpicArray SpicArray::load(ArrayArea& area, std::string_view name,
                          std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    const C6 own = c6_name(name);
    const int rows = static_cast<int>(bytes.size() / spic_row_bytes);
    const int na = bytes.size() >= 4 ? be16(bytes, 0) : 0;
    try {
        need(bytes.size() >= spic_row_bytes && bytes.size() % spic_row_bytes == 0, 1, "NU",
             "the item is " + std::to_string(bytes.size()) +
                 " bytes, not a whole number of 16-byte rows");
        const int nu = be16(bytes, 2);
        need(nu == rows, 1, "NU",
             std::to_string(nu) + ", but the item holds " + std::to_string(rows) + " rows");
        need(na >= nu && na <= max_rows, 1, "NA",
             std::to_string(na) + " is not between NU (" + std::to_string(nu) + ") and 32767");
        need(std::all_of(bytes.begin() + 4, bytes.begin() + 8, [](auto b) { return b == 0; }), 1,
             "CP",
             hex(bytes.subspan(4, 4)) + "; a continuation pointer is a core address, 0 on disk");
        need(std::all_of(bytes.begin() + 8, bytes.begin() + 16, [](auto b) { return b == 0; }), 1,
             "bytes 9-16", hex(bytes.subspan(8, 8)) + "; the header uses eight bytes");
        std::vector<Row> decoded(static_cast<std::size_t>(rows) + 1);
        for (int r = 2; r <= rows; ++r) {
            decoded[r] = decode(
                bytes.subspan(static_cast<std::size_t>(r - 1) * spic_row_bytes, spic_row_bytes));
        }
        check_rows(decoded, own);
    } catch (const RowFault& fault) {
        throw emu::InputError("SPIC " + std::string(name) + ": " + fault.text);
    }
    const ArrayHandle handle =
        area.allocate(ArrayKind::spic, {.a = std::string(name), .b = "", .frame = 0},
                      static_cast<std::uint32_t>(na) * spic_row_bytes, spic_row_bytes);
    // The item's bytes come through the I/O buffer: a fullword move into the new array.
    const std::uint32_t base = area.address(handle);
    area.supervisor().charge(
        ArrayArea::copy_profile(base, base, static_cast<std::uint32_t>(bytes.size())));
    area.storage().store_bytes(base, bytes);
    return SpicArray(area, handle);
}

std::string SpicArray::name() const {
    return c6_text(own_a());
}

C6 SpicArray::own_a() const {
    C6 a{};
    const auto bytes = m_area->storage().view(m_area->block_origin(m_handle) + 8, 6);
    std::copy(bytes.begin(), bytes.end(), a.begin());
    return a;
}

std::uint16_t SpicArray::own_frame() const {
    return m_area->storage().load_u16(m_area->block_origin(m_handle) + 20);
}

std::string SpicArray::spic_text() const {
    return "SPIC " + m_area->name(m_handle);
}

std::uint16_t SpicArray::rows_allowed() const {
    return m_area->storage().load_u16(m_area->address(m_handle));
}
std::uint16_t SpicArray::rows_used() const {
    return m_area->storage().load_u16(m_area->address(m_handle) + 2);
}
std::uint32_t SpicArray::continuation() const {
    return m_area->storage().load_u32(m_area->address(m_handle) + 4);
}

// ---- the chain ----

// The arrays of the chain, read from core. A CP that does not name the array of a live
// continuation block of this SPIC, or a chain that comes back on itself, is refused.
std::vector<SpicArray::Segment> SpicArray::segments() const {
    const emu::CoreStorage& core = m_area->storage();
    std::vector<Segment> chain;
    const std::uint32_t first = m_area->address(m_handle);
    chain.push_back({m_handle, first, core.load_u16(first), core.load_u16(first + 2), 0});
    std::uint32_t cp = core.load_u32(first + 4);
    const C6 own = own_a();
    const std::uint16_t frame = own_frame();
    while (cp != 0) {
        const std::string where =
            (chain.size() == 1 ? std::string()
                               : "continuation array " + std::to_string(chain.size()) + ", ") +
            at(1, "CP", hex(core.view(chain.back().address + 4, 4)));
        const std::optional<ArrayHandle> h = m_area->handle_at(cp);
        if (!h.has_value() || m_area->kind(*h) != ArrayKind::spic_continuation ||
            core.load_u16(m_area->block_origin(*h) + 20) != frame ||
            !std::equal(own.begin(), own.end(),
                        core.view(m_area->block_origin(*h) + 8, 6).begin())) {
            throw ArrayError(spic_text() + ": " + where +
                             " is not the array of a live SPIC continuation block of " +
                             m_area->name(m_handle));
        }
        if (std::any_of(chain.begin(), chain.end(),
                        [cp](const Segment& s) { return s.address == cp; })) {
            throw ArrayError(spic_text() + ": " + where +
                             " names an array already in the chain (the chain loops)");
        }
        const int offset = chain.back().end() - 1;
        chain.push_back({*h, cp, core.load_u16(cp), core.load_u16(cp + 2), offset});
        cp = core.load_u32(cp + 4);
    }
    return chain;
}

int SpicArray::arrays() const {
    return static_cast<int>(segments().size());
}

int SpicArray::last_row() const {
    const std::vector<Segment> chain = segments();
    return chain.back().offset + chain.back().nu;
}

std::uint32_t SpicArray::address_in(const std::vector<Segment>& chain, int row) const {
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const Segment& s = chain[k];
        const int low = s.offset + (k == 0 ? 1 : 2);
        if (row >= low && row <= s.end()) {
            return s.address + static_cast<std::uint32_t>(row - s.offset - 1) * spic_row_bytes;
        }
    }
    throw ArrayError(spic_text() + " has no row " + std::to_string(row) + " (rows 1-" +
                     std::to_string(chain.back().end()) + ")");
}

std::uint32_t SpicArray::row_address(int row) const {
    return address_in(segments(), row);
}

// Rows 0..last as bytes (0 and 1 left zero): a transient copy for one check or one item.
std::vector<std::array<std::uint8_t, spic_row_bytes>> SpicArray::all_rows() const {
    const std::vector<Segment> chain = segments();
    std::vector<RowBytes> rows(static_cast<std::size_t>(chain.back().offset + chain.back().nu) + 1);
    for (std::size_t r = 2; r < rows.size(); ++r) {
        const auto b = m_area->storage().view(address_in(chain, static_cast<int>(r)), 16);
        std::copy(b.begin(), b.end(), rows[r].begin());
    }
    return rows;
}

namespace {

Row read_row(const emu::CoreStorage& core, std::uint32_t address) {
    return decode(core.view(address, spic_row_bytes));
}

std::vector<Row> decode_all(const std::vector<RowBytes>& raw) {
    std::vector<Row> rows;
    for (const RowBytes& b : raw) {
        rows.push_back(decode(b));
    }
    return rows;
}

} // namespace

// ---- reading ----

SpicNode SpicArray::node(int row) const {
    const std::vector<Segment> chain = segments();
    const int last = chain.back().offset + chain.back().nu;
    if (row < 2 || row > last) {
        throw ArrayError(spic_text() + " has no row " + std::to_string(row) + " in use (rows 2-" +
                         std::to_string(last) + ")");
    }
    const emu::CoreStorage& core = m_area->storage();
    const Row r = read_row(core, address_in(chain, row));
    SpicNode n{.row = row,
               .kind = SpicRowKind{r.kind},
               .name = r.kind == k_free ? "" : c6_text(r.n),
               .a_name = "",
               .father = r.fn,
               .son = r.sn,
               .hinge = r.hfn,
               .brother = r.bn};
    if (is_upic_node(r.kind)) {
        n.a_name = r.aref == 0 || r.aref > last
                       ? c6_text(own_a())
                       : c6_text(read_row(core, address_in(chain, r.aref)).n);
    }
    return n;
}

// The SN, BN chain of a row, eldest first. A chain that does not end is refused.
std::vector<int> SpicArray::son_rows(int row) const {
    const int last = last_row();
    std::vector<int> list;
    for (int s = node(row).son; s != 0; s = node(s).brother) {
        if (static_cast<int>(list.size()) >= last) {
            throw ArrayError(spic_text() + ": the sons of row " + std::to_string(row) +
                             " do not end (validate names the fault)");
        }
        list.push_back(s);
    }
    return list;
}

// Pre-order from `root`: a node, then its sons eldest first, each with its branch. A node
// reached twice (a loop) is refused before anything is done with the walk.
std::vector<int> SpicArray::preorder(int root) const {
    std::vector<bool> seen(static_cast<std::size_t>(last_row()) + 1, false);
    std::vector<int> order;
    std::vector<int> stack{root};
    while (!stack.empty()) {
        const int r = stack.back();
        stack.pop_back();
        if (seen[r]) {
            throw ArrayError(spic_text() + ": row " + std::to_string(r) +
                             " is reached twice (validate names the fault)");
        }
        seen[r] = true;
        order.push_back(r);
        const std::vector<int> sons = son_rows(r);
        stack.insert(stack.end(), sons.rbegin(), sons.rend());
    }
    return order;
}

std::vector<SpicNode> SpicArray::sons(int row) const {
    check_node_row(row, "has no sons");
    std::vector<SpicNode> list;
    for (const int s : son_rows(row)) {
        list.push_back(node(s));
    }
    return list;
}

std::vector<SpicNode> SpicArray::nodes() const {
    std::vector<SpicNode> order;
    if (last_row() >= principal_row) {
        for (const int r : preorder(principal_row)) {
            order.push_back(node(r));
        }
    }
    return order;
}

std::optional<SpicNode> SpicArray::find(std::string_view b_name) const {
    const std::string b = c6_text(c6_name(b_name));
    for (const SpicNode& n : nodes()) {
        if (n.name == b) {
            return n;
        }
    }
    return std::nullopt;
}

std::optional<SpicNode> SpicArray::find(std::string_view a_name, std::string_view b_name) const {
    const std::string a = c6_text(c6_name(a_name));
    const std::string b = c6_text(c6_name(b_name));
    for (const SpicNode& n : nodes()) {
        if (is_upic_node(static_cast<std::uint8_t>(n.kind)) && n.name == b && n.a_name == a) {
            return n;
        }
    }
    return std::nullopt;
}

ArrayName SpicArray::upic_name(int row) const {
    const SpicNode n = node(row);
    if (!is_upic_node(static_cast<std::uint8_t>(n.kind))) {
        throw ArrayError(spic_text() + ": row " + std::to_string(row) + " is " +
                         spic_row_kind_name(n.kind) + ", not a UPIC node");
    }
    // A frame-set node's UPIC is the frame's: A = the set, the frame number in the block header.
    return {.a = n.a_name,
            .b = n.name,
            .frame = n.kind == SpicRowKind::frame_set ? own_frame() : std::uint16_t{0}};
}

// ---- checks before writing ----

void SpicArray::check_node_row(int row, const char* what) const {
    const int last = last_row();
    if (last < principal_row) {
        throw ArrayError(spic_text() + " has no principal node yet (row 2): row " +
                         std::to_string(row) + " " + what);
    }
    if (row < 2 || row > last) {
        throw ArrayError(spic_text() + ": row " + std::to_string(row) + " is not in use (rows 2-" +
                         std::to_string(last) + "), so it " + what);
    }
    const SpicRowKind kind = node(row).kind;
    if (!is_node(static_cast<std::uint8_t>(kind))) {
        throw ArrayError(spic_text() + ": row " + std::to_string(row) + " is " +
                         spic_row_kind_name(kind) + ", not a node, so it " + what);
    }
}

// Section 1: reserved words are no names; a label is not the name of a UPIC node of its SPIC,
// and so a UPIC node is not named as a label is.
void SpicArray::check_tree_name(std::string_view name, bool label) const {
    const C6 n = c6_name(name);
    if (reserved_word(n)) {
        throw ArrayError(spic_text() + ": " + std::string(name) +
                         " is a reserved word of the angle table, not a name");
    }
    const std::vector<Row> rows = decode_all(all_rows());
    for (int r = 2; r < static_cast<int>(rows.size()); ++r) {
        const bool clash = label ? is_upic_node(rows[r].kind) : rows[r].kind == k_label;
        if (clash && rows[r].n == n) {
            throw ArrayError(spic_text() + ": " + std::string(name) + " is the name of " +
                             (label ? "UPIC node" : "label") + " row " + std::to_string(r) +
                             "; a label may not have the name of a UPIC node");
        }
    }
}

int SpicArray::prefix_row_for(const C6& a) const {
    const std::vector<Row> rows = decode_all(all_rows());
    for (int r = 3; r < static_cast<int>(rows.size()) && r <= max_prefix_row; ++r) {
        if (rows[r].kind == k_prefix && rows[r].n == a) {
            return r;
        }
    }
    return 0;
}

// Free rows first, lowest first; then rows after the last one in use. A prefix row must lie in
// rows 3..255; the principal node is row 2.
SpicArray::Plan SpicArray::plan_rows(bool need_prefix, bool principal) const {
    const std::vector<Row> rows = decode_all(all_rows());
    const int last = static_cast<int>(rows.size()) - 1;
    std::vector<int> free_rows;
    for (int r = 3; r <= last; ++r) {
        if (rows[r].kind == k_free) {
            free_rows.push_back(r);
        }
    }
    Plan plan;
    int next = last + 1;
    if (principal) {
        plan.node = next++;
        ++plan.appended;
    }
    if (need_prefix) {
        if (!free_rows.empty() && free_rows.front() <= max_prefix_row) {
            plan.prefix = free_rows.front();
            free_rows.erase(free_rows.begin());
        } else if (next <= max_prefix_row) {
            plan.prefix = next++;
            ++plan.appended;
        } else {
            throw ArrayError(spic_text() + ": a new prefix row would be row " +
                             std::to_string(next) +
                             "; AREF is one byte, so prefix rows lie in rows 3-255");
        }
    }
    if (!principal) {
        if (!free_rows.empty()) {
            plan.node = free_rows.front();
        } else {
            plan.node = next++;
            ++plan.appended;
        }
    }
    if (last + plan.appended > max_rows) {
        throw ArrayError(spic_text() + " is full: a row number is a halfword (at most 32767)");
    }
    return plan;
}

// R-U4 for SPICs: when the rows appended do not fit, a continuation array is chained through
// CP; nothing is copied. This is the one step that can fail (CORE FULL), so it comes first.
void SpicArray::make_room(const Plan& plan) {
    const std::vector<Segment> chain = segments();
    const Segment& tail = chain.back();
    const int room = tail.na - tail.nu;
    if (plan.appended <= room) {
        return;
    }
    const int na = std::min<int>(spic_continuation_rows, max_rows - tail.end() + 1);
    // Its block has the SPIC's name and frame; NAME B tells the continuations apart (C1, C2 ...).
    const ArrayName name{
        .a = c6_text(own_a()), .b = "C" + std::to_string(chain.size()), .frame = own_frame()};
    const ArrayHandle h =
        m_area->allocate(ArrayKind::spic_continuation, name,
                         static_cast<std::uint32_t>(na) * spic_row_bytes, spic_row_bytes);
    emu::CoreStorage& core = m_area->storage();
    const std::uint32_t cont = m_area->address(h);
    core.store_u16(cont + 0, static_cast<std::uint16_t>(na));
    core.store_u16(cont + 2, 1);
    // The allocation may have compacted the area: the tail's address is taken again.
    core.store_u32(m_area->address(tail.handle) + 4, cont);
}

// ---- writing ----

void SpicArray::write_row(int row, std::span<const std::uint8_t> bytes) {
    const std::vector<Segment> chain = segments();
    emu::CoreStorage& core = m_area->storage();
    const std::uint32_t address = address_in(chain, row);
    core.store_bytes(address, bytes);
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const Segment& s = chain[k];
        const int physical = row - s.offset;
        if (physical >= (k == 0 ? 1 : 2) && physical <= s.na && physical > s.nu) {
            core.store_u16(s.address + 2, static_cast<std::uint16_t>(physical));
        }
    }
}

// Appends `row` at the end of the father's brother chain: the youngest son.
void SpicArray::link_youngest(int father_row, int row) {
    const std::vector<int> sons = son_rows(father_row);
    const std::uint32_t field =
        sons.empty() ? row_address(father_row) + off_sn : row_address(sons.back()) + off_bn;
    m_area->storage().store_u16(field, static_cast<std::uint16_t>(row));
}

void SpicArray::touch() {
    m_area->set_flags(m_handle, static_cast<std::uint8_t>(m_area->flags(m_handle) | flag_modified));
}

void SpicArray::set_principal(std::string_view b_name, std::string_view a_name) {
    const Entry called(*m_area, Group::array_io);
    charges::header(*m_area);
    charges::name_search(*m_area, rows_used());
    charges::row_store(*m_area, spic_row_bytes);
    if (last_row() >= principal_row) {
        throw ArrayError(spic_text() + " already has its principal node (row 2, " +
                         node(principal_row).name + ")");
    }
    const C6 b = c6_name(b_name);
    check_tree_name(b_name, false);
    const std::optional<C6> foreign = foreign_a(a_name);
    const Plan plan = plan_rows(foreign.has_value(), true);
    make_room(plan);
    Row root{.n = b, .kind = k_upic};
    if (foreign) {
        root.aref = static_cast<std::uint8_t>(plan.prefix);
    }
    write_row(plan.node, encode(root));
    if (foreign) {
        write_row(plan.prefix, encode(Row{.n = *foreign, .kind = k_prefix}));
    }
    touch();
}

int SpicArray::add_upic_son(int father_row, std::string_view b_name, std::optional<C6> foreign_a,
                            int hinge_row) {
    check_node_row(father_row, "cannot be a father");
    const C6 b = c6_name(b_name);
    check_tree_name(b_name, false);
    if (hinge_row < 2 || hinge_row > max_rows) {
        throw ArrayError(spic_text() + ": HFN " + std::to_string(hinge_row) + " of " +
                         std::string(b_name) +
                         " is no hinge row; the pivot attaches to row 2 or more of the father's "
                         "UPIC");
    }
    int prefix = foreign_a ? prefix_row_for(*foreign_a) : 0;
    const bool need_prefix = foreign_a.has_value() && prefix == 0;
    const Plan plan = plan_rows(need_prefix, false);
    make_room(plan);
    if (need_prefix) {
        write_row(plan.prefix, encode(Row{.n = *foreign_a, .kind = k_prefix}));
        prefix = plan.prefix;
    }
    write_row(plan.node, encode(Row{.n = b,
                                    .fn = static_cast<std::uint16_t>(father_row),
                                    .hfn = static_cast<std::uint16_t>(hinge_row),
                                    .kind = k_upic,
                                    .aref = static_cast<std::uint8_t>(prefix)}));
    link_youngest(father_row, plan.node);
    touch();
    return plan.node;
}

// An A name that is empty or the SPIC's own needs no prefix row (AREF 0).
std::optional<C6> SpicArray::foreign_a(std::string_view a_name) const {
    if (a_name.empty() || c6_name(a_name) == own_a()) {
        return std::nullopt;
    }
    return c6_name(a_name);
}

int SpicArray::add_son(int father_row, std::string_view b_name, std::string_view a_name,
                       int hinge_row) {
    const Entry called(*m_area, Group::array_io);
    charges::header(*m_area);
    charges::name_search(*m_area, rows_used());
    charges::row_store(*m_area, spic_row_bytes);
    return add_upic_son(father_row, b_name, foreign_a(a_name), hinge_row);
}

int SpicArray::add_standalone_son(int father_row, std::string_view b_name, int hinge_row) {
    const Entry called(*m_area, Group::array_io);
    return add_upic_son(father_row, b_name, blanks(), hinge_row);
}

int SpicArray::add_label(int father_row, std::string_view label_name) {
    const Entry called(*m_area, Group::array_io);
    check_node_row(father_row, "cannot be a father");
    const C6 n = c6_name(label_name);
    check_tree_name(label_name, true);
    const Plan plan = plan_rows(false, false);
    make_room(plan);
    write_row(plan.node,
              encode(Row{.n = n, .fn = static_cast<std::uint16_t>(father_row), .kind = k_label}));
    link_youngest(father_row, plan.node);
    touch();
    return plan.node;
}

void SpicArray::delete_branch(int row) {
    const Entry called(*m_area, Group::array_io);
    if (row == principal_row) {
        throw ArrayError(spic_text() +
                         ": row 2 is the principal node; a branch below it may be deleted, the "
                         "whole SPIC only by freeing its arrays");
    }
    check_node_row(row, "cannot be deleted");
    const std::vector<int> branch = preorder(row);
    const SpicNode target = node(row);
    const int father = target.father;
    check_node_row(father, "is no father");
    // Who points at the row: the father's SN, or an elder brother's BN.
    const std::vector<int> brothers = son_rows(father);
    const auto at_row = std::find(brothers.begin(), brothers.end(), row);
    if (at_row == brothers.end()) {
        throw ArrayError(spic_text() + ": row " + std::to_string(row) +
                         " is not among the sons of its father, row " + std::to_string(father) +
                         " (validate names the fault)");
    }
    const std::uint32_t pointer = at_row == brothers.begin() ? row_address(father) + off_sn
                                                             : row_address(*(at_row - 1)) + off_bn;
    // The prefix rows that only this branch uses are freed with it.
    std::vector<Row> rows = decode_all(all_rows());
    for (const int r : branch) {
        rows[r].kind = k_free;
    }
    std::vector<int> unused_prefixes;
    for (int p = 3; p < static_cast<int>(rows.size()) && p <= max_prefix_row; ++p) {
        if (rows[p].kind == k_prefix && std::none_of(rows.begin(), rows.end(), [p](const Row& r) {
                return r.kind == k_upic && r.aref == p;
            })) {
            unused_prefixes.push_back(p);
        }
    }
    // Checked; now written.
    m_area->storage().store_u16(pointer, static_cast<std::uint16_t>(target.brother));
    const RowBytes free_row = encode(Row{.kind = k_free});
    for (const int r : branch) {
        write_row(r, free_row);
    }
    for (const int p : unused_prefixes) {
        write_row(p, free_row);
    }
    touch();
}

void SpicArray::free_arrays() {
    const Entry called(*m_area, Group::array_io);
    const std::vector<Segment> chain = segments();
    for (auto s = chain.rbegin(); s != chain.rend(); ++s) {
        m_area->free(s->handle);
    }
}

// ---- merging, the library form, validation ----

void SpicArray::merge_chain() {
    const Entry called(*m_area, Group::array_io);
    validate();
    const std::vector<Segment> before = segments();
    if (before.size() == 1) {
        return;
    }
    const int total_na = before.back().end();
    const int total_nu = before.back().offset + before.back().nu;
    const CopySegment array1{0, 0, static_cast<std::uint32_t>(before.front().na) * spic_row_bytes};
    m_area->grow(m_handle, static_cast<std::uint32_t>(total_na) * spic_row_bytes, {&array1, 1});
    // The grow (and any compaction it made) kept every CP right; the chain is read again.
    const std::vector<Segment> chain = segments();
    emu::CoreStorage& core = m_area->storage();
    const std::uint32_t base = chain.front().address;
    for (std::size_t k = 1; k < chain.size(); ++k) {
        const Segment& s = chain[k];
        const std::uint32_t from = s.address + spic_row_bytes; // its row 2
        const std::uint32_t to = base + static_cast<std::uint32_t>(s.offset + 1) * spic_row_bytes;
        const std::uint32_t bytes = static_cast<std::uint32_t>(s.nu - 1) * spic_row_bytes;
        m_area->supervisor().charge(ArrayArea::copy_profile(from, to, bytes));
        for (std::uint32_t i = 0; i < bytes; i += 4) {
            core.store_u32(to + i, core.load_u32(from + i));
        }
    }
    core.store_u16(base + 0, static_cast<std::uint16_t>(total_na));
    core.store_u16(base + 2, static_cast<std::uint16_t>(total_nu));
    core.store_u32(base + 4, 0);
    for (std::size_t k = chain.size() - 1; k >= 1; --k) {
        m_area->free(chain[k].handle);
    }
    touch();
}

std::vector<std::uint8_t> SpicArray::item_bytes() const {
    const Entry called(*m_area, Group::array_io);
    validate();
    const std::vector<Row> rows = decode_all(all_rows());
    const int last = static_cast<int>(rows.size()) - 1;
    std::vector<std::uint16_t> number(rows.size(), 0);
    int kept = 1;
    for (int r = 2; r <= last; ++r) {
        if (rows[r].kind != k_free) {
            number[r] = static_cast<std::uint16_t>(++kept);
        }
    }
    std::vector<std::uint8_t> item(static_cast<std::size_t>(kept) * spic_row_bytes, 0);
    put16(item, 0, kept); // NA = NU; CP and bytes 9-16 stay 0
    put16(item, 2, kept);
    for (int r = 2; r <= last; ++r) {
        Row row = rows[r];
        const std::uint16_t to = number[r];
        if (to == 0) {
            continue;
        }
        // HFN is a row of a UPIC array, not of this one: it stays.
        row.fn = number[row.fn];
        row.sn = number[row.sn];
        row.bn = number[row.bn];
        row.aref = static_cast<std::uint8_t>(number[row.aref]);
        const RowBytes b = encode(row);
        std::copy(b.begin(), b.end(),
                  item.begin() + static_cast<std::ptrdiff_t>(to - 1) * spic_row_bytes);
    }
    return item;
}

void SpicArray::validate() const {
    const Entry called(*m_area, Group::array_io);
    charges::header(*m_area);
    charges::name_search(*m_area, rows_used()); // every row's name and links
    const std::vector<Segment> chain = segments();
    const emu::CoreStorage& core = m_area->storage();
    std::size_t k = 0;
    try {
        for (; k < chain.size(); ++k) {
            const Segment& s = chain[k];
            const std::uint32_t fits = m_area->capacity(s.handle) / spic_row_bytes;
            need(s.na >= (k == 0 ? 1 : 2) && static_cast<std::uint32_t>(s.na) <= fits, 1, "NA",
                 std::to_string(s.na) + " rows do not fit the array's block (" +
                     std::to_string(fits) + " rows)");
            need(s.offset + s.na <= max_rows, 1, "NA", "the chain runs past row 32767");
            need(s.nu >= 1 && s.nu <= s.na, 1, "NU",
                 std::to_string(s.nu) + " is not between 1 and NA (" + std::to_string(s.na) + ")");
            need(k + 1 == chain.size() || s.nu == s.na, 1, "NU",
                 std::to_string(s.nu) + " < NA, but a continuation follows: the rows would have "
                                        "a gap");
            need(core.load_u32(s.address + 8) == 0 && core.load_u32(s.address + 12) == 0, 1,
                 "bytes 9-16", hex(core.view(s.address + 8, 8)) + "; the header uses eight bytes");
        }
        k = 0; // the rows are named by their global numbers
        for (int j = chain.back().nu + 1; j <= chain.back().na; ++j) {
            const auto unused = core.view(address_in(chain, chain.back().offset + j), 16);
            need(std::all_of(unused.begin(), unused.end(), [](std::uint8_t b) { return b == 0; }),
                 chain.back().offset + j, "N", "the row is past NU but not zero: " + hex(unused));
        }
        check_rows(decode_all(all_rows()), own_a());
    } catch (const RowFault& fault) {
        const std::string array = k == 0
                                      ? std::string()
                                      : "continuation array " + std::to_string(k + 1) +
                                            " (global rows " + std::to_string(chain[k].offset + 2) +
                                            "-" + std::to_string(chain[k].end()) + "), ";
        throw ArrayError(spic_text() + ": " + array + fault.text);
    }
}

} // namespace anim
