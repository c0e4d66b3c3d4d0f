// Tests of the R-I6 LOAD job (animsys/batch/deck_loader.h): the demonstration deck
// tapes/decks/manwoman.deck and small decks of every other kind are built in core, filed in the
// libraries of a 2314 pack (R-F3) and read back: core -> pack -> core, byte for byte, through
// each view's load(). Reference counts after the load (R-S7, R-F4), refusals that store nothing,
// the in-core sequence table (R-Q2), golden bytes against docs/layouts.md sections 2, 3, 5 and
// 11, and the whole job through the 2540 and the 1403.
#include "animsys/batch/deck_loader.h"
#include "animsys/batch/deck_loader_charges.h"
#include "animsys/core/sequence_table.h"
#include "animsys/core/upic_array.h"
#include "animsys/library/libraries.h"
#include "animsys/sequence/motion_mapping.h"
#include "emulator/core/error.h"
#include "emulator/dasd/image_volume_store.h"
#include "tests/support/animsys_area.h"
#include "tests/support/deck_cards.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/shipped_deck.h"
#include "tests/support/test_installation.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace anim::batch {
namespace {

using test::card;
using test::statement;
Deck deck_of(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) {
        text += line + "\n";
    }
    return parse_deck(cards_from_text(text));
}

// A fresh volume ANIM01 on 2314 drive 0 with the libraries formatted on it, and the array area.
class DeckLoaderTest : public ::testing::Test {
protected:
    DeckLoaderTest() {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        lib.format();
    }

    Bytes core_bytes(ArrayHandle h, std::size_t n) {
        Bytes out(n);
        area.storage().load_bytes(area.address(h), out);
        return out;
    }
    const StoredItem& item(const LoadReport& r, const std::string& kind, const std::string& name) {
        for (const StoredItem& i : r.items) {
            if (i.kind == kind && i.name == name) {
                return i;
            }
        }
        ADD_FAILURE() << kind << " " << name << " not in the report";
        return r.items.front();
    }
    // core -> pack -> core: the library bytes equal the built array's first bytes and the array
    // the view's load() makes of them.
    void round_trip(const CoreArray& built, const Bytes& fetched, const ArrayName& reload_as,
                    std::size_t skip = 0) {
        const Bytes in_core = core_bytes(built.handle, fetched.size());
        EXPECT_TRUE(std::equal(in_core.begin() + static_cast<std::ptrdiff_t>(skip), in_core.end(),
                               fetched.begin() + static_cast<std::ptrdiff_t>(skip)))
            << area.name(built.handle);
        const ArrayHandle back = load_library_form(area, built.kind, reload_as, fetched);
        EXPECT_EQ(core_bytes(back, fetched.size()), fetched) << area.name(built.handle);
        area.free(back);
    }
    std::vector<ControlRow> controls() {
        std::vector<ControlRow> out;
        for (IndexId index : all_indexes) {
            out.push_back(lib.control(index));
        }
        return out;
    }
    static void expect_same(const std::vector<ControlRow>& a, const std::vector<ControlRow>& b) {
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].rows, b[i].rows) << a[i].short_name;
            EXPECT_EQ(a[i].free, b[i].free) << a[i].short_name;
            EXPECT_EQ(a[i].high_water1, b[i].high_water1) << a[i].short_name;
            EXPECT_EQ(a[i].high_water2, b[i].high_water2) << a[i].short_name;
        }
    }
    // The shipped deck, then WOMRUN made from RUN by motion mapping (R-Q6), as the main job does.
    void load_shipped_and_map() {
        (void)load_deck(*t.machine, area, lib, test::shipped_deck());
        (void)map_motion(area, lib, "RUN", "WOMAN", "WOMRUN");
    }
    std::string error_of(const Deck& deck, LoadOptions options = {}) {
        try {
            (void)load_deck(*t.machine, area, lib, deck, options);
        } catch (const emu::InputError& e) {
            return e.what();
        }
        return "";
    }

    emu::test::ScratchDir dir{"m44_loader_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries lib{*t.machine, services, 0};
    ArrayArea area{t.machine->supervisor()};
};

// R-I6, R-F3: every item of the MAN and WOMAN deck, core -> pack -> core byte for byte.
TEST_F(DeckLoaderTest, RI6_RF3_ManWomanRoundTripsByteForByte) {
    const LoadReport r =
        load_deck(*t.machine, area, lib, test::shipped_deck(), {.keep_in_core = true});
    ASSERT_EQ(r.items.size(), 36U); // 32 UPICs, 2 SPICs, 1 angle table, 1 sequence
    int upics = 0;
    for (const StoredItem& i : r.items) {
        if (i.kind == "UPIC") {
            ++upics;
            const std::string a = i.name.substr(0, i.name.find('.'));
            const std::string b = i.name.substr(i.name.find('.') + 1);
            const Bytes fetched = lib.fetch(IndexId::upic, a, b);
            EXPECT_EQ(fetched.size(), i.bytes);
            round_trip(i.arrays.at(0), fetched, {.a = "RTRIP", .b = b});
        } else if (i.kind == "SPIC") {
            const Bytes fetched = lib.fetch(IndexId::spic, i.name);
            // The library form has NA = NU (layouts.md section 3); the rest is as built.
            EXPECT_EQ(get_h(std::span(fetched).subspan(0, 2)), fetched.size() / 16);
            round_trip(i.arrays.at(0), fetched, {.a = "R" + i.name.substr(0, 5)}, 2);
        } else if (i.kind == "ANGT") {
            round_trip(i.arrays.at(0), lib.fetch(IndexId::angt, i.name), {.a = "RTRIP"});
        } else {
            ASSERT_EQ(i.kind, "SEQ");
            // R-Q2: the rows in the in-core table are the SEQ.LIB rows.
            const std::vector<Bytes> rows = lib.fetch_sequence(i.name);
            ASSERT_TRUE(r.sequence_table.has_value());
            ASSERT_EQ(rows.size(), 1U);
            const std::uint32_t at = area.address(*r.sequence_table) + 8 +
                                     20 * static_cast<std::uint32_t>(i.sequence_row - 1);
            Bytes in_core(20);
            area.storage().load_bytes(at, in_core);
            EXPECT_EQ(in_core, rows[0]) << i.name;
        }
    }
    EXPECT_EQ(upics, 32);
}

