// Tests of the libraries and indexes on a 2314 pack (thesis fig 3.1; docs/layouts.md sections 11
// and 12): the index row and the control row byte for byte as they sit in the datasets, items
// stored and fetched reading only the blocks they touch (R-Q2), sequence entries never
// straddling a SEQ.LIB block, reference counts and refusals naming the dependants (R-S7, R-F4),
// free-row reuse, COPY, bad rows refused, and the datasets of section 12 (R-F3) as Hercules'
// dasdls and dasdseq see them. Every byte reaches the pack by channel program.
#include "animsys/core/array_area.h"
#include "animsys/library/libraries.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/dasd/pack_checker.h"
#include "emulator/tape_labels/tape_labels.h"
#include "tests/support/animsys_area.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/test_installation.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <iterator>

namespace anim {
namespace {

Bytes pattern(std::size_t n, std::uint8_t seed) {
    Bytes out(n);
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = static_cast<std::uint8_t>(seed + i * 7 + i / 251);
    }
    return out;
}

// A one-row SPST entry (section 5): NAME, CODE X'05', IF 0, SPIC and angle table slots.
Bytes spst_row(const std::string& name) {
    Bytes row(20, 0x40);
    const auto c6 = c6_name(name);
    std::copy(c6.begin(), c6.end(), row.begin());
    row[6] = 0x05;
    row[7] = 0x00;
    return row;
}

// A scene table of section 7: H NA, H NU, H 52, H 0, then NU rows of 52 bytes.
Bytes scene_table(std::uint16_t rows, std::uint8_t seed) {
    Bytes table = pattern(8 + 52 * std::size_t{rows}, seed);
    put_h(std::span(table).subspan(0), rows);
    put_h(std::span(table).subspan(2), rows);
    put_h(std::span(table).subspan(4), 52);
    put_h(std::span(table).subspan(6), 0);
    return table;
}

std::string read_host_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh OS/360 volume ANIM01 on 2314 drive 0, mounted in the dataset services, with the
// libraries formatted on it (small extents, so that growth by secondary extents shows).
class LibraryTest : public ::testing::Test {
protected:
    LibraryTest() {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        lib.format(LibrarySpace{
            .library_tracks = 2, .library_secondary = 2, .index_tracks = 1, .index_secondary = 1});
    }

