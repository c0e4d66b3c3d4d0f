// Tests of the SPIC array in core (docs/layouts.md section 3; thesis section 3, l. 2129-2241,
// 2300-2320, 2536-2540): the MAN fragment of figs 3.6 and 3.9 byte for byte, the tree walk,
// labels, prefix rows for foreign A names, free rows, the continuation chain and its merge, the
// SPIC.LIB form and its checks, and the array area keeping continuation pointers right when it
// compacts or grows (section 13). Every byte is read from emulated core.
#include "animsys/core/spic_array.h"
#include "emulator/core/error.h"
#include "tests/support/animsys_area.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <string_view>
#include <vector>

namespace anim {
namespace {

using test::Area;
using test::Bytes;

bool has(const std::string& text, std::string_view part) {
    return text.find(part) != std::string::npos;
}

// The MAN fragment of fig 3.6a and fig 3.9: TORSO, the label *ARMS with *LEFT, BICEP, HAND,
// HEAD, and LFOOT, LTOE from the foreign SPIC MANB (l. 2536-2540) with their prefix row.
SpicArray build_man(ArrayArea& area, std::uint16_t estimate) {
    SpicArray man = SpicArray::create(area, "MAN", estimate);
    man.set_principal("TORSO");
    EXPECT_EQ(man.add_label(2, "ARMS"), 3);
    EXPECT_EQ(man.add_son(2, "HEAD", "", 3), 4);
    EXPECT_EQ(man.add_label(3, "LEFT"), 5);
    EXPECT_EQ(man.add_son(5, "BICEP", "", 4), 6); // HFN in TORSO, the nearest UPIC ancestor
    EXPECT_EQ(man.add_son(6, "HAND", "", 3), 7);
    EXPECT_EQ(man.add_son(2, "LFOOT", "MANB", 5), 9); // the prefix row MANB is row 8
    EXPECT_EQ(man.add_son(9, "LTOE", "MANB", 3), 10);
    return man;
}

std::vector<int> rows_of(const std::vector<SpicNode>& nodes) {
    std::vector<int> rows;
    for (const SpicNode& n : nodes) {
        rows.push_back(n.row);
    }
    return rows;
}

const Bytes free_row{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xFF, 0};

// R-S1, R-S3, R-S4: 16-byte rows, the header NA NU CP, node rows N FN SN HFN BN KIND AREF.
TEST(SpicArray, RS1RS3RS4ManFragmentIsByteExact) {
    Area t;
    SpicArray man = build_man(t.area, 12);
    const std::uint32_t base = t.area.address(man.handle());
    const Bytes block_header{0x00, 0x00, 0x00, 0xD8, // LEN 216 = 24 + 12 x 16
                             0x02, 0x80, 0x00, 0x10, // KIND SPIC, FLAGS modified, WIDTH 16
                             0xD4, 0xC1, 0xD5, 0x40, 0x40, 0x40, // MAN
                             0x40, 0x40, 0x40, 0x40, 0x40, 0x40, // B blank
                             0x00, 0x00, 0x00, 0x00};
    EXPECT_EQ(t.bytes(t.area.block_origin(man.handle()), 24), block_header);
    // clang-format off
    const Bytes expected{
        // row 1: NA 12, NU 10, CP 0, eight zero bytes
        0x00, 0x0C, 0x00, 0x0A, 0x00, 0x00, 0x00, 0x00, 0, 0, 0, 0, 0, 0, 0, 0,
        // row 2: TORSO, FN 0, SN 3, HFN 0, BN 0, KIND 00, AREF 0
        0xE3, 0xD6, 0xD9, 0xE2, 0xD6, 0x40, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
        // row 3: label ARMS (the star is not stored), FN 2, SN 5, HFN 0, BN 4, KIND 01
        0xC1, 0xD9, 0xD4, 0xE2, 0x40, 0x40, 0x00, 0x02, 0x00, 0x05, 0x00, 0x00, 0x00, 0x04, 0x01, 0x00,
        // row 4: HEAD, FN 2, SN 0, HFN 3, BN 9
        0xC8, 0xC5, 0xC1, 0xC4, 0x40, 0x40, 0x00, 0x02, 0x00, 0x00, 0x00, 0x03, 0x00, 0x09, 0x00, 0x00,
        // row 5: label LEFT, FN 3, SN 6
        0xD3, 0xC5, 0xC6, 0xE3, 0x40, 0x40, 0x00, 0x03, 0x00, 0x06, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00,
        // row 6: BICEP, FN 5, SN 7, HFN 4
        0xC2, 0xC9, 0xC3, 0xC5, 0xD7, 0x40, 0x00, 0x05, 0x00, 0x07, 0x00, 0x04, 0x00, 0x00, 0x00, 0x00,
        // row 7: HAND, FN 6, HFN 3
        0xC8, 0xC1, 0xD5, 0xC4, 0x40, 0x40, 0x00, 0x06, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00,
        // row 8: prefix row MANB, pointers 0, KIND 02
        0xD4, 0xC1, 0xD5, 0xC2, 0x40, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00,
        // row 9: LFOOT, FN 2, SN 10, HFN 5, BN 0, AREF 8 (A = MANB)
        0xD3, 0xC6, 0xD6, 0xD6, 0xE3, 0x40, 0x00, 0x02, 0x00, 0x0A, 0x00, 0x05, 0x00, 0x00, 0x00, 0x08,
        // row 10: LTOE, FN 9, HFN 3, AREF 8
        0xD3, 0xE3, 0xD6, 0xC5, 0x40, 0x40, 0x00, 0x09, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x08,
        // rows 11-12: unused
        0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
        0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    // clang-format on
    EXPECT_EQ(t.bytes(base, 12 * 16), expected);
    EXPECT_EQ(man.rows_allowed(), 12);
    EXPECT_EQ(man.rows_used(), 10);
    EXPECT_EQ(man.continuation(), 0U);
    EXPECT_EQ(man.row_address(9), base + 8 * 16);
    EXPECT_NO_THROW(man.validate());
}

// R-S1: the tree from the principal node, sons eldest first; A resolved through AREF.
TEST(SpicArray, RS1TreeOrderSonsAndFind) {
    Area t;
    SpicArray man = build_man(t.area, 12);
    EXPECT_EQ(rows_of(man.nodes()), (std::vector<int>{2, 3, 5, 6, 7, 4, 9, 10}));
    EXPECT_EQ(rows_of(man.sons(2)), (std::vector<int>{3, 4, 9}));
    EXPECT_EQ(rows_of(man.sons(9)), (std::vector<int>{10}));
    EXPECT_TRUE(man.sons(7).empty());
    const SpicNode lfoot = man.node(9);
    EXPECT_EQ(lfoot.kind, SpicRowKind::upic);
    EXPECT_EQ(lfoot.name, "LFOOT");
    EXPECT_EQ(lfoot.a_name, "MANB");
    EXPECT_EQ(lfoot.father, 2);
    EXPECT_EQ(lfoot.son, 10);
    EXPECT_EQ(lfoot.hinge, 5);
    EXPECT_EQ(lfoot.brother, 0);
    EXPECT_EQ(man.node(4).a_name, "MAN");
    EXPECT_EQ(man.node(3).kind, SpicRowKind::label);
    EXPECT_EQ(man.node(8).kind, SpicRowKind::prefix);
    EXPECT_EQ(man.node(8).name, "MANB");
    ASSERT_TRUE(man.find("HAND").has_value());
    EXPECT_EQ(man.find("HAND")->row, 7);
    EXPECT_EQ(man.find("LEFT")->row, 5);
    EXPECT_EQ(man.find("MANB", "LTOE")->row, 10);
    EXPECT_FALSE(man.find("MAN", "LTOE").has_value());
    EXPECT_FALSE(man.find("KNEE").has_value());
    EXPECT_THROW((void)man.node(11), ArrayError); // past NU
    EXPECT_THROW((void)man.sons(8), ArrayError);  // a prefix row has no sons
}

// R-S4: fig 3.6a's *LEFT appears under *ARMS and *LEGS; one stored HAND shows twice.
TEST(SpicArray, RS4LabelsMayRepeatAndOneUpicMayAppearTwice) {
    Area t;
    SpicArray man = build_man(t.area, 12);
    EXPECT_EQ(man.add_label(3, "RIGHT"), 11);
    EXPECT_EQ(man.add_son(11, "BICEP", "", 5), 12);
    EXPECT_EQ(man.add_son(12, "HAND", "", 3), 13); // a continuation array from here
    const int legs = man.add_label(2, "LEGS");
    EXPECT_EQ(man.add_label(legs, "LEFT"), legs + 1);
    EXPECT_EQ(man.upic_name(7).a, man.upic_name(13).a);
    EXPECT_EQ(man.upic_name(7).b, "HAND");
    EXPECT_EQ(man.upic_name(13).b, "HAND");
    EXPECT_EQ(man.node(legs).hinge, 0); // a label's HFN is 0
    EXPECT_EQ(rows_of(man.sons(3)), (std::vector<int>{5, 11}));
    EXPECT_EQ(rows_of(man.sons(2)), (std::vector<int>{3, 4, 9, legs}));
    EXPECT_THROW((void)man.upic_name(legs), ArrayError);
    EXPECT_NO_THROW(man.validate());
}

// R-S4 and layouts.md section 1: a label is not the name of a UPIC node, nor a reserved word.
TEST(SpicArray, RS4LabelNamingRulesAreRefusedWithoutChangingCore) {
    Area t;
    SpicArray man = build_man(t.area, 12);
    const Bytes before = t.snapshot();
    try {
        (void)man.add_label(2, "HEAD");
        FAIL() << "a label took a UPIC's name";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "UPIC node row 4")) << e.what();
    }
    try {
        (void)man.add_son(5, "LEFT", "", 3);
        FAIL() << "a UPIC took a label's name";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "label row 5")) << e.what();
    }
    EXPECT_THROW((void)man.add_label(2, "ROTATE"), ArrayError);
    EXPECT_THROW((void)man.add_son(2, "XAXIS", "", 3), ArrayError);
    try {
        (void)man.add_label(2, "FOREARM");
        FAIL() << "a seven-character name was stored";
    } catch (const ArrayError& e) {
        EXPECT_STREQ(e.what(), "NAME FOREARM IS LONGER THAN 6 CHARACTERS");
    }
    EXPECT_EQ(t.snapshot(), before);
}

