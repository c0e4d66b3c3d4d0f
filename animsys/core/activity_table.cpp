// The activity and camera instruction tables in core: thesis l. 3375-3560 (the activity table's
// columns and its continuation row), l. 3748-4034 (the camera table, masks, the ordering by frame
// range, overlaps refused, two vacant flagged rows at a gap) and docs/layouts.md sections 7 and 8.
// A change re-lays the table: the rows are read from core, the new order is computed, every row
// is checked and encoded, room is made, and only then are the rows written back, so a refused or
// failed change leaves core as it was. Re-laying rewrites every CONT as the main row + 1.
#include "animsys/core/activity_table.h"

#include "animsys/core/routines.h"

#include "emulator/core/error.h"
#include "emulator/hfp/hfp.h"

#include <algorithm>

namespace anim {

namespace {

constexpr std::size_t w = activity_row_bytes;
constexpr int max_frame = 32'767;

C6 cont_mark() {
    return c6_name("*CONT", true);
}

bool is_cont_row(std::span<const std::uint8_t> row) {
    const C6 mark = cont_mark();
    return std::equal(mark.begin(), mark.end(), row.begin());
}

using Rows = std::vector<std::uint8_t>;

// --- encoding (ArrayError: the caller's data) ---

void put_envelope(std::span<std::uint8_t> row, std::size_t offset, const Envelope& e,
                  const std::string& what, const char* which) {
    static constexpr std::array<const char*, 4> parts{"Dx", "Dy", "Dtheta", "S"};
    for (std::size_t i = 0; i < 4; ++i) {
        put_u32(row, offset + 4 * i, e_bits(e[i], what, std::string(which) + " " + parts[i]));
    }
}

void check_range(const std::string& what, std::uint16_t f0, std::uint16_t ff, const Envelope& e0,
                 const Envelope& ef) {
    if (f0 < 1 || f0 > max_frame || ff > max_frame) {
        throw ArrayError(what + ": f0 " + std::to_string(f0) + ", ff " + std::to_string(ff) +
                         ": frames are 1 to 32767");
    }
    if (f0 > ff) {
        throw ArrayError(what + ": f0 " + std::to_string(f0) + " is after ff " +
                         std::to_string(ff));
    }
    if (!(e0[3] > 0.0) || !(ef[3] > 0.0)) {
        throw ArrayError(what + ": S: a scale factor is more than 0");
    }
}

Rows continuation_row(const Continuation& c, bool camera, const std::string& what) {
    Rows row(w, 0);
    put_c6(row, 0, cont_mark());
    if (!camera && (!c.mask.a.empty() || !c.mask.b.empty())) {
        throw ArrayError(what + ": mask: an activity has no mask");
    }
    if (!c.mask.a.empty() && c.mask.b.empty()) {
        throw ArrayError(what + ": mask: a mask is a UPIC, A and B");
    }
    put_c6(row, 6, c6_field(c.mask.a, true, what, "mask A"));
    put_c6(row, 12, c6_field(c.mask.b, true, what, "mask B"));
    put_c6(row, 18, c6_field(c.tcc, true, what, "TCC"));
    put_c6(row, 24, c6_field(c.rcc, true, what, "RCC"));
    put_c6(row, 30, c6_field(c.scc, true, what, "SCC"));
    put_u32(row, 36, e_bits(c.tie_down_x, what, "TDx"));
    put_u32(row, 40, e_bits(c.tie_down_y, what, "TDy"));
    put_c6(row, 44, c6_field(c.acc, true, what, "ACC"));
    return row; // CONT (offset 50) 0: reserved
}

void append(Rows& rows, const Rows& row) {
    rows.insert(rows.end(), row.begin(), row.end());
}

Rows encode_activities(const std::vector<Activity>& list, const std::string& table) {
    Rows rows;
    for (const Activity& a : list) {
        const std::string what = table + ": activity " + a.name;
        Rows row(w, 0);
        put_c6(row, 0, c6_field(a.name, false, what, "NAME"));
        if (a.cel < 1) {
            throw ArrayError(what + ": cel level " + std::to_string(a.cel) + " is not 1 or more");
        }
        put_u16(row, 6, static_cast<std::uint16_t>(a.cel));
        put_c6(row, 8, c6_field(a.sequence, false, what, "sequence"));
        check_range(what, a.f0, a.ff, a.e0, a.ef);
        put_u16(row, 14, a.f0);
        put_envelope(row, 16, a.e0, what, "E0");
        put_envelope(row, 32, a.ef, what, "Ef");
        const int main_row = static_cast<int>(rows.size() / w) + 1;
        put_u16(row, 48, a.cont ? static_cast<std::uint16_t>(main_row + 1) : 0);
        put_u16(row, 50, a.ff);
        append(rows, row);
        if (a.cont) {
            append(rows, continuation_row(*a.cont, false, what));
        }
    }
    return rows;
}

Rows vacant_row(std::uint16_t f0, std::uint16_t ff) {
    Rows row(w, 0);
    put_c6(row, 0, blank_c6());
    put_c6(row, 6, blank_c6());
    row[12] = camera_vacant;
    put_u16(row, 14, f0);
    put_u16(row, 50, ff);
    return row;
}

Rows encode_cameras(const std::vector<CameraInstruction>& list, const std::string& table) {
    Rows rows;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const CameraInstruction& c = list[i];
        const std::string what = table + ": camera instruction " + c.name;
        if (i > 0 && c.f0 != list[i - 1].ff + 1) {
            const auto f0 = static_cast<std::uint16_t>(list[i - 1].ff + 1);
            const auto ff = static_cast<std::uint16_t>(c.f0 - 1);
            append(rows, vacant_row(f0, ff));
            append(rows, vacant_row(f0, ff));
        }
        Rows row(w, 0);
        put_c6(row, 0, c6_field(c.name, false, what, "NAME"));
        put_c6(row, 6, c6_field(c.tracked, true, what, "tracked activity"));
        if ((c.flags & ~camera_tracked_fill) != 0) {
            throw ArrayError(what + ": flags: only X'40' (filled from the tracked activity) is "
                                    "set by the user");
        }
        if ((c.flags & camera_tracked_fill) != 0 && c.tracked.empty()) {
            throw ArrayError(what + ": flags: X'40' without a tracked activity");
        }
        row[12] = c.flags;
        check_range(what, c.f0, c.ff, c.e0, c.ef);
        put_u16(row, 14, c.f0);
        put_envelope(row, 16, c.e0, what, "E0");
        put_envelope(row, 32, c.ef, what, "Ef");
        const int main_row = static_cast<int>(rows.size() / w) + 1;
        put_u16(row, 48, c.cont ? static_cast<std::uint16_t>(main_row + 1) : 0);
        put_u16(row, 50, c.ff);
        append(rows, row);
        if (c.cont) {
            append(rows, continuation_row(*c.cont, true, what));
        }
    }
    return rows;
}

// --- decoding (emu::InputError naming the item, the row and the field) ---

struct Pair {
    int row = 0;
    std::span<const std::uint8_t> main;
    std::span<const std::uint8_t> cont; // empty: none
};

[[noreturn]] void bad(const std::string& what, int row, const std::string& field,
                      const std::string& problem) {
    throw emu::InputError(what + ": row " + std::to_string(row) + ", " + field + ": " + problem);
}

std::vector<Pair> split_pairs(std::span<const std::uint8_t> rows, int nu, const std::string& what) {
    std::vector<Pair> pairs;
    for (int r = 1; r <= nu; ++r) {
        const auto row = rows.subspan(static_cast<std::size_t>(r - 1) * w, w);
        if (is_cont_row(row)) {
            bad(what, r, "NAME", "a *CONT row that no main row points at");
        }
        const int cont = get_u16(row, 48);
        if (cont == 0) {
            pairs.push_back({r, row, {}});
            continue;
        }
        if (cont != r + 1) {
            bad(what, r, "CONT",
                std::to_string(cont) + " does not point at the next row, " + std::to_string(r + 1));
        }
        if (r + 1 > nu) {
            bad(what, r, "CONT",
                "row " + std::to_string(r + 1) + " is past NU " + std::to_string(nu));
        }
        const auto next = rows.subspan(static_cast<std::size_t>(r) * w, w);
        if (!is_cont_row(next)) {
            bad(what, r, "CONT", "row " + std::to_string(r + 1) + " is not a *CONT row");
        }
        pairs.push_back({r, row, next});
        ++r;
    }
    return pairs;
}

std::string name_field(std::span<const std::uint8_t> row, std::size_t offset, bool blank_ok,
                       const std::string& what, int r, const char* field) {
    const C6 c6 = get_c6(row, offset);
    if (!is_c6_name(c6, blank_ok)) {
        bad(what, r, field,
            c6_display(c6) + (blank_ok ? " is not a name or blank" : " is not a name"));
    }
    return c6_text(c6);
}

double e_field(std::span<const std::uint8_t> row, std::size_t offset, const std::string& what,
               int r, const std::string& field) {
    const std::uint32_t bits = get_u32(row, offset);
    if (!is_stored_e(bits)) {
        bad(what, r, field, "not a normalised short floating-point number");
    }
    return emu::from_hfp_short(bits);
}

Envelope envelope_field(std::span<const std::uint8_t> row, std::size_t offset,
                        const std::string& what, int r, const char* which) {
    static constexpr std::array<const char*, 4> parts{"Dx", "Dy", "Dtheta", "S"};
    Envelope e{};
    for (std::size_t i = 0; i < 4; ++i) {
        e[i] = e_field(row, offset + 4 * i, what, r, std::string(which) + " " + parts[i]);
    }
    if (!(e[3] > 0.0)) {
        bad(what, r, std::string(which) + " S", "a scale factor is more than 0");
    }
    return e;
}

void frames_field(std::span<const std::uint8_t> row, const std::string& what, int r,
                  std::uint16_t& f0, std::uint16_t& ff) {
    f0 = get_u16(row, 14);
    ff = get_u16(row, 50);
    if (f0 < 1 || f0 > max_frame) {
        bad(what, r, "f0", std::to_string(f0) + " is not a frame (1 to 32767)");
    }
    if (ff > max_frame) {
        bad(what, r, "ff", std::to_string(ff) + " is not a frame (1 to 32767)");
    }
    if (f0 > ff) {
        bad(what, r, "f0", std::to_string(f0) + " is after ff " + std::to_string(ff));
    }
}

Continuation decode_continuation(std::span<const std::uint8_t> row, bool camera,
                                 const std::string& what, int r) {
    Continuation c;
    c.mask.a = name_field(row, 6, true, what, r, "mask A");
    c.mask.b = name_field(row, 12, true, what, r, "mask B");
    if (!camera && (!c.mask.a.empty() || !c.mask.b.empty())) {
        bad(what, r, "mask", "an activity's continuation row has no mask");
    }
    if (!c.mask.a.empty() && c.mask.b.empty()) {
        bad(what, r, "mask B", "a mask is a UPIC, A and B");
    }
    c.tcc = name_field(row, 18, true, what, r, "TCC");
    c.rcc = name_field(row, 24, true, what, r, "RCC");
    c.scc = name_field(row, 30, true, what, r, "SCC");
    c.tie_down_x = e_field(row, 36, what, r, "TDx");
    c.tie_down_y = e_field(row, 40, what, r, "TDy");
    c.acc = name_field(row, 44, true, what, r, "ACC");
    if (get_u16(row, 50) != 0) {
        bad(what, r, "CONT", "a continuation row's CONT is 0 (reserved)");
    }
    return c;
}

std::vector<Activity> decode_activities(std::span<const std::uint8_t> rows, int nu,
                                        const std::string& what) {
    std::vector<Activity> list;
    for (const Pair& p : split_pairs(rows, nu, what)) {
        Activity a;
        a.name = name_field(p.main, 0, false, what, p.row, "NAME");
        a.cel = static_cast<std::int16_t>(get_u16(p.main, 6));
        if (a.cel < 1) {
            bad(what, p.row, "cel level", std::to_string(a.cel) + " is not 1 or more");
        }
        a.sequence = name_field(p.main, 8, false, what, p.row, "sequence");
        frames_field(p.main, what, p.row, a.f0, a.ff);
        a.e0 = envelope_field(p.main, 16, what, p.row, "E0");
        a.ef = envelope_field(p.main, 32, what, p.row, "Ef");
        if (!p.cont.empty()) {
            a.cont = decode_continuation(p.cont, false, what, p.row + 1);
        }
        if (!list.empty() && a.f0 < list.back().f0) {
            bad(what, p.row, "f0",
                std::to_string(a.f0) + " is before the f0 " + std::to_string(list.back().f0) +
                    " of the row above");
        }
        for (const Activity& other : list) {
            if (other.name == a.name) {
                bad(what, p.row, "NAME", a.name + " is in the scene twice");
            }
        }
        list.push_back(a);
    }
    return list;
}

std::vector<CameraInstruction> decode_cameras(std::span<const std::uint8_t> rows, int nu,
                                              const std::string& what) {
    std::vector<CameraInstruction> list;
    for (const Pair& p : split_pairs(rows, nu, what)) {
        CameraInstruction c;
        c.flags = p.main[12];
        if (p.main[13] != 0) {
            bad(what, p.row, "byte 14", "not zero");
        }
        if ((c.flags & camera_vacant) != 0) {
            // A vacant gap row: X'80' alone, blank names, E zero, no continuation.
            const bool e_zero = std::all_of(p.main.begin() + 16, p.main.begin() + 48,
                                            [](std::uint8_t b) { return b == 0; });
            if (c.flags != camera_vacant || !is_blank_c6(p.main.subspan(0, 6)) ||
                !is_blank_c6(p.main.subspan(6, 6)) || !e_zero || !p.cont.empty()) {
                bad(what, p.row, "flags",
                    "a vacant row (X'80') has blank names, E zero and no continuation");
            }
            continue;
        }
        if ((c.flags & ~camera_tracked_fill) != 0) {
            bad(what, p.row, "flags", "bits other than X'80' and X'40' are set");
        }
        c.name = name_field(p.main, 0, false, what, p.row, "NAME");
        c.tracked = name_field(p.main, 6, true, what, p.row, "tracked activity");
        if ((c.flags & camera_tracked_fill) != 0 && c.tracked.empty()) {
            bad(what, p.row, "flags", "X'40' without a tracked activity");
        }
        frames_field(p.main, what, p.row, c.f0, c.ff);
        c.e0 = envelope_field(p.main, 16, what, p.row, "E0");
        c.ef = envelope_field(p.main, 32, what, p.row, "Ef");
        if (!p.cont.empty()) {
            c.cont = decode_continuation(p.cont, true, what, p.row + 1);
        }
        if (!list.empty() && c.f0 <= list.back().ff) {
            bad(what, p.row, "f0",
                "frames " + std::to_string(c.f0) + "-" + std::to_string(c.ff) + " of " + c.name +
                    " overlap or precede frames " + std::to_string(list.back().f0) + "-" +
                    std::to_string(list.back().ff) + " of " + list.back().name);
        }
        list.push_back(c);
    }
    // The vacant rows must be exactly the ones the gap rule gives.
    const Rows expected = encode_cameras(list, what);
    const auto actual = rows.first(static_cast<std::size_t>(nu) * w);
    if (!std::equal(expected.begin(), expected.end(), actual.begin(), actual.end())) {
        std::size_t i = 0;
        while (i < expected.size() && i < actual.size() && expected[i] == actual[i]) {
            ++i;
        }
        bad(what, static_cast<int>(i / w) + 1, "flags",
            "the vacant rows are not where the gap rule puts them (two X'80' rows at each gap "
            "between instructions, none elsewhere)");
    }
    return list;
}

} // namespace