// R-S7, R-F4: one count for each referring item.
TEST_F(DeckLoaderTest, RS7_ReferenceCountsAfterTheLoad) {
    load_shipped_and_map();
    const auto head = lib.find(IndexId::upic, "MAN", "HEAD");
    ASSERT_TRUE(head.has_value());
    EXPECT_EQ(head->refs, 1); // SPIC MAN, once for the SPIC (not per node)
    EXPECT_EQ(lib.dependants({IndexId::upic, "MAN", "HEAD"}),
              (std::vector<ItemRef>{{IndexId::spic, "MAN", ""}}));
    EXPECT_EQ(lib.find(IndexId::spic, "MAN")->refs, 1);
    EXPECT_EQ(lib.dependants({IndexId::spic, "MAN", ""}),
              (std::vector<ItemRef>{{IndexId::seq, "RUN", ""}}));
    EXPECT_EQ(lib.find(IndexId::angt, "RUNA")->refs, 2);
    EXPECT_EQ(lib.dependants({IndexId::angt, "RUNA", ""}),
              (std::vector<ItemRef>{{IndexId::seq, "RUN", ""}, {IndexId::seq, "WOMRUN", ""}}));
    EXPECT_EQ(lib.find(IndexId::seq, "RUN")->refs, 0);
    try {
        lib.remove({IndexId::spic, "MAN", ""});
        ADD_FAILURE() << "removing SPIC MAN was not refused";
    } catch (const ItemInUseError& e) {
        EXPECT_NE(std::string(e.what()).find("SEQUENCE RUN"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("DON'T MODIFY"), std::string::npos) << e.what();
    }
}

// Golden bytes (layouts.md sections 2, 3, 5, 11): UPIC MAN.NECK, its index row's specific bytes,
// SPIC MAN's header and the SEQ.LIB row of RUN.
TEST_F(DeckLoaderTest, RI6_GoldenBytesOfTheLoadedItems) {
    (void)load_deck(*t.machine, area, lib, test::shipped_deck());
    const Bytes neck = lib.fetch(IndexId::upic, "MAN", "NECK");
    const Bytes expected_neck{
        0x00, 0x07, 0x00, 0x07, 0x00, 0x02, 0x00, 0x02, 0x00, 0x00, // NA 7 NU 7 HA 2 HU 2
        0x3F, 0xCC, 0xCC, 0xCD, 0x41, 0x1E, 0x66, 0x66, 0x00, 0x00, // pivot (0.05, 1.90)
        0x40, 0x14, 0x7A, 0xE1, 0x41, 0x22, 0x66, 0x66, 0x00, 0x00, // hinge (0.08, 2.15)
        0xBF, 0x7A, 0xE1, 0x48, 0x41, 0x1E, 0x66, 0x66, 0x00, 0x00, // (-0.03, 1.90) I 0
        0x00, 0x00, 0x00, 0x00, 0x41, 0x22, 0x66, 0x66, 0x00, 0x01, // (0.00, 2.15) I 1
        0x40, 0x21, 0x47, 0xAE, 0x41, 0x1E, 0x66, 0x66, 0x00, 0x00, // (0.13, 1.90) I 0
        0x40, 0x28, 0xF5, 0xC3, 0x41, 0x22, 0x66, 0x66, 0x00, 0x01, // (0.16, 2.15) I 1
    };
    EXPECT_EQ(neck, expected_neck);
    const auto neck_row = lib.find(IndexId::upic, "MAN", "NECK");
    EXPECT_EQ(neck_row->specific,
              (std::array<std::uint8_t, 8>{0x00, 0x07, 0x00, 0x02, 0x00, 0x07, 0x00, 0x02}));
    // SPIC.INDEX: H NU 17, H 16 UPIC nodes, H NA 17, H 0.
    EXPECT_EQ(lib.find(IndexId::spic, "MAN")->specific,
              (std::array<std::uint8_t, 8>{0x00, 0x11, 0x00, 0x10, 0x00, 0x11, 0x00, 0x00}));
    const Bytes man = lib.fetch(IndexId::spic, "MAN");
    ASSERT_EQ(man.size(), 17U * 16U);
    EXPECT_EQ(Bytes(man.begin(), man.begin() + 16),
              (Bytes{0x00, 0x11, 0x00, 0x11, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
    // Row 2, the principal node TRUNK: FN 0, SN 3 (NECK), HFN 0, BN 0, KIND 00, AREF 0.
    EXPECT_EQ(Bytes(man.begin() + 16, man.begin() + 32),
              (Bytes{0xE3, 0xD9, 0xE4, 0xD5, 0xD2, 0x40, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0}));
    // ANGT.INDEX: H NU 11 rows, H NKU 6.
    EXPECT_EQ(lib.find(IndexId::angt, "RUNA")->specific,
              (std::array<std::uint8_t, 8>{0x00, 0x0B, 0x00, 0x06, 0, 0, 0, 0}));
    // SEQ.LIB: RUN, SPST X'05', IF 3, S1 MAN, S2 RUNA; SEQ.INDEX frames 6 + 3 x 5 = 21.
    const std::vector<Bytes> run = lib.fetch_sequence("RUN");
    ASSERT_EQ(run.size(), 1U);
    EXPECT_EQ(run[0], (Bytes{0xD9, 0xE4, 0xD5, 0x40, 0x40, 0x40, 0x05, 0x03, 0xD4, 0xC1,
                             0xD5, 0x40, 0x40, 0x40, 0xD9, 0xE4, 0xD5, 0xC1, 0x40, 0x40}));
    const auto run_row = lib.find(IndexId::seq, "RUN");
    EXPECT_EQ(run_row->kind, 0x05);
    EXPECT_EQ(run_row->len, 1U);
    EXPECT_EQ(run_row->specific, (std::array<std::uint8_t, 8>{0x00, 0x15, 0, 0, 0, 0, 0, 0}));
}

// R-I6: a deck with one bad reference stores nothing; the message names the card and field.
TEST_F(DeckLoaderTest, RI6_ABadReferenceStoresNothing) {
    Deck deck = test::shipped_deck();
    deck.sequences[0].angle_table = "RUNB";
    const int card = deck.sequences[0].card;
    const std::vector<ControlRow> before = controls();
    const AreaUsage usage = area.usage();
    EXPECT_EQ(error_of(deck), "card " + std::to_string(card) +
                                  " (SEQ RUN, ANGT): ANGLE TABLE RUNB IS NOT IN THE LIBRARY NOR "
                                  "IN THE DECK");
    expect_same(before, controls());
    EXPECT_TRUE(lib.list(IndexId::upic).empty());
    EXPECT_EQ(area.usage().in_use, usage.in_use);
}

// R-S7: a name already in the library is refused; with replace, a used item is DON'T MODIFY.
TEST_F(DeckLoaderTest, RS7_TakenNamesAndReplacing) {
    load_shipped_and_map();
    const std::vector<ControlRow> before = controls();
    const std::string taken = error_of(test::shipped_deck());
    EXPECT_NE(taken.find("(UPIC MAN.TRUNK, NAME): UPIC MAN.TRUNK IS ALREADY IN THE LIBRARY"),
              std::string::npos)
        << taken;
    const std::string used = error_of(test::shipped_deck(), {.replace = true});
    EXPECT_NE(used.find("UPIC MAN.TRUNK IS USED BY SPIC MAN: DON'T MODIFY"), std::string::npos)
        << used;
    expect_same(before, controls());
    // An unused item is replaced, and its references are counted afresh.
    const Deck again =
        deck_of({statement("SEQ", "NAME=RUN,CODE=SPST,SPIC=WOMAN,ANGT=RUNA,IF=2"), "END"});
    const LoadReport r = load_deck(*t.machine, area, lib, again, {.replace = true});
    ASSERT_EQ(r.items.size(), 1U);
    EXPECT_TRUE(r.items[0].replaced);
    EXPECT_EQ(lib.find(IndexId::spic, "MAN")->refs, 0);
    EXPECT_EQ(lib.find(IndexId::spic, "WOMAN")->refs, 2);
    EXPECT_EQ(lib.find(IndexId::angt, "RUNA")->refs, 2);
    EXPECT_EQ(lib.fetch_sequence("RUN")[0][7], 2); // the new IF
}

// Issue 16: a sequence whose frames pass the index row's halfword was stored cut to 65,535 (and
// the main job refused it later). It is refused at load time, naming the card, and nothing is
// stored. RUN has 21 frames, so NC=4000 repeats make 84,000.
TEST_F(DeckLoaderTest, ASequenceOfMoreFramesThanTheIndexHoldsIsRefused) {
    load_shipped_and_map();
    const std::vector<ControlRow> before = controls();
    const std::string error =
        error_of(deck_of({statement("SEQ", "NAME=HUGE,CODE=SSS,SEQ=RUN,NC=4000"), "END"}));
    EXPECT_EQ(error, "card 1 (SEQ HUGE): its frames come to 84000; a sequence holds at most 65535 "
                     "(the frame count of its index row is a halfword)");
    expect_same(before, controls());
    EXPECT_FALSE(lib.find(IndexId::seq, "HUGE").has_value());
    // 3120 repeats, 65,520 frames, still fit.
    const LoadReport fits =
        load_deck(*t.machine, area, lib,
                  deck_of({statement("SEQ", "NAME=BIG,CODE=SSS,SEQ=RUN,NC=3120"), "END"}));
    ASSERT_EQ(fits.items.size(), 1U);
    // The frame count, a halfword in the first two index-specific bytes: 65,520 = X'FFF0'.
    EXPECT_EQ(lib.find(IndexId::seq, "BIG")->specific[0], 0xFF);
    EXPECT_EQ(lib.find(IndexId::seq, "BIG")->specific[1], 0xF0);
}

// R-Q2: the sequences go into one in-core table as they are read; it is freed with the arrays.
TEST_F(DeckLoaderTest, RQ2_SequencesGoIntoOneTableInCore) {
    const AreaUsage usage = area.usage();
    const LoadReport freed = load_deck(*t.machine, area, lib, test::shipped_deck());
    (void)map_motion(area, lib, "RUN", "WOMAN", "WOMRUN");
    EXPECT_FALSE(freed.sequence_table.has_value());
    EXPECT_EQ(area.usage().in_use, usage.in_use); // every array of the load is freed
    for (const StoredItem& i : freed.items) {
        EXPECT_TRUE(i.arrays.empty()) << i.name;
    }
    const Deck more =
        deck_of({statement("SEQ", "NAME=RUN2,CODE=SSS,SEQ=RUN,NC=2"),
                 statement("SEQ", "NAME=BOTH,CODE=CSC,SEQS=(RUN,WOMRUN,RUN2)"), "END"});
    const LoadReport kept = load_deck(*t.machine, area, lib, more, {.keep_in_core = true});
    ASSERT_TRUE(kept.sequence_table.has_value());
    EXPECT_EQ(area.kind(*kept.sequence_table), ArrayKind::sequence_table);
    // NU: RUN2 one row, BOTH (three names) two rows.
    EXPECT_EQ(area.storage().load_u16(area.address(*kept.sequence_table) + 2), 3);
    EXPECT_EQ(lib.find(IndexId::seq, "RUN2")->specific[1], 42); // 21 frames x 2 cycles
    EXPECT_EQ(lib.find(IndexId::seq, "BOTH")->specific[1], 84); // 21 + 21 + 42
    EXPECT_EQ(lib.find(IndexId::seq, "RUN")->refs, 2);          // RUN2 and BOTH
    EXPECT_EQ(lib.fetch_sequence("BOTH").size(), 2U);
}

// R-I6, R-F3: TCC, ACC, RCC, SCC, ACT, CAMERA, SCENE and FILM cards, each round-tripped.
TEST_F(DeckLoaderTest, RI6_RF3_EveryOtherKindLoadsAndRoundTrips) {
    load_shipped_and_map();
    const Deck deck = deck_of({
        statement("UPIC", "NAME=.MASK,POINTS=3"),
        card({{5, "-1.0"}, {15, "-1.0"}, {25, "0"}}),
        card({{5, "1.0"}, {15, "-1.0"}, {25, "1"}}),
        card({{5, "0.0"}, {15, "1.0"}, {25, "1"}}),
        statement("TCC", "NAME=PATH1"),
        card({{5, "0.0"}, {15, "0.0"}}),
        card({{5, "1.5"}, {15, "0.25"}}),
        card({{5, "3.0"}, {15, "0.5"}}),
        statement("ACC", "NAME=TILT"),
        card({{5, "0.0"}, {15, "0.0"}}),
        card({{5, "0.5"}, {15, "0.5"}}),
        statement("RCC", "NAME=SPIN,VALUES=4"),
        card({{1, "15.0"}, {9, "15.0"}, {17, "-7.5"}}),
        statement("SCC", "NAME=GROW"),
        card({{1, "1.1"}, {9, "1.1"}}),
        statement("ACT", "SCENE=STREET"),
        card({{1, "BRUN"},
              {10, "1"},
              {12, "RUN"},
              {19, "1"},
              {25, "48"},
              {31, "-5.5"},
              {61, "0.5"}}),
        card({{8, "EF"}, {31, "4.0"}, {61, "1.25"}}),
        card({{8, "CC"},
              {11, "PATH1"},
              {18, "SPIN"},
              {25, "GROW"},
              {32, "TILT"},
              {39, "1.5"},
              {49, "-2.0"}}),
        card({{1, "WRUN"}, {10, "2"}, {12, "WOMRUN"}, {19, "10"}, {25, "60"}}),
        statement("CAMERA", "SCENE=STREET"),
        card({{1, "HLD1"}, {19, "1"}, {25, "30"}}),
        card({{1, "PAN"}, {12, "BRUN"}, {19, "40"}, {25, "60"}, {31, "2.0"}}),
        card({{8, "CC"}, {11, "PATH1"}, {60, ".MASK"}}),
        statement("SCENE", "NAME=STREET"),
        statement("FILM", "NAME=CITY,SCENES=(STREET,STREET)"),
        "END",
    });
    const LoadReport r = load_deck(*t.machine, area, lib, deck, {.keep_in_core = true});
    ASSERT_EQ(r.items.size(), 7U); // ACT and CAMERA are filed with their SCENE
    for (const char* kind : {"TCC", "ACC", "RCC", "SCC"}) {
        const StoredItem& c = r.items.at(static_cast<std::size_t>(
            std::find_if(r.items.begin(), r.items.end(),
                         [&](const StoredItem& i) { return i.kind == kind; }) -
            r.items.begin()));
        round_trip(c.arrays.at(0), lib.fetch(IndexId::cc, c.name), {.a = "RTRIP"});
    }
    EXPECT_EQ(lib.find(IndexId::cc, "PATH1")->kind, 0x01);
    EXPECT_EQ(lib.find(IndexId::cc, "SPIN")->kind, 0x03);
    EXPECT_EQ(lib.find(IndexId::cc, "SPIN")->specific[1], 3); // values used
    const StoredItem& mask = item(r, "UPIC", ".MASK");
    round_trip(mask.arrays.at(0), lib.fetch(IndexId::upic, "", "MASK"), {.a = "RT", .b = "MASK"});

    const StoredItem& scene = item(r, "SCENE", "STREET");
    const SceneTables tables = lib.fetch_scene("STREET");
    ASSERT_EQ(scene.arrays.size(), 2U);
    round_trip(scene.arrays[0], tables.activities, {.a = "RTRIP"});
    round_trip(scene.arrays[1], tables.cameras, {.a = "RTRIP"});
    EXPECT_EQ(get_h(std::span(tables.activities).subspan(2, 2)), 3); // BRUN, *CONT, WRUN
    // HLD1, two vacant gap rows (31-39), PAN and its *CONT row.
    EXPECT_EQ(get_h(std::span(tables.cameras).subspan(2, 2)), 5);

    const StoredItem& film = item(r, "FILM", "CITY");
    const Bytes film_bytes = lib.fetch(IndexId::flm, "CITY");
    round_trip(film.arrays.at(0), film_bytes, {.a = "RTRIP"});
    const IndexRow street = *lib.find(IndexId::scn, "STREET");
    // Row 1: STREET, last frame 60, the ACT and CIT addresses of its SCN.INDEX row.
    EXPECT_EQ(get_h(std::span(film_bytes).subspan(8 + 6, 2)), 60);
    EXPECT_EQ(get_f(std::span(film_bytes).subspan(8 + 8, 4)), street.addr);
    EXPECT_EQ(get_f(std::span(film_bytes).subspan(8 + 12, 4)), street.len);
    EXPECT_EQ(lib.find(IndexId::flm, "CITY")->specific,
              (std::array<std::uint8_t, 8>{0x00, 0x02, 0x00, 0x78, 0, 0, 0, 0})); // 2, 120

    // R-S7: the scene counts once on each sequence, curve and mask; the film once on the scene.
    EXPECT_EQ(lib.find(IndexId::seq, "RUN")->refs, 1);
    EXPECT_EQ(lib.find(IndexId::seq, "WOMRUN")->refs, 1);
    EXPECT_EQ(lib.find(IndexId::cc, "PATH1")->refs, 1);
    EXPECT_EQ(lib.find(IndexId::upic, "", "MASK")->refs, 1);
    EXPECT_EQ(lib.find(IndexId::scn, "STREET")->refs, 1);
    EXPECT_EQ(lib.dependants({IndexId::scn, "STREET", ""}),
              (std::vector<ItemRef>{{IndexId::flm, "CITY", ""}}));
}

// A curve of the wrong kind and a hinge row that is no hinge of the father's UPIC (read from the
// index row's HU when the UPIC is in the library).
TEST_F(DeckLoaderTest, RI6_WrongKindAndBadHingeAreRefused) {
    (void)load_deck(*t.machine, area, lib, test::shipped_deck());
    const Deck curve =
        deck_of({statement("RCC", "NAME=SPIN"), card({{1, "15.0"}}), statement("ACT", "SCENE=S1"),
                 card({{1, "A"}, {10, "1"}, {12, "RUN"}, {19, "1"}, {25, "9"}}),
                 card({{8, "CC"}, {11, "SPIN"}}), statement("SCENE", "NAME=S1"), "END"});
    EXPECT_EQ(error_of(curve), "card 5 (ACT SCENE=S1, TCC): CONTROL CURVE SPIN IS AN RCC, NOT "
                               "WHAT TCC NAMES");
    const Deck hinge =
        deck_of({statement("SPIC", "NAME=MAN2"), card({{1, "TRUNK"}, {8, "MAN"}}),
                 card({{1, "NECK"}, {8, "MAN"}, {15, "TRUNK"}, {22, "  6"}}), "END"});
    EXPECT_EQ(error_of(hinge), "card 3 (SPIC MAN2, HINGE): ROW 6 IS NOT A HINGE OF UPIC MAN.TRUNK "
                               "(ANIM.UPIC.INDEX), WHOSE HINGES ARE ROWS 2-5");
    EXPECT_FALSE(lib.find(IndexId::cc, "SPIN").has_value());
    EXPECT_FALSE(lib.find(IndexId::spic, "MAN2").has_value());
}

// R-I6: CORE FULL while building frees what the load allocated and stores nothing.
TEST_F(DeckLoaderTest, RI6_CoreFullStoresNothing) {
    const AreaUsage usage = area.usage();
    std::vector<std::string> lines{statement("UPIC", "NAME=.SMALL"), card({{5, "1.0"}}),
                                   statement("UPIC", "NAME=.BIG,POINTS=30000"), card({{5, "1.0"}}),
                                   "END"};
    const std::vector<ControlRow> before = controls();
    const std::string error = error_of(deck_of(lines));
    EXPECT_NE(error.find("card 3 (UPIC .BIG): CORE FULL"), std::string::npos) << error;
    EXPECT_NE(error.find("NOTHING IS STORED"), std::string::npos) << error;
    EXPECT_EQ(area.usage().in_use, usage.in_use);
    expect_same(before, controls());
}

// R-I6: the whole job, cards through the 2540 by channel program, the listing on the 1403.
TEST_F(DeckLoaderTest, RI6_TheJobReadsTheReaderAndPrintsTheListing) {
    const LoadJobReport job =
        run_load_job(*t.machine, area, lib, test::shipped_deck_images(), "MANWOMAN");
    EXPECT_EQ(job.cards, 349U);
    ASSERT_TRUE(job.load.has_value()) << job.error;
    EXPECT_EQ(job.load->items.size(), 36U);
    EXPECT_EQ(job.reading_ns, 21'004'306'500); // 349 cards at the 2540's 60 ms and a little
    // The filing starts later by the scan's CPU below, so the 2314 is at another angle.
    // The library forms are taken from core while filing (issue 12), so filing starts its CPU
    // later still.
    EXPECT_EQ(job.load->filing_ns, 35'610'615'750);
    // With the index searches, row decoding and ANIM.XREF scans charged (docs/cost-model.md,
    // "Charged core access"): 64.1 ms more CPU, most of it overlapped with the 2314's rotation.
    // Then the deck's scan (docs/cost-model.md, "The rest of the animation system's work"):
    // 349 cards of 72 columns (163.3 ms), their numbers and keywords; and the deck's one
    // sequence, RUN, an SPST of one row, encoded into the in-core table: 2 STC, IC, 3 L, LTR,
    // CH, 5 BC not taken, 2 LH, 2 ST, 2 STH, 2 CLI, 34,000 ns. Then the loader's own work
    // (issue 12; docs/cost-model.md, the deck loader's rows): the table of items checked
    // searched and written, the referees' kinds and references, the SPICs' hinges, R-A6's
    // names, what the views do not charge of the build (the pivots' rows, the angle table's
    // values) and the index-specific bytes and the sequence's rows taken from core: 37.9 ms.
    const emu::Ticks loader = 37'892'500;
    std::vector<Card> cards;
    for (const dev::CardImage& image : test::shipped_deck_images()) {
        cards.push_back(card_from_image(static_cast<int>(cards.size()) + 1, image));
    }
    const emu::Ticks scan = t.machine->cost_model().cost_of(deck_scan_profile(cards));
    EXPECT_EQ(scan, 193'039'500);
    EXPECT_EQ(job.cpu_ns, 275'351'750 + scan + 34'000 + loader);
    EXPECT_EQ(job.load->library_blocks_written, 36U); // a block for each item
    const std::string paper = t.paper.str();
    EXPECT_NE(paper.find("M44 LOAD JOB   DECK MANWOMAN"), std::string::npos);
    EXPECT_NE(paper.find("SPIC  MAN"), std::string::npos) << paper;
    EXPECT_NE(paper.find("REFS UPIC MAN.TRUNK, UPIC MAN.NECK"), std::string::npos) << paper;
    EXPECT_NE(paper.find("36 ITEMS STORED"), std::string::npos);
    EXPECT_EQ(job.lines, 43U); // the heading, a line or more for each item, the total
    // A refused deck is printed and nothing is stored.
    const LoadJobReport again =
        run_load_job(*t.machine, area, lib, test::shipped_deck_images(), "AGAIN");
    EXPECT_FALSE(again.load.has_value());
    EXPECT_NE(t.paper.str().find("DECK REFUSED, NOTHING STORED: card 18 (UPIC MAN.TRUNK, NAME)"),
              std::string::npos);
}

// R-I6: the scan of a deck as the FORTRAN program reads it, card by card with an A1 FORMAT.
// A statement (SEQ, the fourth keyword compared) whose one number is 15 (RUN2 is a name), and
// a data card with the numbers 12.5 and -3: 144 columns, 3 fields of 6 digits, 4 keywords.
TEST_F(DeckLoaderTest, RI6_TheDeckScanChargesColumnsNumbersAndKeywords) {
    const std::vector<Card> cards = cards_from_text("SEQ      NAME=RUN2,P=15\n    12.5   -3\n");
    const emu::Model44CostModel& model = t.machine->cost_model();
    const auto ns = [&](emu::Op op) { return model.time_of(op); };
    const emu::Ticks columns =
        144 * (ns(emu::Op::L) + ns(emu::Op::C) + ns(emu::Op::BC_not_taken) + ns(emu::Op::BXLE));
    const emu::Ticks fields = 3 * (2 * ns(emu::Op::LA) + ns(emu::Op::SR) + ns(emu::Op::ST) +
                                   2 * ns(emu::Op::BC_not_taken));
    const emu::Ticks digits = 6 * (ns(emu::Op::L) + ns(emu::Op::S) + ns(emu::Op::MH) +
                                   ns(emu::Op::AR) + ns(emu::Op::BXLE));
    const emu::Ticks keywords =
        4 * (2 * ns(emu::Op::C) + ns(emu::Op::BC_not_taken) + ns(emu::Op::BXLE));
    EXPECT_EQ(model.cost_of(deck_scan_profile(cards)), columns + fields + digits + keywords);
    EXPECT_EQ(columns + fields + digits + keywords, 1'048'250);
}

// R-Q6: "create a WOMAN and then by a simple mapping command create a new sequence WOMANRUN"
// (l. 1536-1538). RUN's angle table on WOMAN, whose 16 B names are MAN's: every row matches.
TEST_F(DeckLoaderTest, RQ6_RunMappedOntoWomanByOneCommand) {
    (void)load_deck(*t.machine, area, lib, test::shipped_deck());
    const AreaUsage usage = area.usage();
    const MotionMapping m = map_motion(area, lib, "RUN", "WOMAN", "WOMRUN");
    EXPECT_EQ(m.angle_table, "RUNA");
    EXPECT_EQ(m.frames, 21);
    EXPECT_EQ(m.matched.size(), 10U); // every segment row of RUNA
    EXPECT_TRUE(m.unmatched_rows.empty());
    // TRUNK, NECK, HEAD, the hands and the pelvis have no row: they keep their rest angles.
    EXPECT_EQ(m.unmoved_nodes,
              (std::vector<std::string>{"TRUNK", "NECK", "HEAD", "LHAND", "RHAND", "PELVIS"}));
    EXPECT_EQ(area.usage().in_use, usage.in_use); // the names were compared in core, then freed
    const std::vector<Bytes> rows = lib.fetch_sequence("WOMRUN");
    ASSERT_EQ(rows.size(), 1U);
    EXPECT_EQ(rows[0][6], 0x05); // SPST
    EXPECT_EQ(rows[0][7], 3);    // RUN's interpolation factor
    EXPECT_EQ(lib.find(IndexId::seq, "WOMRUN")->specific[1], 21);
    EXPECT_EQ(lib.find(IndexId::spic, "WOMAN")->refs, 1);
    EXPECT_EQ(lib.find(IndexId::angt, "RUNA")->refs, 2);
    EXPECT_NE(m.text().find("ROWS NAMING NOTHING IN WOMAN (IGNORED): NONE"), std::string::npos)
        << m.text();
}

// R-Q6, R-A6: a figure that shares only some names. DOG has MAN's TRUNK and LTHIGH and a TAIL
// of its own: LTHIGH matches, the nine other rows name nothing in DOG and are reported.
TEST_F(DeckLoaderTest, RQ6_PartlyOverlappingNamesAreReported) {
    (void)load_deck(*t.machine, area, lib, test::shipped_deck());
    const Deck dog = deck_of({
        statement("UPIC", "NAME=DOG.TAIL"),
        card({{5, "0.5"}, {15, "0.0"}, {25, "0"}}),
        card({{5, "1.5"}, {15, "0.5"}, {25, "1"}}),
        statement("SPIC", "NAME=DOG,ROWS=6"),
        card({{1, "TRUNK"}, {8, "MAN"}}),
        card({{1, "PELVIS"}, {8, "MAN"}, {15, "TRUNK"}, {22, "  2"}}),
        card({{1, "LTHIGH"}, {8, "MAN"}, {15, "PELVIS"}, {22, "  3"}}),
        card({{1, "TAIL"}, {15, "TRUNK"}, {22, "  2"}}),
        "END",
    });
    (void)load_deck(*t.machine, area, lib, dog);
    const MotionMapping m = map_motion(area, lib, "RUN", "DOG", "DOGRUN");
    EXPECT_EQ(m.matched, (std::vector<std::string>{"LTHIGH"}));
    EXPECT_EQ(m.unmatched_rows.size(), 9U);
    EXPECT_EQ(m.unmatched_rows.front(), "RTHIGH");
    EXPECT_EQ(m.unmoved_nodes, (std::vector<std::string>{"TRUNK", "PELVIS", "TAIL"}));
    EXPECT_NE(m.text().find("ROWS NAMING NOTHING IN DOG (IGNORED): RTHIGH, LSHIN"),
              std::string::npos)
        << m.text();
}

TEST_F(DeckLoaderTest, RQ6_MappingRefusalsNameTheItemAndStoreNothing) {
    (void)load_deck(*t.machine, area, lib, test::shipped_deck());
    (void)load_deck(*t.machine, area, lib,
                    deck_of({statement("SEQ", "NAME=STILL,CODE=SM,PIC=MAN"), "END"}));
    const std::vector<ControlRow> before = controls();
    auto refused = [&](std::string_view source, std::string_view target, std::string_view name) {
        try {
            (void)map_motion(area, lib, source, target, name);
        } catch (const emu::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(refused("WALK", "WOMAN", "WWALK"),
              "MAP WALK ONTO WOMAN: SEQUENCE WALK IS NOT IN THE LIBRARY");
    EXPECT_EQ(refused("RUN", "GIRL", "GRUN"), "MAP RUN ONTO GIRL: SPIC GIRL IS NOT IN THE LIBRARY");
    EXPECT_EQ(refused("RUN", "WOMAN", "RUN"),
              "MAP RUN ONTO WOMAN: SEQUENCE RUN IS ALREADY IN THE LIBRARY");
    EXPECT_NE(refused("STILL", "WOMAN", "WSTILL").find("IS SM, WITH NO ANGLE TABLE TO MAP"),
              std::string::npos);
    EXPECT_NE(refused("RUN", "WOMAN", "WOMANRUN").find("LONGER THAN 6"), std::string::npos);
    expect_same(before, controls());
}

} // namespace
} // namespace anim::batch

namespace anim::batch {
namespace {

// R-I6, R-S7: a pack that fills while the deck is being filed. The items before stay stored and
// are named; the arrays of the rest are freed; no reference is left raised for what was not
// filed.
TEST(DeckLoaderFull, RI6AFullLibraryStopsTheFilingAndSaysWhatWasStored) {
    emu::test::ScratchDir dir("m44_loader_full_");
    const std::filesystem::path pack = dir / "anim01.2314";
    emu::test::init_volume(pack);
    emu::test::TestInstallation t{anim::test::animation_config()};
    t.machine->disk(0).mount(dev::CkdImage::open(pack));
    emu::DatasetServices services(*t.machine);
    services.mount(0);
    Libraries lib(*t.machine, services, 0);
    // One track (7,040 bytes) for each library, and no secondary extent.
    lib.format(LibrarySpace{
        .library_tracks = 1, .library_secondary = 0, .index_tracks = 1, .index_secondary = 1});
    ArrayArea area(t.machine->supervisor());
    std::vector<std::string> lines{statement("UPIC", "NAME=.SMALL")};
    for (int i = 0; i < 5; ++i) {
        lines.push_back(card({{5, std::to_string(i) + ".0"}, {15, "0.0"}, {25, "1"}}));
    }
    lines.push_back(statement("UPIC", "NAME=.BIG"));
    for (int i = 0; i < 800; ++i) { // 8,000 bytes and more: past the track
        lines.push_back(card({{5, "0." + std::to_string(i % 10)}, {15, "1.0"}, {25, "1"}}));
    }
    lines.push_back("END");
    const AreaUsage before = area.usage();
    try {
        (void)load_deck(*t.machine, area, lib, deck_of(lines));
        FAIL() << "the full library was not reported";
    } catch (const FilingStopped& e) {
        EXPECT_EQ(e.stored(), 1U);
        EXPECT_NE(std::string(e.what()).find("FILING STOPPED"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("1 ITEMS BEFORE IT ARE STORED (UPIC .SMALL)"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(lib.find(IndexId::upic, "", "SMALL").has_value());
    EXPECT_FALSE(lib.find(IndexId::upic, "", "BIG").has_value());
    EXPECT_EQ(area.usage().in_use, before.in_use); // the arrays of the load are freed
}

// Issue 12, "core is the only truth": phase 2 hands phase 3 nothing but the arrays in core (no
// host copy of a library form), and what is filed is what those arrays hold when it is filed:
// the UPIC's bytes and index-specific bytes, the sequence's rows in the in-core table.
static_assert(sizeof(detail::Built) == sizeof(std::vector<CoreArray>),
              "Built holds the item's arrays and nothing else");
TEST_F(DeckLoaderTest, RI6_ItemsAreFiledFromTheirArraysInCore) {
    const Deck deck = deck_of({statement("UPIC", "NAME=.PEG,POINTS=4"),
                               card({{5, "1.0"}, {15, "0.5"}, {25, "1"}}),
                               card({{5, "2.0"}, {15, "-0.5"}, {25, "1"}}),
                               statement("SEQ", "NAME=STILL,CODE=SM,PIC=.PEG"), "END"});
    const LoadReport r = load_deck(*t.machine, area, lib, deck, {.keep_in_core = true});
    const StoredItem& peg = item(r, "UPIC", ".PEG");
    const UpicArray u(area, peg.arrays.at(0).handle);
    EXPECT_EQ(lib.fetch(IndexId::upic, "", "PEG"), u.item_bytes());
    const IndexRow row = *lib.find(IndexId::upic, "", "PEG");
    const auto h = [&](int off) { return get_h(std::span(row.specific).subspan(off, 2)); };
    EXPECT_EQ(h(0), u.rows_used());
    EXPECT_EQ(h(2), u.hinges_used());
    EXPECT_EQ(h(4), u.rows_allowed());
    EXPECT_EQ(h(6), u.hinges_allowed());
    const StoredItem& still = item(r, "SEQ", "STILL");
    ASSERT_TRUE(r.sequence_table.has_value());
    const SequenceTable table(area, *r.sequence_table);
    EXPECT_EQ(table.row_of("STILL"), still.sequence_row);
    const std::vector<Bytes> filed = lib.fetch_sequence("STILL");
    ASSERT_EQ(filed.size(), 1U);
    const Bytes rows = core_bytes(*r.sequence_table, 8 + 20U * still.sequence_row);
    EXPECT_EQ(filed[0], Bytes(rows.end() - 20, rows.end()));
}

// Issue 12, "every step charged": a phase-1 check is charged its documented mix times its count
// (docs/cost-model.md, "The rest of the animation system's work", the deck loader's rows). Two
// decks refused at the same card differ only in SL's TO=: .A, already the item's reference,
// or .B, the second entry of the table of items checked and a new reference. The second costs
// one more entry compared (CLI, 2 C, 2 CH, 3 BC not taken, BXLE: 13,750 ns) and a reference
// added (STC, 2 ST, 2 STH, LH, AH, STH: 15,500 ns); the library is searched for the same names.
TEST_F(DeckLoaderTest, RI6_APhaseOneCheckIsChargedItsDocumentedMix) {
    const auto deck = [](const std::string& to) {
        return deck_of({statement("UPIC", "NAME=.A"), card({{5, "1.0"}, {15, "0.0"}, {25, "1"}}),
                        statement("UPIC", "NAME=.B"), card({{5, "1.0"}, {15, "0.0"}, {25, "1"}}),
                        statement("SEQ", "NAME=S1,CODE=SL,FROM=.A,TO=" + to),
                        statement("SEQ", "NAME=S2,CODE=SSS,SEQ=S2,NC=2"), "END"});
    };
    const auto cpu_of = [&](const Deck& d) {
        const emu::Ticks before = t.machine->supervisor().cpu().total_ns();
        EXPECT_EQ(error_of(d), "card 6 (SEQ S2, SEQ): SEQUENCE S2 CANNOT REFER TO ITSELF");
        return t.machine->supervisor().cpu().total_ns() - before;
    };
    const std::vector<ControlRow> before = controls();
    (void)cpu_of(deck(".A")); // the LOAD segment in core for both
    const emu::Ticks same = cpu_of(deck(".A"));
    const emu::Ticks other = cpu_of(deck(".B"));
    const emu::Model44CostModel& model = t.machine->cost_model();
    using emu::Op;
    const std::array<emu::OpCount, 5> entry{
        {{Op::CLI, 1}, {Op::C, 2}, {Op::CH, 2}, {Op::BC_not_taken, 3}, {Op::BXLE, 1}}};
    const std::array<emu::OpCount, 5> reference{
        {{Op::STC, 1}, {Op::ST, 2}, {Op::STH, 3}, {Op::LH, 1}, {Op::AH, 1}}};
    EXPECT_EQ(model.cost_of(entry), 13'750);
    EXPECT_EQ(model.cost_of(reference), 15'500);
    EXPECT_EQ(other - same, 13'750 + 15'500);
    expect_same(before, controls()); // refused: nothing stored
}

// The deck loader's mixes at the ns docs/cost-model.md gives them.
TEST_F(DeckLoaderTest, RI6_TheLoaderMixesCostWhatTheCostModelSays) {
    emu::Supervisor& s = t.machine->supervisor();
    const auto ns = [&](auto charge) {
        const emu::Ticks before = s.cpu().total_ns();
        charge();
        return s.cpu().total_ns() - before;
    };
    namespace c = loader_charges;
    EXPECT_EQ(ns([&] { c::items_compared(s, 3); }), 3 * 13'750);
    EXPECT_EQ(ns([&] { c::entry_written(s); }), 29'500);
    EXPECT_EQ(ns([&] { c::kinds_compared(s, 2); }), 2 * 4'750);
    EXPECT_EQ(ns([&] { c::reference_listed(s); }), 15'500);
    EXPECT_EQ(ns([&] { c::replace_checked(s); }), 18'000);
    EXPECT_EQ(ns([&] { c::fields_tested(s, 4); }), 4 * 2'750);
    EXPECT_EQ(ns([&] { c::hinges_checked(s, 2); }), 2 * 8'250);
    EXPECT_EQ(ns([&] { c::specific_filled(s, 4); }), 4 * 3'750);
    EXPECT_EQ(ns([&] { c::frames_summed(s, 3); }), 3 * 5'000);
    EXPECT_EQ(ns([&] { c::names_kept(s, 2); }), 2 * 7'500);
    EXPECT_EQ(ns([&] { c::values_stored(s, 5); }), 5 * 8'750);
    EXPECT_EQ(ns([&] { c::items_compared(s, 0); }), 0);
}

} // namespace
} // namespace anim::batch