// R-S10: MAN2 shares MAN's FOOT; both name the one UPIC MAN.FOOT. One prefix row serves every
// node from the same foreign SPIC; a standalone UPIC's prefix row has a blank N.
TEST(SpicArray, RS10SharedUpicsGoThroughOnePrefixRow) {
    Area t;
    SpicArray man = SpicArray::create(t.area, "MAN", 8);
    man.set_principal("BODY");
    const int foot = man.add_son(2, "FOOT", "", 2);
    SpicArray man2 = SpicArray::create(t.area, "MAN2", 8);
    man2.set_principal("BODY");
    EXPECT_EQ(man2.add_son(2, "FOOT", "MAN", 3), 4);    // prefix row 3 = MAN
    EXPECT_EQ(man2.add_son(4, "TOE", "MAN", 2), 5);     // the same prefix row
    EXPECT_EQ(man2.add_son(2, "LEG", "MAN2", 4), 6);    // its own name: AREF 0
    EXPECT_EQ(man2.add_standalone_son(2, "HAT", 5), 8); // prefix row 7, blank
    EXPECT_EQ(man.upic_name(foot).a, man2.upic_name(4).a);
    EXPECT_EQ(man.upic_name(foot).b, man2.upic_name(4).b);
    const std::uint32_t base = t.area.address(man2.handle());
    EXPECT_EQ(t.bytes(base + 2 * 16, 16),
              (Bytes{0xD4, 0xC1, 0xD5, 0x40, 0x40, 0x40, 0, 0, 0, 0, 0, 0, 0, 0, 0x02, 0x00}));
    EXPECT_EQ(t.core().load_u8(base + 3 * 16 + 15), 3); // FOOT's AREF
    EXPECT_EQ(t.core().load_u8(base + 4 * 16 + 15), 3); // TOE's AREF
    EXPECT_EQ(t.core().load_u8(base + 5 * 16 + 15), 0); // LEG's AREF
    EXPECT_EQ(t.bytes(base + 6 * 16, 16),
              (Bytes{0x40, 0x40, 0x40, 0x40, 0x40, 0x40, 0, 0, 0, 0, 0, 0, 0, 0, 0x02, 0x00}));
    EXPECT_EQ(man2.node(8).a_name, "");
    EXPECT_EQ(man2.node(6).a_name, "MAN2");
    EXPECT_EQ(man2.find("MAN", "TOE")->row, 5);
    EXPECT_NO_THROW(man2.validate());
}