// --- the activity table ---

ActivityTable ActivityTable::create(ArrayArea& area, std::string_view scene, int rows) {
    const Entry called(area, Group::array_io);
    return {area, create_table(area, ArrayKind::activity_table,
                               {.a = std::string(scene), .b = "", .frame = 0}, rows,
                               activity_row_bytes, activity_row_bytes)};
}

ActivityTable::ActivityTable(ArrayArea& area, ArrayHandle handle)
    : RowTable(area, handle, ArrayKind::activity_table, activity_row_bytes) {}

namespace {

int checked_nu(std::span<const std::uint8_t> bytes, const std::string& what, int nu) {
    if (bytes.size() != table_header_bytes + w * static_cast<std::size_t>(nu)) {
        throw emu::InputError(what + ": header, NU: " + std::to_string(nu) + " rows need " +
                              std::to_string(table_header_bytes + w * nu) + " bytes; the item is " +
                              std::to_string(bytes.size()));
    }
    return nu;
}

} // namespace

ActivityTable ActivityTable::load(ArrayArea& area, std::string_view scene,
                                  std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    const ArrayName name{.a = std::string(scene), .b = "", .frame = 0};
    const std::string what = item_what(ArrayKind::activity_table, name);
    (void)c6_field(scene, false, what, "name");
    const int nu =
        checked_nu(bytes, what, check_item_header(bytes, activity_row_bytes, "row width", what));
    (void)decode_activities(bytes.subspan(table_header_bytes), nu, what);
    return {area, store_item(area, ArrayKind::activity_table, name, bytes, activity_row_bytes)};
}

