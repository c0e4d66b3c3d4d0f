// Tests of the activity and camera instruction tables (docs/layouts.md sections 7 and 8; thesis
// l. 3375-3560 and 3748-4034): the 52-byte main and continuation rows byte for byte, f0 order
// with CONT rewritten on re-sort (R-T4), the camera's gap rows and overlap refusal (R-K1, R-K3),
// growth by copy, the library form and each refusal of load with its message.
#include "animsys/core/activity_table.h"
#include "tests/support/animsys_area.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

using test::Area;
using test::Bytes;
using test::cat;
using test::error_of;

// C6 fields, EBCDIC.
Bytes blank6() {
    return Bytes(6, 0x40);
}
Bytes cont_mark() { // *CONT
    return {0x5C, 0xC3, 0xD6, 0xD5, 0xE3, 0x40};
}
Bytes PATH1() {
    return {0xD7, 0xC1, 0xE3, 0xC8, 0xF1, 0x40};
}
Bytes WALK1() {
    return {0xE6, 0xC1, 0xD3, 0xD2, 0xF1, 0x40};
}

Activity walk1() {
    return Activity{.name = "WALK1",
                    .cel = 1,
                    .sequence = "BMWLK",
                    .f0 = 1,
                    .ff = 48,
                    .e0 = {1.0, -2.0, 0.0, 1.0},
                    .ef = {4.0, -2.0, 90.0, 0.5},
                    .cont = Continuation{.mask = {},
                                         .tcc = "PATH1",
                                         .rcc = "",
                                         .scc = "",
                                         .tie_down_x = 0.5,
                                         .tie_down_y = -0.25,
                                         .acc = "ATT1"}};
}

Activity simple(std::string name, std::uint16_t f0, bool cont) {
    Activity a{.name = std::move(name),
               .cel = 2,
               .sequence = "RUN",
               .f0 = f0,
               .ff = static_cast<std::uint16_t>(f0 + 10)};
    if (cont) {
        a.cont = Continuation{.mask = {}, .tcc = "PATH1"};
    }
    return a;
}

// R-T4: the 14 columns of the main row and the continuation row's columns 7-12.
TEST(ActivityTable, RT4MainAndContinuationRowsAreByteExact) {
    Area t;
    ActivityTable table = ActivityTable::create(t.area, "STREET", 4);
    EXPECT_EQ(table.add(walk1()), 1);
    const std::uint32_t base = t.area.address(table.handle());
    EXPECT_EQ(t.bytes(base, 8), (Bytes{0, 4, 0, 2, 0, 52, 0, 0}));
    EXPECT_EQ(t.bytes(base + 8, 52),
              cat({WALK1(),
                   {0x00, 0x01},
                   {0xC2, 0xD4, 0xE6, 0xD3, 0xD2, 0x40},
                   {0x00, 0x01},
                   {0x41, 0x10, 0, 0, 0xC1, 0x20, 0, 0, 0, 0, 0, 0, 0x41, 0x10, 0, 0},
                   {0x41, 0x40, 0, 0, 0xC1, 0x20, 0, 0, 0x42, 0x5A, 0, 0, 0x40, 0x80, 0, 0},
                   {0x00, 0x02},
                   {0x00, 0x30}}));
    EXPECT_EQ(t.bytes(base + 60, 52), cat({cont_mark(),
                                           blank6(),
                                           blank6(),
                                           PATH1(),
                                           blank6(),
                                           blank6(),
                                           {0x40, 0x80, 0, 0, 0xC0, 0x40, 0, 0},
                                           {0xC1, 0xE3, 0xE3, 0xF1, 0x40, 0x40},
                                           {0x00, 0x00}}));
    EXPECT_EQ(table.find("WALK1"), walk1());
    EXPECT_EQ(t.area.flags(table.handle()) & flag_modified, flag_modified);
}