TEST(SpicArray, FreeRowsAreReusedBeforeNuGrows) {
    Area t;
    SpicArray man = build_man(t.area, 12);
    const std::uint32_t base = t.area.address(man.handle());
    man.delete_branch(5); // *LEFT, BICEP, HAND
    for (const int r : {5, 6, 7}) {
        EXPECT_EQ(t.bytes(base + (r - 1) * 16U, 16), free_row) << "row " << r;
        EXPECT_EQ(man.node(r).kind, SpicRowKind::free);
    }
    EXPECT_EQ(man.node(3).son, 0); // the father's SN mended
    EXPECT_EQ(man.rows_used(), 10);
    EXPECT_EQ(rows_of(man.nodes()), (std::vector<int>{2, 3, 4, 9, 10}));
    EXPECT_EQ(man.add_label(3, "RIGHT"), 5);
    EXPECT_EQ(man.add_son(5, "BICEP", "", 4), 6);
    EXPECT_EQ(man.rows_used(), 10);
    // A middle brother: the elder brother's BN is mended (ARMS -> LFOOT).
    man.delete_branch(4);
    EXPECT_EQ(man.node(3).brother, 9);
    // LFOOT's branch: the prefix row MANB, used by no node now, is freed with it.
    man.delete_branch(9);
    EXPECT_EQ(t.bytes(base + 7 * 16, 16), free_row);
    EXPECT_EQ(man.node(3).brother, 0);
    // The lowest free row goes to the prefix, the next to the node.
    EXPECT_EQ(man.add_son(2, "LFOOT", "MANB", 5), 7);
    EXPECT_EQ(man.node(4).kind, SpicRowKind::prefix);
    EXPECT_EQ(man.node(7).a_name, "MANB");
    EXPECT_EQ(man.rows_used(), 10);
    EXPECT_NO_THROW(man.validate());
}

