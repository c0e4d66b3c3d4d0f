// The SPIC array's rows decoded and checked; see spic_rows.h (docs/layouts.md section 3).
#include "animsys/core/spic_rows.h"

#include "emulator/core/hex_text.h"

#include <algorithm>

namespace anim::spic_rows {

std::string hex(std::span<const std::uint8_t> bytes) {
    return "X'" + emu::hex(bytes) + "'";
}

// A name as section 1 writes it: one to six of A-Z then A-Z or 0-9, padded with blanks.
bool valid_name(const C6& n, bool blank_allowed) {
    if (n == blanks()) {
        return blank_allowed;
    }
    try {
        return c6_name(c6_text(n)) == n;
    } catch (const ArrayError&) {
        return false;
    }
}

// The reserved words of the angle table's first column may not be B names (section 1); a label
// is refused them too, since an angle table row may name a label's cluster.
bool reserved_word(const C6& n) {
    for (const char* word : {"XAXIS", "YAXIS", "ROTATE", "SCALE"}) {
        if (c6_name(word) == n) {
            return true;
        }
    }
    return false;
}

// The first of FN, SN, HFN, BN, AREF that is not 0 (nullptr when all are).
const char* first_set_field(const Row& r) {
    return r.fn != 0     ? "FN"
           : r.sn != 0   ? "SN"
           : r.hfn != 0  ? "HFN"
           : r.bn != 0   ? "BN"
           : r.aref != 0 ? "AREF"
                         : nullptr;
}

std::string at(int row, const char* field, const std::string& what) {
    return "row " + std::to_string(row) + ", field " + field + ": " + what;
}

void need(bool ok, int row, const char* field, const std::string& what) {
    if (!ok) {
        throw RowFault{at(row, field, what)};
    }
}

std::string row_text(int row) {
    return "row " + std::to_string(row);
}

namespace {

// A row's FN, SN or BN: 0, or a row of the SPIC that is neither the header, free nor a prefix.
void check_pointer(const std::vector<Row>& rows, int row, const char* field, int v) {
    const int last = static_cast<int>(rows.size()) - 1;
    need(v != 1, row, field, "row 1 is the header row");
    need(v <= last, row, field, row_text(v) + " is past NU (" + std::to_string(last) + ")");
    need(v == 0 || rows[v].kind != k_free, row, field, row_text(v) + " is a free row");
    need(v == 0 || rows[v].kind != k_prefix, row, field, row_text(v) + " is a prefix row");
}

void check_prefix_row(const std::vector<Row>& rows, int r, const C6& own_a, const char* set) {
    const Row& row = rows[r];
    need(r >= 3 && r <= max_prefix_row, r, "KIND",
         "a prefix row must lie in rows 3-255 (AREF is one byte)");
    need(valid_name(row.n, true), r, "N", hex(row.n) + " is not an A name");
    need(row.n != own_a, r, "N", "a prefix row does not name the SPIC itself");
    for (int q = 3; q < r; ++q) {
        if (rows[q].kind == k_prefix && rows[q].n == row.n) {
            need(false, r, "N", "repeats the A name of prefix row " + std::to_string(q));
        }
    }
    need(set == nullptr, r, set,
         "a prefix row's pointers and AREF are 0, but the row is " + hex(encode(row)));
}

void check_node_row(const std::vector<Row>& rows, int r) {
    const int last = static_cast<int>(rows.size()) - 1;
    const Row& row = rows[r];
    need(is_node(row.kind), r, "KIND", hex(std::span(&row.kind, 1)) + " is not a row kind");
    need(valid_name(row.n, false), r, "N",
         hex(row.n) + " is not a name (A-Z first, then A-Z or 0-9)");
    need(!reserved_word(row.n), r, "N", "a reserved word of the angle table is no name");
    check_pointer(rows, r, "FN", row.fn);
    check_pointer(rows, r, "SN", row.sn);
    check_pointer(rows, r, "BN", row.bn);
    need(row.kind != k_label || row.hfn == 0, r, "HFN",
         std::to_string(row.hfn) + "; a label's HFN is 0");
    need(row.kind == k_upic || row.aref == 0, r, "AREF",
         std::to_string(row.aref) + "; only a UPIC node has an AREF");
    need(row.aref == 0 || (row.aref >= 3 && row.aref <= last && rows[row.aref].kind == k_prefix), r,
         "AREF", row_text(row.aref) + " is not a prefix row");
}

// The tree from row 2: every node reached once, by its father.
void check_tree(const std::vector<Row>& rows) {
    const int last = static_cast<int>(rows.size()) - 1;
    std::vector<bool> reached(rows.size(), false);
    reached[2] = true;
    std::vector<int> stack{2};
    while (!stack.empty()) {
        const int r = stack.back();
        stack.pop_back();
        int from = r;
        const char* field = "SN";
        for (int s = rows[r].sn; s != 0; s = rows[s].bn) {
            need(!reached[s], from, field, row_text(s) + " is reached twice (the tree loops)");
            reached[s] = true;
            need(rows[s].fn == r, s, "FN",
                 std::to_string(rows[s].fn) + ", but the row is a son of row " + std::to_string(r));
            need(!is_upic_node(rows[s].kind) || rows[s].hfn >= 2, s, "HFN",
                 std::to_string(rows[s].hfn) +
                     "; a son's pivot attaches to a hinge row (2 or more)");
            stack.push_back(s);
            from = s;
            field = "BN";
        }
    }
    for (int r = 3; r <= last; ++r) {
        need(!is_node(rows[r].kind) || reached[r], r, "FN",
             std::to_string(rows[r].fn) + "; the node is not in the tree from row 2");
    }
}

} // namespace

// Checks rows 2..last (rows[0] and rows[1] are not looked at) as layouts.md section 3 defines
// them; throws RowFault for the first fault, naming the row and the field.
void check_rows(const std::vector<Row>& rows, const C6& own_a) {
    const int last = static_cast<int>(rows.size()) - 1;
    for (int r = 2; r <= last; ++r) {
        const Row& row = rows[r];
        const char* set = first_set_field(row);
        if (row.kind == k_free) {
            need(row.n == C6{} && set == nullptr, r, row.n != C6{} ? "N" : set,
                 "a free row (KIND X'FF') holds nothing else, but the row is " + hex(encode(row)));
        } else if (row.kind == k_prefix) {
            check_prefix_row(rows, r, own_a, set);
        } else {
            check_node_row(rows, r);
        }
    }
    if (last < SpicArray::principal_row) {
        return; // an empty SPIC: the header only
    }
    const Row& root = rows[2];
    need(is_upic_node(root.kind), 2, "KIND",
         std::string("the principal node is a UPIC node, not ") +
             spic_row_kind_name(SpicRowKind{root.kind}));
    need(root.fn == 0 && root.bn == 0 && root.hfn == 0, 2,
         root.fn != 0 ? "FN" : (root.bn != 0 ? "BN" : "HFN"),
         "the principal node has no father, brother or hinge in a father");
    check_tree(rows);
    // Section 1: a label's name is not that of a UPIC node of its SPIC.
    for (int r = 2; r <= last; ++r) {
        for (int q = 2; q <= last && rows[r].kind == k_label; ++q) {
            if (is_upic_node(rows[q].kind) && rows[q].n == rows[r].n) {
                need(false, r, "N",
                     "the label " + c6_text(rows[r].n) + " is the name of UPIC node row " +
                         std::to_string(q));
            }
        }
    }
}

} // namespace anim::spic_rows