// R-T4: "ordered by FN°"; each continuation follows its main row, CONT = main row + 1.
TEST(ActivityTable, RT4RowsStayInF0OrderAndContIsRewrittenOnReSort) {
    Area t;
    ActivityTable table = ActivityTable::create(t.area, "STREET", 8);
    const auto cont_of = [&](int row) { return t.core().load_u16(table.row_address(row) + 48); };
    const auto name_at = [&](int row) { return c6_text(t.core().view(table.row_address(row), 6)); };
    EXPECT_EQ(table.add(simple("A", 10, true)), 1);
    EXPECT_EQ(cont_of(1), 2);
    EXPECT_EQ(table.add(simple("B", 1, false)), 1);
    EXPECT_EQ(name_at(2), "A");
    EXPECT_EQ(cont_of(2), 3); // the pair moved down: CONT rewritten
    EXPECT_EQ(name_at(3), "*CONT");
    EXPECT_EQ(table.add(simple("C", 5, true)), 2);
    EXPECT_EQ(table.add(simple("D", 5, false)), 4); // after C, of the same f0
    EXPECT_EQ(cont_of(1), 0);
    EXPECT_EQ(cont_of(2), 3);
    EXPECT_EQ(cont_of(4), 0);
    EXPECT_EQ(name_at(5), "A");
    EXPECT_EQ(cont_of(5), 6);
    EXPECT_EQ(table.rows_used(), 6);
    Activity a = *table.find("A");
    a.f0 = 2;
    table.update(a); // B 1, A 2-3, C 4-5, D 6
    EXPECT_EQ(table.row_of("A"), 2);
    EXPECT_EQ(cont_of(2), 3);
    EXPECT_EQ(name_at(4), "C");
    EXPECT_EQ(cont_of(4), 5);
    EXPECT_EQ(name_at(6), "D");
    table.remove("C");
    EXPECT_EQ(table.rows_used(), 4);
    EXPECT_EQ(name_at(4), "D");
    EXPECT_EQ(t.bytes(table.row_address(5), 104), Bytes(104, 0));
    std::vector<std::string> names;
    for (const Activity& x : table.activities()) {
        names.push_back(x.name);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"B", "A", "D"}));
}

TEST(ActivityTable, BadActivitiesAreRefusedAndCoreIsUnchanged) {
    Area t;
    ActivityTable table = ActivityTable::create(t.area, "STREET", 4);
    (void)table.add(walk1());
    const Bytes before = t.bytes(t.area.address(table.handle()), 8 + 4 * 52);
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.add(walk1()); }),
              "activity table STREET: activity WALK1 is already in the scene");
    Activity a = simple("LATE", 20, false);
    a.ff = 10;
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.add(a); }),
              "activity table STREET: activity LATE: f0 20 is after ff 10");
    a = simple("MASKED", 1, true);
    a.cont->mask = {"", "MASK1"};
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.add(a); }),
              "activity table STREET: activity MASKED: mask: an activity has no mask");
    a = simple("RETREAT", 1, false);
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.add(a); }),
              "activity table STREET: activity RETREAT: NAME: NAME RETREAT IS LONGER THAN 6 "
              "CHARACTERS");
    a = simple("FLAT", 1, false);
    a.ef[3] = 0.0;
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.add(a); }),
              "activity table STREET: activity FLAT: S: a scale factor is more than 0");
    EXPECT_EQ(t.bytes(t.area.address(table.handle()), 8 + 4 * 52), before);
}

// R-U4: a full table is copied into a larger one; the handle is kept.
TEST(ActivityTable, RU4GrowsByCopyWhenFull) {
    Area t;
    ActivityTable table = ActivityTable::create(t.area, "CHAOS", 1);
    const ArrayHandle handle = table.handle();
    const std::uint32_t old_block = t.area.block_origin(handle);
    (void)table.add(simple("A", 1, true)); // 2 rows: NA 1 -> 5
    EXPECT_EQ(table.rows_allowed(), 5);
    EXPECT_NE(t.area.block_origin(handle), old_block);
    (void)table.add(simple("B", 2, true));
    (void)table.add(simple("C", 3, true)); // 6 rows: NA 5 -> 9
    EXPECT_EQ(table.handle(), handle);
    EXPECT_EQ(table.rows_allowed(), 9);
    EXPECT_EQ(table.rows_used(), 6);
    EXPECT_EQ(table.find("A"), simple("A", 1, true));
    EXPECT_EQ(t.core().load_u16(table.row_address(5) + 48), 6);
}