std::vector<Activity> ActivityTable::activities() const {
    const Rows rows = rows_bytes(1, rows_used());
    return decode_activities(rows, rows_used(), what());
}

void ActivityTable::store(const std::vector<Activity>& list) {
    replace_rows(encode_activities(list, what()));
}

int ActivityTable::add(const Activity& activity) {
    std::vector<Activity> list = activities();
    for (const Activity& a : list) {
        if (a.name == activity.name) {
            throw ArrayError(what() + ": activity " + activity.name + " is already in the scene");
        }
    }
    list.push_back(activity);
    std::stable_sort(list.begin(), list.end(),
                     [](const Activity& x, const Activity& y) { return x.f0 < y.f0; });
    store(list);
    return row_of(activity.name);
}

void ActivityTable::update(const Activity& activity) {
    std::vector<Activity> list = activities();
    const auto it = std::find_if(list.begin(), list.end(),
                                 [&](const Activity& a) { return a.name == activity.name; });
    if (it == list.end()) {
        throw ArrayError(what() + ": activity " + activity.name + " is not in the scene");
    }
    list.erase(it);
    list.push_back(activity);
    std::stable_sort(list.begin(), list.end(),
                     [](const Activity& x, const Activity& y) { return x.f0 < y.f0; });
    store(list);
}