    // A dataset's block as it is on the pack, through the dataset services.
    Bytes raw_block(const std::string& dsname, std::uint32_t block) {
        const emu::DatasetHandle h = services.open(dsname);
        Bytes out = services.read_block(h, block);
        services.close(h);
        return out;
    }
    void write_raw_block(const std::string& dsname, std::uint32_t block, const Bytes& bytes) {
        const emu::DatasetHandle h = services.open(dsname);
        services.write_block(h, block, bytes);
        services.close(h);
    }
    void unmount_pack() { t.machine->disk(0).unmount(); }
    static void expect_error(const std::function<void()>& call, const std::string& text) {
        try {
            call();
            ADD_FAILURE() << "expected an InputError with: " << text;
        } catch (const emu::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    }

    emu::test::ScratchDir dir{"m44_library_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries lib{*t.machine, services, 0};
};

// R-F4: the 32-byte row of section 11 and the *CTRL control row, read back from
// ANIM.UPIC.INDEX block 0 through the dataset services.
TEST_F(LibraryTest, IndexRowAndControlRowAreByteExact_RF4) {
    std::array<std::uint8_t, 8> specific{0x00, 0x0C, 0x00, 0x02, 0x00, 0x14, 0x00, 0x04};
    lib.store(StoreRequest{.index = IndexId::upic,
                           .kind = 0x01,
                           .name = "MAN1",
                           .name2 = "LEG",
                           .specific = specific},
              pattern(120, 1));
    lib.store(StoreRequest{.index = IndexId::upic, .name = "X"}, pattern(120, 2));
    lib.add_reference(ItemRef{IndexId::upic, "MAN1", "LEG"}, ItemRef{IndexId::upic, "X", ""});
    const Bytes block = raw_block("ANIM.UPIC.INDEX", 0);
    const std::vector<std::uint8_t> control(block.begin(), block.begin() + 32);
    const std::vector<std::uint8_t> expected_control{
        0x5C, 0xC3, 0xE3, 0xD9, 0xD3, 0x40, // *CTRL
        0xE4, 0xD7, 0xC9, 0xC3, 0x40, 0x40, // UPIC
        0x00, 0x00,                         // zero
        0x00, 0x20,                         // row width 32
        0x00, 0x00, 0x00, 0x03,             // rows: the control row, MAN1.LEG and X
        0x00, 0x00, 0x00, 0x00,             // no free row
        0x00, 0x00, 0x00, 0xF0,             // UPIC.LIB high-water: block 0, offset 240
        0x00, 0x00, 0x00, 0x00};            // library 2: none
    EXPECT_EQ(control, expected_control);
    const std::vector<std::uint8_t> row(block.begin() + 32, block.begin() + 64);
    const std::vector<std::uint8_t> expected_row{0xD4, 0xC1, 0xD5, 0xF1, 0x40, 0x40, // NAME MAN1
                                                 0xD3, 0xC5, 0xC7, 0x40, 0x40, 0x40, // NAME2 LEG
                                                 0x01,                               // KIND UPIC
                                                 0x00,                               // FLAGS
                                                 0x00, 0x01,                         // REFS 1
                                                 0x00, 0x00, 0x00, 0x00, // ADDR block 0 offset 0
                                                 0x00, 0x00, 0x00, 0x78, // LEN 120
                                                 0x00, 0x0C, 0x00, 0x02, 0x00, 0x14,
                                                 0x00, 0x04}; // NU, HU, NA, HA
    EXPECT_EQ(row, expected_row);
}

// R-Q2: one index search, then only the blocks an item touches.
TEST_F(LibraryTest, ItemsRoundTripReadingOnlyTheBlocksTheyTouch_RQ2) {
    const Bytes small = pattern(1'000, 2);  // block 0, 0-999
    const Bytes large = pattern(8'000, 3);  // 1000-8999: blocks 0, 1 and 2
    const Bytes across = pattern(2'000, 4); // 9000-10999: blocks 2 and 3
    const Bytes inside = pattern(500, 5);   // 11000-11499: block 3
    for (const auto& [name, bytes] : {std::pair{"SMALL", &small}, std::pair{"LARGE", &large},
                                      std::pair{"ACROSS", &across}, std::pair{"INSIDE", &inside}}) {
        lib.store(StoreRequest{.index = IndexId::spic, .name = name}, *bytes);
    }
    auto fetched = [&](const char* name, const Bytes& expected, std::uint64_t blocks) {
        const LibraryCounters before = lib.counters();
        EXPECT_EQ(lib.fetch(IndexId::spic, name), expected) << name;
        EXPECT_EQ(lib.counters().index_blocks_read - before.index_blocks_read, 1u) << name;
        EXPECT_EQ(lib.counters().library_blocks_read - before.library_blocks_read, blocks) << name;
    };
    fetched("SMALL", small, 1);
    fetched("LARGE", large, 3);
    fetched("ACROSS", across, 2); // straddles blocks 2 and 3: exactly those two
    fetched("INSIDE", inside, 1);
    const auto row = lib.find(IndexId::spic, "ACROSS");
    ASSERT_TRUE(row.has_value());
    EXPECT_EQ(row->addr, (2u << 16) | (9'000 - 2 * 3'520)); // block 2, offset 1960
    EXPECT_EQ(row->len, 2'000u);
}

TEST_F(LibraryTest, ReplacingRewritesInPlaceOrAppendsAndADuplicateIsRefused) {
    const StoreRequest man{.index = IndexId::angt, .name = "WALK"};
    const IndexRow first = lib.store(man, pattern(3'000, 1));
    lib.store(StoreRequest{.index = IndexId::angt, .name = "RUN"}, pattern(100, 9));
    EXPECT_THROW(lib.store(man, pattern(3'000, 2)), emu::InputError);
    EXPECT_EQ(lib.fetch(IndexId::angt, "WALK"), pattern(3'000, 1)); // nothing lost
    StoreRequest replace = man;
    replace.replace = Replace::if_unused;
    // The same size or smaller: in place, a read-modify-write of the one block it touches.
    const LibraryCounters before = lib.counters();
    const IndexRow same = lib.store(replace, pattern(2'000, 7));
    EXPECT_EQ(same.addr, first.addr);
    EXPECT_EQ(same.row, first.row);
    EXPECT_EQ(lib.counters().library_blocks_written - before.library_blocks_written, 1u);
    EXPECT_EQ(lib.fetch(IndexId::angt, "WALK"), pattern(2'000, 7));
    EXPECT_EQ(lib.fetch(IndexId::angt, "RUN"), pattern(100, 9));
    // Larger: at the high-water mark.
    const IndexRow grown = lib.store(replace, pattern(5'000, 8));
    EXPECT_EQ(grown.addr, 3'100u); // after RUN
    EXPECT_EQ(grown.row, first.row);
    EXPECT_EQ(lib.fetch(IndexId::angt, "WALK"), pattern(5'000, 8));
    EXPECT_EQ(lib.control(IndexId::angt).high_water1, (2u << 16) | (8'100 - 7'040));
}

TEST_F(LibraryTest, ANameLongerThanSixCharactersIsRefused) {
    try {
        lib.store(StoreRequest{.index = IndexId::upic, .name = "MAN", .name2 = "LOWERARM"},
                  pattern(50, 1));
        FAIL() << "expected InputError";
    } catch (const emu::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "ANIM.UPIC.INDEX: NAME2 field: NAME LOWERARM IS LONGER THAN 6 CHARACTERS"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(lib.control(IndexId::upic).rows, 1u);
    EXPECT_EQ(lib.control(IndexId::upic).high_water1, 0u);
}

// R-Q2: a sequence entry's rows never straddle a SEQ.LIB block, so reading one costs one
// index search and one block.
TEST_F(LibraryTest, SequenceEntriesNeverStraddleABlock_RQ2) {
    auto entry = [](const std::string& name, int rows) {
        std::vector<Bytes> out;
        for (int i = 0; i < rows; ++i) {
            Bytes row(20, static_cast<std::uint8_t>(0x10 + i));
            if (i == 0) {
                const auto c6 = c6_name(name);
                std::copy(c6.begin(), c6.end(), row.begin());
                row[6] = rows == 1 ? 0x05 : 0x0E; // SPST, SSRS
            } else {
                row[0] = 0xFF;
                row[1] = static_cast<std::uint8_t>(i);
            }
            out.push_back(row);
        }
        return out;
    };
    // 58 entries of 3 rows fill rows 0-173; the 59th would take 174-176 and goes to row 176.
    for (int i = 0; i < 58; ++i) {
        const std::string name = "S" + std::to_string(i);
        lib.store_sequence(name, 0x0E, entry(name, 3), 12);
    }
    const IndexRow last = lib.store_sequence("LAST", 0x0E, entry("LAST", 3), 24);
    EXPECT_EQ(last.addr, 176u);
    EXPECT_EQ(last.len, 3u);
    EXPECT_EQ(get_h(last.specific), 24u);
    const IndexRow one = lib.store_sequence("ONE", 0x05, entry("ONE", 1), 20);
    EXPECT_EQ(one.addr, 179u);
    const Bytes block0 = raw_block("ANIM.SEQ.LIB", 0);
    EXPECT_TRUE(std::all_of(block0.begin() + 174 * 20, block0.end(), [](auto b) { return b == 0; }))
        << "rows 174 and 175 are free rows";
    const Bytes block1 = raw_block("ANIM.SEQ.LIB", 1);
    const auto c6 = c6_name("LAST");
    EXPECT_TRUE(std::equal(c6.begin(), c6.end(), block1.begin()));
    const LibraryCounters before = lib.counters();
    const std::vector<Bytes> rows = lib.fetch_sequence("LAST");
    EXPECT_EQ(rows, entry("LAST", 3));
    EXPECT_EQ(lib.counters().library_blocks_read - before.library_blocks_read, 1u);
    EXPECT_EQ(lib.counters().index_blocks_read - before.index_blocks_read, 1u);
    EXPECT_EQ(lib.fetch_sequence("S57"), entry("S57", 3));
    EXPECT_THROW(lib.store_sequence("BAD", 0x05, entry("OTHER", 1), 1), emu::InputError);
}

// R-S7, R-F4: REFS counts the referring items; deletion is refused naming them all.
TEST_F(LibraryTest, ReferenceCountsRefuseRemovalNamingTheDependants_RS7_RF4) {
    lib.store(StoreRequest{.index = IndexId::spic, .name = "MAN"}, pattern(300, 1));
    lib.store_sequence("RUN", 0x05, {spst_row("RUN")}, 10);
    lib.store_sequence("WALK", 0x05, {spst_row("WALK")}, 20);
    const ItemRef man{IndexId::spic, "MAN", ""};
    lib.add_reference(man, {IndexId::seq, "RUN", ""});
    lib.add_reference(man, {IndexId::seq, "WALK", ""});
    EXPECT_THROW(lib.add_reference(man, {IndexId::seq, "RUN", ""}), emu::InputError);
    EXPECT_EQ(lib.find(IndexId::spic, "MAN")->refs, 2u);
    const Bytes index = raw_block("ANIM.SPIC.INDEX", 0);
    EXPECT_EQ(index[32 + 14], 0x00); // REFS, halfword, big-endian
    EXPECT_EQ(index[32 + 15], 0x02);
    try {
        lib.remove(man);
        FAIL() << "expected ItemInUseError";
    } catch (const ItemInUseError& e) {
        EXPECT_STREQ(e.what(), "SPIC MAN IS USED BY SEQUENCE RUN, SEQUENCE WALK: DON'T MODIFY");
        EXPECT_EQ(e.dependants().size(), 2u);
    }
    EXPECT_EQ(lib.fetch(IndexId::spic, "MAN"), pattern(300, 1)); // untouched
    lib.drop_reference(man, {IndexId::seq, "RUN", ""});
    EXPECT_EQ(lib.find(IndexId::spic, "MAN")->refs, 1u);
    EXPECT_EQ(lib.dependants(man), (std::vector<ItemRef>{{IndexId::seq, "WALK", ""}}));
    // Removing WALK lets go of what it uses; MAN can then go.
    lib.remove({IndexId::seq, "WALK", ""});
    EXPECT_EQ(lib.find(IndexId::spic, "MAN")->refs, 0u);
    lib.remove(man);
    EXPECT_FALSE(lib.find(IndexId::spic, "MAN").has_value());
    EXPECT_THROW(lib.fetch(IndexId::spic, "MAN"), emu::InputError);
    EXPECT_EQ(lib.fetch_sequence("RUN"), std::vector<Bytes>{spst_row("RUN")});
}

TEST_F(LibraryTest, AFreedRowJoinsTheFreeChainAndIsReused) {
    for (const char* name : {"TCCA", "TCCB", "TCCC"}) {
        lib.store(StoreRequest{.index = IndexId::cc, .kind = 0x01, .name = name}, pattern(64, 3));
    }
    lib.remove({IndexId::cc, "TCCB", ""});
    const Bytes block = raw_block("ANIM.CC.INDEX", 0);
    EXPECT_EQ(get_f(std::span(block).subspan(20)), 2u);          // control row: free = row 2
    EXPECT_EQ(block[2 * 32 + 13], row_free);                     // FLAGS X'80'
    EXPECT_EQ(get_f(std::span(block).subspan(2 * 32 + 16)), 0u); // ADDR: the next free, none
    EXPECT_EQ(lib.list(IndexId::cc).size(), 2u);
    const IndexRow reused =
        lib.store(StoreRequest{.index = IndexId::cc, .kind = 0x03, .name = "RCCD"}, pattern(40, 4));
    EXPECT_EQ(reused.row, 2u);
    const ControlRow c = lib.control(IndexId::cc);
    EXPECT_EQ(c.free, 0u);
    EXPECT_EQ(c.rows, 4u);
    EXPECT_EQ(c.high_water2, 40u); // RSCC.LIB for an RCC
    EXPECT_EQ(lib.fetch(IndexId::cc, "RCCD"), pattern(40, 4));
    EXPECT_EQ(lib.fetch(IndexId::cc, "TCCC"), pattern(64, 3));
}

// R-C4: the control-curve libraries of fig 3.1, one index ANIM.CC.INDEX over two datasets:
// TCCs (KIND 1) and ACCs (KIND 2) in ANIM.TCC.LIB, RCCs (3) and SCCs (4) in ANIM.RSCC.LIB, each
// appended at its own library's high-water mark (layouts.md sections 9 and 12).
TEST_F(LibraryTest, ControlCurvesGoToTheLibraryOfTheirKind_RC4) {
    const Bytes tcc = pattern(64, 1);
    const Bytes acc = pattern(48, 2);
    const Bytes rcc = pattern(40, 3);
    const Bytes scc = pattern(24, 4);
    EXPECT_EQ(lib.store(StoreRequest{.index = IndexId::cc, .kind = 0x01, .name = "PATH"}, tcc).addr,
              0u);
    EXPECT_EQ(lib.store(StoreRequest{.index = IndexId::cc, .kind = 0x03, .name = "TURN"}, rcc).addr,
              0u);
    EXPECT_EQ(
        lib.store(StoreRequest{.index = IndexId::cc, .kind = 0x02, .name = "STEER"}, acc).addr,
        64u);
    EXPECT_EQ(lib.store(StoreRequest{.index = IndexId::cc, .kind = 0x04, .name = "GROW"}, scc).addr,
              40u);
    const ControlRow c = lib.control(IndexId::cc);
    EXPECT_EQ(c.rows, 5u);
    EXPECT_EQ(c.high_water1, 64u + 48u); // ANIM.TCC.LIB
    EXPECT_EQ(c.high_water2, 40u + 24u); // ANIM.RSCC.LIB
    const Bytes tcc_lib = raw_block("ANIM.TCC.LIB", 0);
    EXPECT_EQ(Bytes(tcc_lib.begin(), tcc_lib.begin() + 64), tcc);
    EXPECT_EQ(Bytes(tcc_lib.begin() + 64, tcc_lib.begin() + 112), acc);
    const Bytes rscc_lib = raw_block("ANIM.RSCC.LIB", 0);
    EXPECT_EQ(Bytes(rscc_lib.begin(), rscc_lib.begin() + 40), rcc);
    EXPECT_EQ(Bytes(rscc_lib.begin() + 40, rscc_lib.begin() + 64), scc);
    EXPECT_EQ(lib.fetch(IndexId::cc, "STEER"), acc);
    EXPECT_EQ(lib.fetch(IndexId::cc, "GROW"), scc);
}

// R-S7: COPY then modify; the copy uses what the original uses.
TEST_F(LibraryTest, CopyMakesAnIndependentItemSharingItsReferences_RS7) {
    lib.store(StoreRequest{.index = IndexId::upic, .name = "MAN", .name2 = "ARM"}, pattern(90, 5));
    lib.store(StoreRequest{.index = IndexId::spic, .name = "MAN"}, pattern(200, 6));
    lib.add_reference({IndexId::upic, "MAN", "ARM"}, {IndexId::spic, "MAN", ""});
    const IndexRow copy = lib.copy({IndexId::spic, "MAN", ""}, "MAN2");
    EXPECT_EQ(copy.refs, 0u);
    EXPECT_EQ(lib.fetch(IndexId::spic, "MAN2"), pattern(200, 6));
    EXPECT_EQ(lib.find(IndexId::upic, "MAN", "ARM")->refs, 2u);
    lib.store(StoreRequest{.index = IndexId::spic, .name = "MAN2", .replace = Replace::if_unused},
              pattern(200, 7));
    EXPECT_EQ(lib.fetch(IndexId::spic, "MAN"), pattern(200, 6));
    try {
        lib.remove({IndexId::upic, "MAN", "ARM"});
        FAIL();
    } catch (const ItemInUseError& e) {
        EXPECT_STREQ(e.what(), "UPIC MAN.ARM IS USED BY SPIC MAN, SPIC MAN2: DON'T MODIFY");
    }
}

// R-S7: "a DON'T MODIFY condition when COUNTER > 0" (l. 2384): replacing a used item is refused
// naming its dependants, unless the user means to change it everywhere (R-S10).
TEST_F(LibraryTest, ReplacingAUsedItemIsRefusedUnlessASharedChangeIsAsked_RS7_RS10) {
    lib.store(StoreRequest{.index = IndexId::upic, .name = "MAN", .name2 = "ARM"}, pattern(90, 5));
    lib.store(StoreRequest{.index = IndexId::spic, .name = "MAN"}, pattern(200, 6));
    lib.add_reference({IndexId::upic, "MAN", "ARM"}, {IndexId::spic, "MAN", ""});
    StoreRequest change{
        .index = IndexId::upic, .name = "MAN", .name2 = "ARM", .replace = Replace::if_unused};
    try {
        lib.store(change, pattern(90, 9));
        FAIL() << "expected ItemInUseError";
    } catch (const ItemInUseError& e) {
        EXPECT_STREQ(e.what(), "UPIC MAN.ARM IS USED BY SPIC MAN: DON'T MODIFY");
    }
    EXPECT_EQ(lib.fetch(IndexId::upic, "MAN", "ARM"), pattern(90, 5)); // nothing lost
    change.replace = Replace::shared_change;
    const IndexRow changed = lib.store(change, pattern(90, 9));
    EXPECT_EQ(changed.refs, 1u); // SPIC MAN still depends on it, and now sees the change
    EXPECT_EQ(lib.fetch(IndexId::upic, "MAN", "ARM"), pattern(90, 9));
}

TEST_F(LibraryTest, ScenesPointAtTheirActivityAndCameraTables) {
    SceneTables tables{.activities = scene_table(2, 1), .cameras = scene_table(1, 2), .codes = 7};
    lib.store_scene("STREET", tables);
    const SceneTables back = lib.fetch_scene("STREET");
    EXPECT_EQ(back.activities, tables.activities);
    EXPECT_EQ(back.cameras, tables.cameras);
    EXPECT_EQ(back.codes, 7u);
    const IndexRow row = *lib.find(IndexId::scn, "STREET");
    EXPECT_EQ(get_h(row.specific), 2u);
    EXPECT_EQ(get_h(std::span(row.specific).subspan(2)), 1u);
    const ControlRow c = lib.control(IndexId::scn);
    EXPECT_EQ(c.high_water1, 8u + 104u); // ACT.LIB
    EXPECT_EQ(c.high_water2, 8u + 52u);  // CIT.LIB
    Bytes bad = scene_table(2, 1);
    bad.pop_back();
    EXPECT_THROW(lib.store_scene("BAD", {.activities = bad, .cameras = scene_table(1, 2)}),
                 emu::InputError);
}

TEST_F(LibraryTest, AFrameSetIsReachedThroughItsPictureIndexRow) {
    lib.store(
        StoreRequest{
            .index = IndexId::upic, .kind = 0x02, .name = "WALKFS", .specific = {0x00, 0x14}},
        pattern(700, 8));
    const IndexRow fs = lib.add_frame_set("WALKFS", "", false);
    EXPECT_EQ(fs.addr, 1u); // row 1 of UPIC.INDEX
    EXPECT_EQ(get_h(fs.specific), 20u);
    EXPECT_EQ(lib.fetch(IndexId::seqfs, "WALKFS"), pattern(700, 8));
    EXPECT_EQ(lib.find(IndexId::upic, "WALKFS")->refs, 1u);
}

TEST_F(LibraryTest, BadRowsAreRefusedNamingDatasetRowAndField) {
    lib.store(StoreRequest{.index = IndexId::upic, .name = "SKY"}, pattern(500, 1));
    Bytes block = raw_block("ANIM.UPIC.INDEX", 0);
    // ADDR naming block 9 of a one-block library.
    put_f(std::span(block).subspan(32 + 16), 9u << 16);
    write_raw_block("ANIM.UPIC.INDEX", 0, block);
    expect_error([&] { lib.fetch(IndexId::upic, "SKY"); },
                 "ANIM.UPIC.INDEX row 1 (UPIC SKY.): ADDR field block 9 is past the end of "
                 "ANIM.UPIC.LIB (1 blocks)");
    // A LEN that runs past the end.
    put_f(std::span(block).subspan(32 + 16), 0);
    put_f(std::span(block).subspan(32 + 20), 4'000);
    write_raw_block("ANIM.UPIC.INDEX", 0, block);
    expect_error([&] { lib.fetch(IndexId::upic, "SKY"); }, "LEN field 4000 runs past the end");
    // A control row that is not *CTRL.
    block[0] = 0xC1;
    write_raw_block("ANIM.UPIC.INDEX", 0, block);
    expect_error([&] { lib.list(IndexId::upic); },
                 "ANIM.UPIC.INDEX block 0 row 0: NAME field is 'ACTRL', not *CTRL");
    expect_error([&] { lib.open(); }, "not *CTRL");
}

TEST_F(LibraryTest, TheLibrariesOpenAgainAndGrowByTheirSecondaryExtents) {
    lib.store(StoreRequest{.index = IndexId::flm, .name = "FILM1"}, pattern(20'000, 2));
    lib.close();
    Libraries again(*t.machine, services, 0);
    again.open();
    EXPECT_EQ(again.fetch(IndexId::flm, "FILM1"), pattern(20'000, 2));
    ASSERT_EQ(again.list(IndexId::flm).size(), 1u);
    EXPECT_EQ(again.list(IndexId::flm)[0].name, "FILM1");
    again.close();
    unmount_pack();
    dev::CkdImage image = dev::CkdImage::open(pack);
    const emu::dasd::CheckReport report = emu::dasd::check_pack(image);
    EXPECT_TRUE(report.accepted());
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume volume(store);
    // 20,000 bytes are 6 blocks, 3 tracks with the EOF: the 2-track primary and a secondary.
    EXPECT_EQ(volume.find("ANIM.SCNT.LIB")->extents.size(), 2u);
}

// R-F3: the datasets of section 12, as Hercules lists them and reads them.
TEST_F(LibraryTest, HerculesListsTheDatasetsAndReadsALibraryUnchanged_RF3) {
    if (!emu::test::on_path("dasdls") || !emu::test::on_path("dasdseq")) {
        GTEST_SKIP() << "dasdls or dasdseq is not on PATH";
    }
    lib.store(StoreRequest{.index = IndexId::upic, .name = "TITLE"}, pattern(5'000, 3));
    lib.store(StoreRequest{.index = IndexId::upic, .name = "END"}, pattern(400, 4));
    const Bytes b0 = raw_block("ANIM.UPIC.LIB", 0);
    const Bytes b1 = raw_block("ANIM.UPIC.LIB", 1);
    lib.close();
    unmount_pack();
    const std::string ls = emu::test::capture("dasdls -hdr -dsnl=20 '" + pack.string() + "' 2>&1");
    for (const char* dsname :
         {"ANIM.UPIC.LIB", "ANIM.SPIC.LIB", "ANIM.SEQ.LIB", "ANIM.ANGT.LIB", "ANIM.ACT.LIB",
          "ANIM.TCC.LIB", "ANIM.RSCC.LIB", "ANIM.CIT.LIB", "ANIM.SCNT.LIB", "ANIM.UPIC.INDEX",
          "ANIM.SPIC.INDEX", "ANIM.SEQ.INDEX", "ANIM.ANGT.INDEX", "ANIM.SCN.INDEX", "ANIM.CC.INDEX",
          "ANIM.FLM.INDEX", "ANIM.SEQFS.INDX", "ANIM.WORK", "ANIM.XREF"}) {
        EXPECT_NE(ls.find(dsname), std::string::npos) << dsname << "\n" << ls;
    }
    EXPECT_NE(ls.find("PS  F      3520  3520"), std::string::npos) << ls;
    EXPECT_NE(ls.find("PS  FB       32  3520"), std::string::npos) << ls;
    EXPECT_NE(ls.find("PS  FB       20  3520"), std::string::npos) << ls;
    emu::test::capture("cd '" + dir.path().string() + "' && dasdseq '" + pack.string() +
                       "' ANIM.UPIC.LIB >/dev/null 2>&1");
    const std::string got = read_host_file(dir / "ANIM.UPIC.LIB");
    std::string expected(b0.begin(), b0.end());
    expected.append(b1.begin(), b1.end());
    EXPECT_EQ(got.size(), expected.size());
    EXPECT_TRUE(got == expected);
}

// R-S7, "items can be put on tape": out to a standard-labelled 2401 tape by channel program and
// back, the X'40' flag set and cleared, a fetch meanwhile refused naming the tape.
TEST_F(LibraryTest, AnItemGoesToTapeAndComesBack_RS7) {
    const std::filesystem::path reel = dir / "anim03.aws";
    {
        // The operator's IEHINITT (`m44 tape init`): VOL1, a dummy HDR1, a tape mark.
        const emu::LabelRecord vol1 = emu::build_vol1(emu::Vol1Label{.volser = "ANIM03"});
        const emu::LabelRecord hdr1 = emu::build_dummy_hdr1();
        const std::vector<dev::AwsRecord> records{{.data = {vol1.begin(), vol1.end()}},
                                                  {.data = {hdr1.begin(), hdr1.end()}},
                                                  {.data = {}, .tape_mark = true}};
        const auto bytes = dev::AwsTape::encode(records);
        std::ofstream(reel, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<std::streamsize>(bytes.size()));
    }
    t.machine->tape(0).mount(reel, true);
    const Bytes sky = pattern(9'000, 1);
    lib.store(StoreRequest{.index = IndexId::upic, .name = "SKY"}, sky);
    lib.store(StoreRequest{.index = IndexId::angt, .name = "WALK"}, pattern(700, 2));
    lib.store(StoreRequest{.index = IndexId::spic, .name = "MAN"}, pattern(64, 3));
    lib.store_sequence("RUN", 0x05, {spst_row("RUN")}, 10);
    lib.add_reference({IndexId::spic, "MAN", ""}, {IndexId::seq, "RUN", ""});
    EXPECT_THROW(lib.put_on_tape({IndexId::spic, "MAN", ""}, 0), ItemInUseError); // REFS 1
    const LibraryCounters before = lib.counters();
    const IndexRow out = lib.put_on_tape({IndexId::upic, "SKY", ""}, 0);
    // HDR1, HDR2, the 9,000 bytes in three blocks of 3,520 at most, EOF1, EOF2.
    EXPECT_EQ(lib.counters().tape_blocks_written - before.tape_blocks_written, 7U);
    EXPECT_EQ(out.flags, row_on_tape);
    EXPECT_EQ(out.addr, (3u << 16) | 1u); // ANIM03, file 1
    EXPECT_EQ(raw_block("ANIM.UPIC.INDEX", 0)[32 + 13], 0x40);
    EXPECT_EQ(lib.control(IndexId::upic).high_water1, 0u); // it was last: its space is back
    expect_error([&] { lib.fetch(IndexId::upic, "SKY"); },
                 "UPIC SKY. IS ON TAPE ANIM03 (FILE 1) ONLY: READ IT BACK FROM TAPE FIRST");
    EXPECT_EQ(lib.put_on_tape({IndexId::angt, "WALK", ""}, 0).addr, (3u << 16) | 2u);
    const IndexRow back = lib.read_from_tape({IndexId::upic, "SKY", ""}, 0);
    EXPECT_EQ(back.flags, 0);
    EXPECT_EQ(raw_block("ANIM.UPIC.INDEX", 0)[32 + 13], 0x00);
    EXPECT_EQ(lib.fetch(IndexId::upic, "SKY"), sky);
    lib.read_from_tape({IndexId::angt, "WALK", ""}, 0);
    EXPECT_EQ(lib.fetch(IndexId::angt, "WALK"), pattern(700, 2));
    // The reel, read offline as `m44 tape ls` reads it: two labelled files.
    t.machine->tape(0).unmount();
    dev::AwsTape tape = dev::AwsTape::open(reel, dev::AwsTape::Access::read_only);
    const emu::TapeDirectory directory = emu::read_directory(tape);
    ASSERT_TRUE(directory.labelled());
    EXPECT_EQ(directory.vol1->volser, "ANIM03");
    ASSERT_EQ(directory.files.size(), 2u);
    EXPECT_EQ(directory.files[0].hdr1->dataset_id, "ANIM.UPIC.SKY");
    EXPECT_EQ(directory.files[0].blocks, 3u);
    EXPECT_EQ(directory.files[0].bytes, 9'000u);
    EXPECT_EQ(directory.files[1].hdr1->dataset_id, "ANIM.ANGT.WALK");
    EXPECT_FALSE(directory.incomplete.has_value());
}

} // namespace
} // namespace anim

namespace anim {
namespace {

// Issue 16's first defect: a library or index block shorter than its BLKSIZE (a damaged or
// foreign pack) was indexed past its end by the read-modify-write of an item (a segfault in
// `lib load`) and by the listings. Now the block's length is checked against the DSCB when it
// is read: a clear error naming the dataset, the block and both lengths, and nothing written.
class ShortBlockTest : public LibraryTest {
protected:
    // Rewrites record `record` of the dataset's first track with only its first `bytes`.
    void shorten(const std::string& dsname, std::uint8_t record, std::size_t bytes) {
        lib.close();
        unmount_pack();
        {
            dev::CkdImage image = dev::CkdImage::open(pack);
            emu::dasd::Cchhr first{};
            {
                emu::dasd::ImageVolumeStore store(image);
                emu::dasd::Volume volume(store);
                const auto info = volume.find(dsname);
                const emu::dasd::Extent e = info->extents.at(0);
                first = emu::dasd::Cchhr{.cylinder = e.begin_cylinder, .head = e.begin_head};
            }
            dev::CkdTrack track = image.read_track(first.cylinder, first.head);
            for (dev::CkdRecord& r : track.records) {
                if (r.count.record == record) {
                    r.data.resize(bytes);
                    r.count.data_length = static_cast<std::uint16_t>(bytes);
                }
            }
            image.write_track(track);
            image.sync();
        }
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
    }
    std::string pack_bytes() { return read_host_file(pack); }
};

TEST_F(ShortBlockTest, AShortLibraryBlockRefusesTheStoreNamingItAndWritesNothing) {
    lib.store(StoreRequest{.index = IndexId::upic, .name = "TITLE"}, pattern(1'000, 3));
    shorten("ANIM.UPIC.LIB", 1, 640); // block 0 of ANIM.UPIC.LIB: 640 bytes of its 3520
    const std::string before = pack_bytes();
    lib.open();
    // The next item goes after TITLE, into block 0: its read-modify-write reads the short block.
    expect_error(
        [&] { lib.store(StoreRequest{.index = IndexId::upic, .name = "END"}, pattern(400, 4)); },
        "dataset ANIM.UPIC.LIB: block 0 has 640 bytes; its DSCB says RECFM F, BLKSIZE "
        "3520");
    lib.close();
    EXPECT_EQ(pack_bytes(), before);
}

TEST_F(ShortBlockTest, AShortIndexBlockRefusesTheListingNamingIt) {
    lib.store(StoreRequest{.index = IndexId::upic, .name = "TITLE"}, pattern(1'000, 3));
    shorten("ANIM.UPIC.INDEX", 1, 320); // ten of the block's 110 rows
    const std::string before = pack_bytes();
    // Opening the libraries reads the index's first block (its control row) into core.
    expect_error([&] { lib.open(); },
                 "dataset ANIM.UPIC.INDEX: block 0 (RECFM FB, BLKSIZE 3520): 2314 at 130, "
                 "cylinder 1 head 0: reading records into core: device 130: CE DE, channel IL, "
                 "residual 3200");
    EXPECT_EQ(pack_bytes(), before);
}

} // namespace
} // namespace anim