TEST(ActivityTable, LibraryFormRoundTripsAndLoadChecksEveryRow) {
    Area t;
    ActivityTable table = ActivityTable::create(t.area, "STREET", 6);
    (void)table.add(walk1());
    (void)table.add(simple("B", 5, false));
    (void)table.add(simple("C", 9, true));
    const Bytes item = table.item_bytes();
    EXPECT_EQ(item.size(), 8U + 5U * 52U);
    ActivityTable copy = ActivityTable::load(t.area, "STRCPY", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(copy.rows_allowed(), 6);
    EXPECT_EQ(copy.activities(), table.activities());
    const std::size_t blocks = t.area.blocks().size();
    const auto load_error = [&](const Bytes& bytes) {
        return error_of<emu::InputError>([&] { (void)ActivityTable::load(t.area, "BAD", bytes); });
    };
    const auto row = [](int r) { return 8U + 52U * static_cast<std::size_t>(r - 1); };
    Bytes b = item;
    b[5] = 48;
    EXPECT_EQ(load_error(b), "activity table BAD: header, row width: 48 where 52 is required");
    b = item;
    b[row(1) + 49] = 3;
    EXPECT_EQ(load_error(b),
              "activity table BAD: row 1, CONT: 3 does not point at the next row, 2");
    b = item;
    b[row(3) + 49] = 4; // B points at C's main row
    EXPECT_EQ(load_error(b), "activity table BAD: row 3, CONT: row 4 is not a *CONT row");
    b = item;
    b[row(1) + 49] = 0; // row 2 is now a *CONT row no main row points at
    EXPECT_EQ(load_error(b),
              "activity table BAD: row 2, NAME: a *CONT row that no main row points at");
    b = item;
    b[row(3) + 15] = 30; // B's f0 30 > ff 15
    EXPECT_EQ(load_error(b), "activity table BAD: row 3, f0: 30 is after ff 15");
    b = item;
    b[row(3) + 15] = 12; // B (f0 12, ff 20) above C (f0 9)
    b[row(3) + 51] = 20;
    EXPECT_EQ(load_error(b),
              "activity table BAD: row 4, f0: 9 is before the f0 12 of the row above");
    b = item;
    std::copy_n(item.begin() + row(1), 6, b.begin() + row(3)); // B renamed WALK1
    EXPECT_EQ(load_error(b), "activity table BAD: row 3, NAME: WALK1 is in the scene twice");
    b = item;
    b[row(2) + 6] = 0xC1; // a mask in an activity's continuation row
    EXPECT_EQ(load_error(b),
              "activity table BAD: row 2, mask: an activity's continuation row has no mask");
    b = item;
    b[row(1) + 28] = 0; // S0 = 0
    b[row(1) + 29] = 0;
    EXPECT_EQ(load_error(b), "activity table BAD: row 1, E0 S: a scale factor is more than 0");
    b = item;
    b[3] = 6;
    EXPECT_EQ(load_error(b),
              "activity table BAD: header, NU: 6 rows need 320 bytes; the item is 268");
    EXPECT_EQ(t.area.blocks().size(), blocks);
}

CameraInstruction hold(std::string name, std::uint16_t f0, std::uint16_t ff) {
    return CameraInstruction{.name = std::move(name), .f0 = f0, .ff = ff};
}

// R-K1, R-K2: column 2 tracks an activity; the mask is a UPIC in continuation column 6.
TEST(CameraTable, RK1MainRowAndMaskAreByteExact) {
    Area t;
    CameraTable table = CameraTable::create(t.area, "STREET", 4);
    const CameraInstruction pan{.name = "PAN1",
                                .tracked = "WALK1",
                                .flags = camera_tracked_fill,
                                .f0 = 1,
                                .ff = 24,
                                .e0 = {0.0, 0.0, 0.0, 1.0},
                                .ef = {2.0, 0.0, 0.0, 2.0},
                                .cont = Continuation{.mask = {"", "MASK1"}, .tcc = "PATH1"}};
    EXPECT_EQ(table.add(pan), 1);
    const std::uint32_t base = t.area.address(table.handle());
    EXPECT_EQ(t.bytes(base, 8), (Bytes{0, 4, 0, 2, 0, 52, 0, 0}));
    EXPECT_EQ(t.bytes(base + 8, 52),
              cat({{0xD7, 0xC1, 0xD5, 0xF1, 0x40, 0x40},
                   WALK1(),
                   {0x40, 0x00},
                   {0x00, 0x01},
                   {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x41, 0x10, 0, 0},
                   {0x41, 0x20, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x41, 0x20, 0, 0},
                   {0x00, 0x02},
                   {0x00, 0x18}}));
    EXPECT_EQ(t.bytes(base + 60, 52), cat({cont_mark(),
                                           blank6(),
                                           {0xD4, 0xC1, 0xE2, 0xD2, 0xF1, 0x40},
                                           PATH1(),
                                           blank6(),
                                           blank6(),
                                           Bytes(8, 0),
                                           blank6(),
                                           {0x00, 0x00}}));
    EXPECT_EQ(table.instructions(), std::vector<CameraInstruction>{pan});
}

// R-K3: two vacant rows flagged X'80' stand at a gap; they go when the gap is filled.
TEST(CameraTable, RK3GapsGetTwoVacantRows) {
    Area t;
    CameraTable table = CameraTable::create(t.area, "STREET", 2);
    EXPECT_EQ(table.add(hold("HLD1", 1, 24)), 1);
    EXPECT_EQ(table.add(hold("HLD2", 31, 48)), 4); // grows: 4 rows
    EXPECT_EQ(table.rows_used(), 4);
    const Bytes vacant = cat(
        {blank6(), blank6(), {0x80, 0x00}, {0x00, 0x19}, Bytes(32, 0), {0x00, 0x00}, {0x00, 0x1E}});
    EXPECT_EQ(t.bytes(table.row_address(2), 52), vacant);
    EXPECT_EQ(t.bytes(table.row_address(3), 52), vacant);
    EXPECT_EQ(table.instructions().size(), 2U);
    EXPECT_EQ(table.at_frame(30), std::nullopt);
    EXPECT_EQ(table.at_frame(40)->name, "HLD2");
    EXPECT_EQ(table.add(hold("HLD3", 25, 30)), 2); // contiguous now: no vacant rows
    EXPECT_EQ(table.rows_used(), 3);
    EXPECT_EQ(t.core().load_u8(table.row_address(2) + 12), 0);
    EXPECT_EQ(t.bytes(table.row_address(4), 52), Bytes(52, 0));
    table.remove(25);
    EXPECT_EQ(table.rows_used(), 4);
    EXPECT_EQ(t.bytes(table.row_address(3), 52), vacant);
}

// R-K3: "Frame ranges must never overlap"; the message names both instructions.
TEST(CameraTable, RK3OverlapIsRefusedNamingBoth) {
    Area t;
    CameraTable table = CameraTable::create(t.area, "STREET", 6);
    (void)table.add(hold("HLD1", 1, 24));
    (void)table.add(hold("HLD2", 31, 48));
    const Bytes before = t.bytes(t.area.address(table.handle()), 8 + 6 * 52);
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.add(hold("ZOOM", 20, 35)); }),
              "camera table STREET: camera instruction ZOOM (frames 20-35) overlaps HLD1 "
              "(frames 1-24)");
    CameraInstruction vacant = hold("X", 25, 26);
    vacant.flags = camera_vacant;
    EXPECT_THROW((void)table.add(vacant), ArrayError);
    CameraInstruction untracked = hold("PAN", 25, 30);
    untracked.flags = camera_tracked_fill;
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.add(untracked); }),
              "camera table STREET: camera instruction PAN: flags: X'40' without a tracked "
              "activity");
    EXPECT_EQ(t.bytes(t.area.address(table.handle()), 8 + 6 * 52), before);
}