void ActivityTable::remove(std::string_view name) {
    std::vector<Activity> list = activities();
    const auto it =
        std::find_if(list.begin(), list.end(), [&](const Activity& a) { return a.name == name; });
    if (it == list.end()) {
        throw ArrayError(what() + ": activity " + std::string(name) + " is not in the scene");
    }
    list.erase(it);
    store(list);
}

std::optional<Activity> ActivityTable::find(std::string_view name) const {
    for (const Activity& a : activities()) {
        if (a.name == name) {
            return a;
        }
    }
    return std::nullopt;
}

int ActivityTable::row_of(std::string_view name) const {
    int row = 1;
    for (const Activity& a : activities()) {
        if (a.name == name) {
            return row;
        }
        row += a.cont ? 2 : 1;
    }
    return 0;
}

// --- the camera instruction table ---

CameraTable CameraTable::create(ArrayArea& area, std::string_view scene, int rows) {
    const Entry called(area, Group::array_io);
    return {area, create_table(area, ArrayKind::camera_table,
                               {.a = std::string(scene), .b = "", .frame = 0}, rows,
                               activity_row_bytes, activity_row_bytes)};
}

CameraTable::CameraTable(ArrayArea& area, ArrayHandle handle)
    : RowTable(area, handle, ArrayKind::camera_table, activity_row_bytes) {}