TEST(SpicArray, DeletingThePrincipalNodeIsRefusedFreeingTheArraysDeletesTheSpic) {
    Area t;
    SpicArray man = build_man(t.area, 8); // with a continuation
    ASSERT_EQ(man.arrays(), 2);
    const Bytes before = t.snapshot();
    try {
        man.delete_branch(2);
        FAIL() << "the principal node was deleted";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "row 2 is the principal node")) << e.what();
    }
    EXPECT_THROW(man.delete_branch(8), ArrayError);  // a prefix row
    EXPECT_THROW(man.delete_branch(11), ArrayError); // not in use
    EXPECT_EQ(t.snapshot(), before);
    const ArrayHandle h = man.handle();
    man.free_arrays();
    EXPECT_FALSE(t.area.live(h));
    EXPECT_EQ(t.area.usage().arrays, 0U);
}

TEST(SpicArray, RefusedOperationsLeaveCoreAsItWas) {
    Area t;
    SpicArray man = SpicArray::create(t.area, "MAN", 4);
    EXPECT_THROW((void)man.add_son(2, "HEAD", "", 3), ArrayError); // no principal node yet
    man.set_principal("TORSO", "MANB");                            // row 2, prefix row 3
    EXPECT_EQ(man.node(2).a_name, "MANB");
    EXPECT_EQ(man.node(3).kind, SpicRowKind::prefix);
    (void)man.add_son(2, "HEAD", "", 3); // row 4: NU = NA
    const Bytes before = t.snapshot();
    EXPECT_THROW(man.set_principal("BODY"), ArrayError);          // row 2 is taken
    EXPECT_THROW((void)man.add_son(3, "ARM", "", 3), ArrayError); // a prefix row as father
    EXPECT_THROW((void)man.add_son(5, "ARM", "", 3), ArrayError); // a row not in use
    EXPECT_THROW((void)man.add_son(2, "ARM", "", 0), ArrayError); // HFN 0
    EXPECT_THROW((void)man.add_son(2, "arm", "", 3), ArrayError); // not a name
    EXPECT_THROW((void)man.add_son(2, "ARM", "MAN-B", 3), ArrayError);
    EXPECT_THROW((void)man.add_label(9, "ARMS"), ArrayError);
    EXPECT_EQ(t.snapshot(), before); // not even a continuation was allocated
    EXPECT_EQ(man.arrays(), 1);
}