TEST(CameraTable, LibraryFormRoundTripsAndLoadChecksTheGapRule) {
    Area t;
    CameraTable table = CameraTable::create(t.area, "STREET", 8);
    (void)table.add(hold("HLD1", 1, 24));
    CameraInstruction pan = hold("PAN", 31, 48);
    pan.cont = Continuation{.mask = {"MAN1", "HEAD"}};
    (void)table.add(pan);
    const Bytes item = table.item_bytes();
    EXPECT_EQ(item.size(), 8U + 5U * 52U);
    CameraTable copy = CameraTable::load(t.area, "STRCPY", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(copy.instructions(), table.instructions());
    const auto load_error = [&](const Bytes& bytes) {
        return error_of<emu::InputError>([&] { (void)CameraTable::load(t.area, "BAD", bytes); });
    };
    const auto row = [](int r) { return 8U + 52U * static_cast<std::size_t>(r - 1); };
    // Without its vacant rows the gap breaks the rule.
    Bytes b(item.begin(), item.begin() + 8);
    b.insert(b.end(), item.begin() + row(1), item.begin() + row(2));
    b.insert(b.end(), item.begin() + row(4), item.end());
    b[3] = 3;
    b[8 + 52 + 49] = 3; // PAN's CONT, now in row 2
    EXPECT_EQ(load_error(b), "camera table BAD: row 2, flags: the vacant rows are not where the "
                             "gap rule puts them (two X'80' rows at each gap between "
                             "instructions, none elsewhere)");
    b = item;
    b[row(2) + 51] = 29; // a vacant row's ff is not the gap's bound
    EXPECT_EQ(load_error(b).rfind("camera table BAD: row 2, flags: the vacant rows", 0), 0U);
    b = item;
    b[row(2)] = 0xC1; // a named vacant row
    EXPECT_EQ(load_error(b), "camera table BAD: row 2, flags: a vacant row (X'80') has blank "
                             "names, E zero and no continuation");
    b = item;
    b[row(4) + 15] = 20; // PAN from frame 20 overlaps HLD1
    EXPECT_EQ(load_error(b), "camera table BAD: row 4, f0: frames 20-48 of PAN overlap or "
                             "precede frames 1-24 of HLD1");
    b = item;
    b[row(1) + 12] = 0x40; // X'40' without a tracked activity
    EXPECT_EQ(load_error(b), "camera table BAD: row 1, flags: X'40' without a tracked activity");
    b = item;
    std::fill_n(b.begin() + static_cast<std::ptrdiff_t>(row(5) + 12), 6, 0x40); // mask B blank
    EXPECT_EQ(load_error(b), "camera table BAD: row 5, mask B: a mask is a UPIC, A and B");
}

} // namespace
} // namespace anim