CameraTable CameraTable::load(ArrayArea& area, std::string_view scene,
                              std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    const ArrayName name{.a = std::string(scene), .b = "", .frame = 0};
    const std::string what = item_what(ArrayKind::camera_table, name);
    (void)c6_field(scene, false, what, "name");
    const int nu =
        checked_nu(bytes, what, check_item_header(bytes, activity_row_bytes, "row width", what));
    (void)decode_cameras(bytes.subspan(table_header_bytes), nu, what);
    return {area, store_item(area, ArrayKind::camera_table, name, bytes, activity_row_bytes)};
}

std::vector<CameraInstruction> CameraTable::instructions() const {
    const Rows rows = rows_bytes(1, rows_used());
    return decode_cameras(rows, rows_used(), what());
}

void CameraTable::store(const std::vector<CameraInstruction>& list) {
    replace_rows(encode_cameras(list, what()));
}

int CameraTable::add(const CameraInstruction& instruction) {
    std::vector<CameraInstruction> list = instructions();
    for (const CameraInstruction& c : list) {
        if (instruction.f0 <= c.ff && c.f0 <= instruction.ff) {
            throw ArrayError(what() + ": camera instruction " + instruction.name + " (frames " +
                             std::to_string(instruction.f0) + "-" + std::to_string(instruction.ff) +
                             ") overlaps " + c.name + " (frames " + std::to_string(c.f0) + "-" +
                             std::to_string(c.ff) + ")");
        }
    }
    list.push_back(instruction);
    std::stable_sort(
        list.begin(), list.end(),
        [](const CameraInstruction& x, const CameraInstruction& y) { return x.f0 < y.f0; });
    store(list);
    const Rows rows = rows_bytes(1, rows_used());
    for (int r = 1; r <= rows_used(); ++r) {
        const auto row = std::span<const std::uint8_t>(rows).subspan((r - 1) * w, w);
        if (!is_cont_row(row) && (row[12] & camera_vacant) == 0 &&
            get_u16(row, 14) == instruction.f0) {
            return r;
        }
    }
    return 0;
}

void CameraTable::remove(std::uint16_t f0) {
    std::vector<CameraInstruction> list = instructions();
    const auto it = std::find_if(list.begin(), list.end(),
                                 [&](const CameraInstruction& c) { return c.f0 == f0; });
    if (it == list.end()) {
        throw ArrayError(what() + ": no camera instruction begins at frame " + std::to_string(f0));
    }
    list.erase(it);
    store(list);
}

std::optional<CameraInstruction> CameraTable::at_frame(std::uint16_t frame) const {
    for (const CameraInstruction& c : instructions()) {
        if (c.f0 <= frame && frame <= c.ff) {
            return c;
        }
    }
    return std::nullopt;
}

} // namespace anim