// R-U4 for SPICs: two rows over NA chain a continuation array; nothing is copied.
TEST(SpicArray, RU4ContinuationChainHoldsGlobalRowsAndMergesToTheBigArraysBytes) {
    Area t;
    SpicArray man = SpicArray::create(t.area, "MAN", 6);
    man.set_principal("TORSO");
    const std::uint32_t first_block = t.area.block_origin(man.handle());
    for (const char* name : {"HEAD", "NECK", "LARM", "RARM", "LLEG"}) {
        (void)man.add_son(2, name, "", 3); // rows 3-7
    }
    EXPECT_EQ(man.add_son(7, "FOOT", "", 2), 8); // rows 7 and 8 are in the continuation
    EXPECT_EQ(t.area.block_origin(man.handle()), first_block); // array 1 did not move
    ASSERT_EQ(man.arrays(), 2);
    EXPECT_EQ(man.last_row(), 8);
    const std::uint32_t base = t.area.address(man.handle());
    const std::uint32_t cp = man.continuation();
    const std::optional<ArrayHandle> cont = t.area.handle_at(cp);
    ASSERT_TRUE(cont.has_value());
    EXPECT_EQ(t.area.kind(*cont), ArrayKind::spic_continuation);
    EXPECT_EQ(t.area.name(*cont), "MAN.C1");
    EXPECT_EQ(t.core().load_u32(base + 4), t.area.address(*cont));
    EXPECT_EQ(t.bytes(base, 4), (Bytes{0x00, 0x06, 0x00, 0x06})); // array 1 full
    // The continuation's own header: NA 8, NU 3 (its rows 2-3 are global rows 7-8), CP 0.
    EXPECT_EQ(t.bytes(cp, 16), (Bytes{0x00, 0x08, 0x00, 0x03, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(man.row_address(7), cp + 16);
    EXPECT_EQ(man.row_address(8), cp + 32);
    EXPECT_EQ(t.bytes(cp + 32, 16), (Bytes{0xC6, 0xD6, 0xD6, 0xE3, 0x40, 0x40, 0x00, 0x07, 0x00,
                                           0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00}));
    const std::vector<std::string> names{"",     "",     "TORSO", "HEAD", "NECK",
                                         "LARM", "RARM", "LLEG",  "FOOT"};
    for (int r = 2; r <= 8; ++r) {
        EXPECT_EQ(man.node(r).name, names[static_cast<std::size_t>(r)]) << "row " << r;
    }
    EXPECT_EQ(man.node(6).brother, 7);
    EXPECT_EQ(man.node(7).son, 8);
    EXPECT_EQ(rows_of(man.nodes()), (std::vector<int>{2, 3, 4, 5, 6, 7, 8}));
    EXPECT_NO_THROW(man.validate());

    // The same SPIC built big enough in the first place (NA 6 + 8 - 1 = 13).
    Area big_area;
    SpicArray big = SpicArray::create(big_area.area, "MAN", 13);
    big.set_principal("TORSO");
    for (const char* name : {"HEAD", "NECK", "LARM", "RARM", "LLEG"}) {
        (void)big.add_son(2, name, "", 3);
    }
    (void)big.add_son(7, "FOOT", "", 2);
    EXPECT_EQ(man.item_bytes(), big.item_bytes());

    man.merge_chain();
    EXPECT_EQ(man.arrays(), 1);
    EXPECT_EQ(man.continuation(), 0U);
    EXPECT_EQ(man.rows_allowed(), 13);
    EXPECT_EQ(man.rows_used(), 8);
    EXPECT_FALSE(t.area.live(*cont));
    EXPECT_EQ(t.bytes(t.area.address(man.handle()), 13 * 16),
              big_area.bytes(big_area.area.address(big.handle()), 13 * 16));
    EXPECT_NO_THROW(man.validate());
}

// Row j >= 2 of the k-th array is NA1 + (NA2 - 1) + ... + (j - 1).
TEST(SpicArray, RU4ThreeArraysNumberTheirRowsGlobally) {
    Area t;
    SpicArray man = SpicArray::create(t.area, "MAN", 2); // row 2 only
    man.set_principal("TORSO");
    for (int i = 0; i < 8; ++i) {
        (void)man.add_son(2, "L" + std::to_string(i), "", 2); // rows 3-10
    }
    ASSERT_EQ(man.arrays(), 3);
    const std::uint32_t second = man.continuation();
    const std::uint32_t third = t.core().load_u32(second + 4);
    EXPECT_EQ(man.row_address(3), second + 16);  // 2 + (2 - 1)
    EXPECT_EQ(man.row_address(9), second + 112); // 2 + (8 - 1)
    EXPECT_EQ(man.row_address(10), third + 16);  // 2 + 7 + (2 - 1)
    EXPECT_EQ(t.area.name(*t.area.handle_at(third)), "MAN.C2");
    EXPECT_EQ(man.node(10).name, "L7");
    EXPECT_EQ(man.node(9).brother, 10);
    man.merge_chain();
    EXPECT_EQ(man.rows_allowed(), 2 + 7 + 7);
    EXPECT_EQ(man.rows_used(), 10);
    EXPECT_EQ(man.node(10).name, "L7");
    EXPECT_EQ(t.area.usage().arrays, 1U);
    EXPECT_NO_THROW(man.validate());
}

// Layouts.md section 3: prefix rows lie in rows 3..255 because AREF is one byte.
TEST(SpicArray, PrefixRowsPastRow255AreRefused) {
    Area t;
    SpicArray man = SpicArray::create(t.area, "MAN", 300);
    man.set_principal("TORSO");
    for (int i = 0; i < 254; ++i) {
        (void)man.add_son(2, "P" + std::to_string(i), "", 2); // rows 3-256
    }
    const Bytes before = t.snapshot();
    try {
        (void)man.add_son(2, "FOOT", "MANB", 2);
        FAIL() << "a prefix row past 255";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "row 257")) << e.what();
        EXPECT_TRUE(has(e.what(), "rows 3-255")) << e.what();
    }
    EXPECT_EQ(t.snapshot(), before);
    man.delete_branch(100);
    EXPECT_EQ(man.add_son(2, "FOOT", "MANB", 2), 257); // the prefix takes free row 100
    EXPECT_EQ(man.node(100).kind, SpicRowKind::prefix);
    EXPECT_EQ(man.node(257).a_name, "MANB");
    EXPECT_NO_THROW(man.validate());
}

// SPIC.LIB form: free rows removed, FN SN BN AREF renumbered, HFN kept, NA = NU, CP = 0.
TEST(SpicArray, RS3ItemBytesRenumberAndLoadRoundTrips) {
    Area t;
    SpicArray man = build_man(t.area, 8); // chained: rows 9 and 10 in the continuation
    man.delete_branch(5);                 // rows 5, 6, 7 free
    const Bytes item = man.item_bytes();
    ASSERT_EQ(item.size(), 7U * 16);
    EXPECT_EQ(Bytes(item.begin(), item.begin() + 16),
              (Bytes{0x00, 0x07, 0x00, 0x07, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
    // Old rows 8, 9, 10 are rows 5, 6, 7: HEAD's BN 9 -> 6, LFOOT's SN 10 -> 7, AREF 8 -> 5.
    EXPECT_EQ(Bytes(item.begin() + 3 * 16, item.begin() + 4 * 16),
              (Bytes{0xC8, 0xC5, 0xC1, 0xC4, 0x40, 0x40, 0x00, 0x02, 0x00, 0x00, 0x00, 0x03, 0x00,
                     0x06, 0x00, 0x00}));
    EXPECT_EQ(Bytes(item.begin() + 4 * 16, item.begin() + 5 * 16),
              (Bytes{0xD4, 0xC1, 0xD5, 0xC2, 0x40, 0x40, 0, 0, 0, 0, 0, 0, 0, 0, 0x02, 0x00}));
    EXPECT_EQ(Bytes(item.begin() + 5 * 16, item.begin() + 6 * 16),
              (Bytes{0xD3, 0xC6, 0xD6, 0xD6, 0xE3, 0x40, 0x00, 0x02, 0x00, 0x07, 0x00, 0x05, 0x00,
                     0x00, 0x00, 0x05}));
    EXPECT_EQ(Bytes(item.begin() + 6 * 16, item.end()),
              (Bytes{0xD3, 0xE3, 0xD6, 0xC5, 0x40, 0x40, 0x00, 0x06, 0x00, 0x00, 0x00, 0x03, 0x00,
                     0x00, 0x00, 0x05}));
    EXPECT_EQ(item[2 * 16 + 9], 0x00); // ARMS has no son now
    Area other;
    SpicArray copy = SpicArray::load(other.area, "MAN", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(other.bytes(other.area.address(copy.handle()), 7 * 16), item);
    std::vector<std::string> names;
    for (const SpicNode& n : copy.nodes()) {
        names.push_back(n.a_name + "." + n.name);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"MAN.TORSO", ".ARMS", "MAN.HEAD", "MANB.LFOOT",
                                               "MANB.LTOE"}));
    EXPECT_EQ(copy.node(3).a_name, ""); // a label names no UPIC
    EXPECT_EQ(copy.node(6).a_name, "MANB");
    EXPECT_EQ(copy.node(6).hinge, 5);
    EXPECT_NO_THROW(copy.validate());
    // The copy grows like any SPIC.
    EXPECT_EQ(copy.add_son(7, "NAIL", "MANB", 2), 8);
    EXPECT_EQ(copy.arrays(), 2);
}

std::string load_error(ArrayArea& area, const Bytes& item) {
    try {
        (void)SpicArray::load(area, "MAN", item);
    } catch (const emu::InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

void set16(Bytes& item, int row, int offset, int value) {
    item[static_cast<std::size_t>((row - 1) * 16 + offset)] = static_cast<std::uint8_t>(value >> 8);
    item[static_cast<std::size_t>((row - 1) * 16 + offset + 1)] =
        static_cast<std::uint8_t>(value & 0xFF);
}

// Every bad item is refused before anything is allocated, naming the SPIC, the row, the field.
TEST(SpicArray, LoadRefusesBadItemsNamingRowAndField) {
    Area source;
    const Bytes good = build_man(source.area, 12).item_bytes(); // rows 1-10 as in the golden test
    Area t;
    const Bytes before = t.snapshot();
    struct Case {
        const char* what;
        Bytes item;
        std::vector<std::string_view> expect;
    };
    std::vector<Case> cases;
    const auto with = [&](auto change) {
        Bytes b = good;
        change(b);
        return b;
    };
    cases.push_back({"a partial row", Bytes(good.begin(), good.end() - 3), {"row 1, field NU"}});
    cases.push_back({"NU against the byte count",
                     with([](Bytes& b) { set16(b, 1, 2, 11); }),
                     {"row 1, field NU", "holds 10 rows"}});
    cases.push_back(
        {"NA below NU", with([](Bytes& b) { set16(b, 1, 0, 9); }), {"row 1, field NA"}});
    cases.push_back(
        {"a CP on disk", with([](Bytes& b) { set16(b, 1, 6, 0xA018); }), {"row 1, field CP"}});
    cases.push_back(
        {"header bytes", with([](Bytes& b) { b[12] = 1; }), {"row 1, field bytes 9-16"}});
    cases.push_back({"a pointer past NU",
                     with([](Bytes& b) { set16(b, 4, 12, 40); }),
                     {"row 4, field BN", "row 40 is past NU (10)"}});
    cases.push_back({"a pointer to a prefix row",
                     with([](Bytes& b) { set16(b, 6, 8, 8); }),
                     {"row 6, field SN", "row 8 is a prefix row"}});
    cases.push_back(
        {"a pointer to a free row",
         with([&](Bytes& b) { std::copy(free_row.begin(), free_row.end(), b.begin() + 6 * 16); }),
         {"row 6, field SN", "row 7 is a free row"}});
    cases.push_back({"a pointer to the header",
                     with([](Bytes& b) { set16(b, 7, 6, 1); }),
                     {"row 7, field FN", "header"}});
    cases.push_back({"an SN loop",
                     with([](Bytes& b) { set16(b, 7, 8, 6); }),
                     {"row 7, field SN", "reached twice"}});
    cases.push_back({"a BN loop",
                     with([](Bytes& b) { set16(b, 9, 12, 3); }),
                     {"row 9, field BN", "row 3 is reached twice"}});
    cases.push_back({"a wrong FN",
                     with([](Bytes& b) { set16(b, 10, 6, 4); }),
                     {"row 10, field FN", "son of row 9"}});
    cases.push_back({"a node out of the tree",
                     with([](Bytes& b) { set16(b, 9, 8, 0); }),
                     {"row 10, field FN", "not in the tree"}});
    cases.push_back({"an AREF to a node",
                     with([](Bytes& b) { b[8 * 16 + 15] = 4; }),
                     {"row 9, field AREF", "row 4 is not a prefix row"}});
    cases.push_back(
        {"an AREF past NU", with([](Bytes& b) { b[9 * 16 + 15] = 200; }), {"row 10, field AREF"}});
    cases.push_back({"an unknown KIND",
                     with([](Bytes& b) { b[4 * 16 + 14] = 0x07; }),
                     {"row 5, field KIND", "X'07'"}});
    cases.push_back(
        {"a star in a name", with([](Bytes& b) { b[3 * 16] = 0x5C; }), {"row 4, field N"}});
    cases.push_back(
        {"a lower-case letter", with([](Bytes& b) { b[5 * 16 + 1] = 0x89; }), {"row 6, field N"}});
    cases.push_back(
        {"a label's hinge", with([](Bytes& b) { set16(b, 5, 10, 2); }), {"row 5, field HFN"}});
    cases.push_back({"a son without a hinge",
                     with([](Bytes& b) { set16(b, 7, 10, 0); }),
                     {"row 7, field HFN"}});
    cases.push_back({"a label as the principal node",
                     with([](Bytes& b) { b[1 * 16 + 14] = 1; }),
                     {"row 2, field KIND"}});
    cases.push_back({"a label named as a UPIC",
                     with([](Bytes& b) {
                         std::copy(b.begin() + 3 * 16, b.begin() + 3 * 16 + 6, b.begin() + 4 * 16);
                     }),
                     {"row 5, field N", "UPIC node row 4"}});
    for (const Case& c : cases) {
        const std::string message = load_error(t.area, c.item);
        EXPECT_TRUE(has(message, "SPIC MAN: ")) << c.what << ": " << message;
        for (const std::string_view part : c.expect) {
            EXPECT_TRUE(has(message, part)) << c.what << ": " << message;
        }
    }
    EXPECT_EQ(t.snapshot(), before);
    EXPECT_NO_THROW((void)SpicArray::load(t.area, "MAN", good));
}

TEST(SpicArray, ValidateNamesBadRowsAndBadContinuationPointersInCore) {
    Area t;
    SpicArray man = build_man(t.area, 8); // rows 9 and 10 in a continuation
    const ArrayHandle upic = t.area.allocate(ArrayKind::upic, {.a = "MAN", .b = "LEG"}, 40, 10);
    SpicArray other = SpicArray::create(t.area, "MAN2", 2);
    other.set_principal("BODY");
    (void)other.add_son(2, "ARM", "", 2); // MAN2's continuation
    EXPECT_NO_THROW(man.validate());
    const std::uint32_t base = t.area.address(man.handle());
    const std::uint32_t cp = man.continuation();
    // A BN past the last row, in array 1.
    t.core().store_u16(base + 3 * 16 + 12, 40);
    try {
        man.validate();
        FAIL() << "a bad BN passed";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "SPIC MAN: row 4, field BN: row 40 is past NU (10)")) << e.what();
    }
    EXPECT_THROW((void)man.item_bytes(), ArrayError);
    t.core().store_u16(base + 3 * 16 + 12, 9);
    // A bad row in the continuation is named by its global number.
    t.core().store_u8(cp + 2 * 16 + 15, 4); // row 10's AREF
    try {
        man.validate();
        FAIL() << "a bad AREF passed";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "row 10, field AREF")) << e.what();
    }
    t.core().store_u8(cp + 2 * 16 + 15, 8);
    EXPECT_NO_THROW(man.validate());
    for (const std::uint32_t bad :
         {t.area.address(upic), other.continuation(), cp + 16, std::uint32_t{0x9000}}) {
        t.core().store_u32(base + 4, bad);
        try {
            man.validate();
            FAIL() << "a bad CP passed";
        } catch (const ArrayError& e) {
            EXPECT_TRUE(has(e.what(), "row 1, field CP")) << e.what();
            EXPECT_TRUE(has(e.what(), "continuation block of MAN")) << e.what();
        }
    }
    // A chain that comes back on itself.
    t.core().store_u32(base + 4, cp);
    t.core().store_u32(cp + 4, cp);
    try {
        man.validate();
        FAIL() << "a looping chain passed";
    } catch (const ArrayError& e) {
        EXPECT_TRUE(has(e.what(), "continuation array 2, row 1, field CP")) << e.what();
    }
    t.core().store_u32(cp + 4, 0);
    EXPECT_NO_THROW(man.validate());
}

// Section 13: compaction slides the chain's blocks down and rewrites the CP.
TEST(SpicArray, CompactionKeepsTheContinuationChain) {
    Area t;
    const ArrayHandle filler_a = t.area.allocate(ArrayKind::upic, {.a = "FILL", .b = "A"}, 400, 10);
    SpicArray man = SpicArray::create(t.area, "MAN", 4);
    man.set_principal("TORSO");
    (void)man.add_son(2, "HEAD", "", 3);
    (void)man.add_son(2, "NECK", "", 4);
    const ArrayHandle filler_b = t.area.allocate(ArrayKind::upic, {.a = "FILL", .b = "B"}, 400, 10);
    EXPECT_EQ(man.add_son(3, "HAT", "", 5), 5); // the continuation lies after FILL.B
    const std::uint32_t cp_before = man.continuation();
    EXPECT_GT(cp_before, t.area.address(filler_b));
    t.area.free(filler_a);
    t.area.compact();
    EXPECT_EQ(t.area.block_origin(man.handle()), 0x10000U);
    const std::uint32_t cp = man.continuation();
    EXPECT_EQ(cp, cp_before - 424);
    ASSERT_TRUE(t.area.handle_at(cp).has_value());
    EXPECT_EQ(t.area.kind(*t.area.handle_at(cp)), ArrayKind::spic_continuation);
    EXPECT_NO_THROW(man.validate());
    EXPECT_EQ(man.node(5).name, "HAT");
    EXPECT_EQ(man.node(3).son, 5);
    EXPECT_EQ(rows_of(man.nodes()), (std::vector<int>{2, 3, 5, 4}));
    EXPECT_EQ(man.add_son(5, "FEATHR", "", 2), 6);
    man.merge_chain();
    EXPECT_EQ(man.node(6).name, "FEATHR");
    EXPECT_TRUE(t.area.live(filler_b));
}

// Section 13: grow moves a block; every CP naming it, and the grown array's own CP, follow.
TEST(SpicArray, GrowKeepsTheContinuationChain) {
    Area t;
    SpicArray man = SpicArray::create(t.area, "MAN", 2);
    man.set_principal("TORSO");
    for (int i = 0; i < 8; ++i) {
        (void)man.add_son(2, "L" + std::to_string(i), "", 2); // three arrays
    }
    const std::uint32_t second = man.continuation();
    const ArrayHandle middle = *t.area.handle_at(second);
    const std::uint32_t third = t.core().load_u32(second + 4);
    t.area.grow(middle, 8 * 16 + 64); // the middle array moves to a larger block
    EXPECT_NE(man.continuation(), second);
    EXPECT_EQ(man.continuation(), t.area.address(middle));
    EXPECT_EQ(t.core().load_u32(man.continuation() + 4), third);
    EXPECT_NO_THROW(man.validate());
    t.area.grow(man.handle(), 2 * 16 + 64); // array 1 moves; its own CP is kept
    EXPECT_EQ(man.continuation(), t.area.address(middle));
    EXPECT_EQ(man.node(10).name, "L7");
    EXPECT_NO_THROW(man.validate());
}

// Section 13, step 3: a merge whose grow must pass array 1 through the work area.
TEST(SpicArray, MergeThroughTheWorkAreaKeepsTheChain) {
    Area t;
    (void)t.area.reserve_work_area(64);
    SpicArray man = SpicArray::create(t.area, "MAN", 2); // a 56-byte block
    man.set_principal("TORSO");
    (void)man.add_son(2, "HEAD", "", 2); // the continuation, a 152-byte block
    (void)man.add_son(2, "NECK", "", 3);
    // Leave 112 bytes free: the merged array (168-byte block) fits only once array 1 is freed.
    const std::uint32_t filler = t.area.usage().largest_free - 24 - 112;
    (void)t.area.allocate(ArrayKind::upic, {.a = "FILL", .b = "A"}, filler, 10);
    ASSERT_EQ(t.area.usage().largest_free, 112U);
    man.merge_chain();
    EXPECT_EQ(man.arrays(), 1);
    EXPECT_EQ(man.rows_allowed(), 9);
    EXPECT_EQ(man.rows_used(), 4);
    EXPECT_EQ(man.node(4).name, "NECK");
    EXPECT_EQ(man.node(3).brother, 4);
    EXPECT_NO_THROW(man.validate());
}

} // namespace
} // namespace anim
