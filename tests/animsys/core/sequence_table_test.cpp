// Tests of the sequence table (docs/layouts.md section 5; thesis l. 2870-3338, R-Q1-R-Q3): every
// code encoded and decoded, golden rows for SPST, SL, CSC and SSRS, each refusal of decode with
// its message, and the in-core table (header, append, growth by copy, find, remove, library
// form).
#include "animsys/core/sequence_table.h"
#include "emulator/supervisor/overlay_supervisor.h"
#include "tests/support/animsys_area.h"
#include "tests/support/test_installation.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

struct Area {
    emu::test::TestInstallation installation{anim::test::animation_config()};
    ArrayArea area{installation.machine->supervisor()};
    emu::CoreStorage& core() { return installation.machine->storage(); }
    std::vector<std::uint8_t> bytes(std::uint32_t address, std::uint32_t length) {
        const auto view = core().view(address, length);
        return {view.begin(), view.end()};
    }
};

using Bytes = std::vector<std::uint8_t>;

template <class Error, class F> std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

Bytes cat(std::initializer_list<Bytes> parts) {
    Bytes all;
    for (const Bytes& p : parts) {
        all.insert(all.end(), p.begin(), p.end());
    }
    return all;
}

// C6 fields, EBCDIC.
Bytes blank6() {
    return Bytes(6, 0x40);
}
Bytes MANRUN() {
    return {0xD4, 0xC1, 0xD5, 0xD9, 0xE4, 0xD5};
}
Bytes HDTURN() {
    return {0xC8, 0xC4, 0xE3, 0xE4, 0xD9, 0xD5};
}
Bytes MRUNHT() {
    return {0xD4, 0xD9, 0xE4, 0xD5, 0xC8, 0xE3};
}

std::vector<SequenceEntry> one_of_each() {
    const SequenceRange frames{.n0 = 1, .nf = 12, .nc = 2};
    return {
        SequenceEntry::sa("FLAME", "FLAMES", -2),
        SequenceEntry::sl("SKYSEQ", {"", "SKY1"}, {"", "SKY2"}, 10),
        SequenceEntry::sm("STILL", {"MAN1", "HEAD"}),
        SequenceEntry::spss("BMWLK", "BMWLKF", "BMAN", 0),
        SequenceEntry::spst("MANRUN", "MAN", "RUN", 2),
        SequenceEntry::spsb("HATTIP", "HATF", "BMAN", "HATT", -1),
        SequenceEntry::sss("RUN3", "MANRUN", frames, 1),
        SequenceEntry::concatenation(SequenceCode::CSN, "TITLES", {"TITLE", "CREDIT"}),
        SequenceEntry::concatenation(SequenceCode::CSC, "MRUNHT", {"MANRUN", "HDTURN", "WAVE"}),
        SequenceEntry::concatenation(SequenceCode::CSV, "CHAOS", {"A1", "B2", "C3", "D4", "E5"}),
        SequenceEntry::ssdp("NOARM", "MANRUN", "ARM", frames),
        SequenceEntry::ssap("HATON", "MANRUN", "HEAD", {"", "HAT"}, frames, 3),
        SequenceEntry::ssrp("NEWARM", "MANRUN", "ARM", {"MANB", "ARM"}, frames, "", 0,
                            ssrp_replace_branch_x | ssrp_take_branch_y),
        SequenceEntry::ssrs("MRUNHT", "MANRUN", "HEAD", "HDTURN", "", {1, 24, 2}, 3),
        SequenceEntry::ssas("TWOHD", "MANRUN", "NECK", "HDTURN", "HEAD", frames, 4),
    };
}

// R-Q3: every sequence type's code, its rows and its slots survive encode and decode.
TEST(SequenceEntry, RQ3EveryCodeEncodesAndDecodes) {
    const std::vector<SequenceEntry> entries = one_of_each();
    ASSERT_EQ(entries.size(), 15U);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const SequenceEntry& e = entries[i];
        SCOPED_TRACE(std::string(sequence_mnemonic(e.code)));
        EXPECT_EQ(static_cast<std::size_t>(e.code), i + 1); // X'01' .. X'0F'
        const Bytes rows = encode(e);
        EXPECT_EQ(rows.size(), 20U * static_cast<std::size_t>(sequence_rows(e.code, e.p)));
        EXPECT_EQ(rows[6], i + 1);
        EXPECT_EQ(decode(rows), e);
        EXPECT_EQ(sequence_code_of(sequence_mnemonic(e.code)), e.code);
    }
    EXPECT_EQ(sequence_rows(SequenceCode::CSN, 2), 1);
    EXPECT_EQ(sequence_rows(SequenceCode::CSV, 5), 2);
    EXPECT_EQ(sequence_rows(SequenceCode::SSAP, 0), 3);
    EXPECT_EQ(sequence_code_of("SSBS"), std::nullopt);
    EXPECT_EQ(decode(encode(entries[0])).p, -2); // IF is signed: X'FE'
    EXPECT_EQ(encode(entries[0])[7], 0xFE);
    EXPECT_EQ(entries[6].frames_at(2), (SequenceRange{1, 12, 2}));
    EXPECT_EQ(entries[11].hinge_at(6), 3);
    EXPECT_EQ(entries[11].pic_at(3), (PicName{"", "HAT"}));
}

// R-Q3 SPST: a SPIC, an angle table and IF in one row (fig 4.3's 19 bytes and P).
TEST(SequenceEntry, RQ3SpstRowIsByteExact) {
    const Bytes rows = encode(SequenceEntry::spst("MANRUN", "MAN", "RUN", 2));
    EXPECT_EQ(rows, cat({MANRUN(),
                         {0x05, 0x02},
                         {0xD4, 0xC1, 0xD5, 0x40, 0x40, 0x40},
                         {0xD9, 0xE4, 0xD5, 0x40, 0x40, 0x40}}));
}

// R-Q3 SL: UPICX to UPICY by j interpolations; two PIC pairs need a continuation row.
TEST(SequenceEntry, RQ3SlRowsAreByteExact) {
    const Bytes rows = encode(SequenceEntry::sl("SKYSEQ", {"", "SKY1"}, {"", "SKY2"}, 10));
    EXPECT_EQ(rows, cat({{0xE2, 0xD2, 0xE8, 0xE2, 0xC5, 0xD8, 0x02, 0x0A},
                         blank6(),
                         {0xE2, 0xD2, 0xE8, 0xF1, 0x40, 0x40},
                         {0xFF, 0x01},
                         blank6(),
                         {0xE2, 0xD2, 0xE8, 0xF2, 0x40, 0x40},
                         blank6()}));
}

// R-Q3 CSC: three names take a second row; two names fit in one.
TEST(SequenceEntry, RQ3CscOfThreeNamesTakesTwoRows) {
    const Bytes rows = encode(
        SequenceEntry::concatenation(SequenceCode::CSC, "MRUNHT", {"MANRUN", "HDTURN", "WAVE"}));
    EXPECT_EQ(rows, cat({MRUNHT(),
                         {0x09, 0x03},
                         MANRUN(),
                         HDTURN(),
                         {0xFF, 0x01},
                         {0xE6, 0xC1, 0xE5, 0xC5, 0x40, 0x40},
                         blank6(),
                         blank6()}));
    EXPECT_EQ(encode(SequenceEntry::concatenation(SequenceCode::CSC, "TWO", {"A", "B"})).size(),
              20U);
}

// R-Q3 SSRS: MANRUN + HDTURN -> MRUNHT (the thesis's MANRUNHEADTURN), FRAMES and HINGE slots.
TEST(SequenceEntry, RQ3SsrsRowsAreByteExact) {
    const Bytes rows =
        encode(SequenceEntry::ssrs("MRUNHT", "MANRUN", "HEAD", "HDTURN", "", {1, 24, 2}, 3));
    EXPECT_EQ(rows, cat({MRUNHT(),
                         {0x0E, 0x00},
                         MANRUN(),
                         {0xC8, 0xC5, 0xC1, 0xC4, 0x40, 0x40},
                         {0xFF, 0x01},
                         HDTURN(),
                         blank6(),
                         {0x00, 0x01, 0x00, 0x18, 0x00, 0x02},
                         {0xFF, 0x02},
                         {0x00, 0x03, 0x00, 0x00, 0x00, 0x00},
                         blank6(),
                         blank6()}));
}

TEST(SequenceEntry, DecodeRefusesBadRowsNamingSequenceRowAndField) {
    const auto decode_error = [](const Bytes& rows) {
        return error_of<emu::InputError>([&] { (void)decode(rows); });
    };
    const Bytes sl = encode(SequenceEntry::sl("SKYSEQ", {"", "SKY1"}, {"", "SKY2"}, 10));
    EXPECT_EQ(decode_error(Bytes(sl.begin(), sl.begin() + 20)),
              "sequence SKYSEQ: row 1, CODE: SL takes 2 row(s), not 1");
    Bytes b = sl;
    b[20] = 0xFE;
    EXPECT_EQ(decode_error(b), "sequence SKYSEQ: row 2, byte 1: not X'FF', the continuation mark");
    b = sl;
    b[21] = 2;
    EXPECT_EQ(decode_error(b), "sequence SKYSEQ: row 2, ORD: 2 where 1 is required");
    b = sl;
    b[6] = 0x10;
    EXPECT_EQ(decode_error(b), "sequence SKYSEQ: row 1, CODE: X'10' is not a sequence code");
    b = sl;
    b[28] = 0x40; // SKY2's B blank: the picture has no name
    std::fill(b.begin() + 28, b.begin() + 34, 0x40);
    EXPECT_EQ(decode_error(b), "sequence SKYSEQ: row 2, S3-S4: a picture needs a name");
    b = sl;
    b[34] = 0xC1; // S5 must be blank
    EXPECT_EQ(decode_error(b), "sequence SKYSEQ: row 2, S5: not blank");
    const Bytes csn =
        encode(SequenceEntry::concatenation(SequenceCode::CSN, "TITLES", {"TITLE", "CREDIT"}));
    b = csn;
    b[7] = 6;
    EXPECT_EQ(decode_error(b), "sequence TITLES: row 1, P: 6: a concatenation has 2 to 5 names");
    b = csn;
    b[7] = 1;
    EXPECT_EQ(decode_error(b), "sequence TITLES: row 1, P: 1: a concatenation has 2 to 5 names");
    b = csn;
    b[7] = 3; // three names: two rows
    EXPECT_EQ(decode_error(b), "sequence TITLES: row 1, CODE: CSN takes 2 row(s), not 1");
    const Bytes sm = encode(SequenceEntry::sm("STILL", {"MAN1", "HEAD"}));
    b = sm;
    b[7] = 1;
    EXPECT_EQ(decode_error(b), "sequence STILL: row 1, P: 1: P is 0 for this code");
    b = sm;
    std::fill(b.begin(), b.begin() + 6, 0x00); // a free row is no entry
    EXPECT_EQ(decode_error(b),
              "sequence X'000000000000': row 1, NAME: X'000000000000' is not a name");
    const Bytes ssap =
        encode(SequenceEntry::ssap("HATON", "MANRUN", "HEAD", {"", "HAT"}, {0, 0, 0}, 3));
    b = ssap;
    b[43] = 1; // HINGE row 1 is the header
    EXPECT_EQ(decode_error(b), "sequence HATON: row 3, S6 HINGE: 1 is not a hinge row (2 or more)");
    b = ssap;
    b[45] = 9;
    EXPECT_EQ(decode_error(b), "sequence HATON: row 3, S6 HINGE: bytes 3-6 are not zero");
    b = ssap;
    b[36] = 0x80; // nf 32768+
    EXPECT_EQ(decode_error(b), "sequence HATON: row 2, S5 nf: a frame number is 0 to 32767");
    EXPECT_EQ(decode_error(Bytes(30, 0x40)),
              "sequence rows: 30 bytes is not a whole number of 20-byte rows");
}

TEST(SequenceEntry, EncodeChecksTheEntryFirst) {
    SequenceEntry e = SequenceEntry::spst("MANRUN", "MAN", "RUN", 200);
    EXPECT_EQ(error_of<emu::InputError>([&] { (void)encode(e); }),
              "sequence MANRUN: row 1, P: 200: an interpolation factor is -128 to 127");
    e = SequenceEntry::spst("MANRUN", "MAN", "", 0);
    EXPECT_EQ(error_of<emu::InputError>([&] { (void)encode(e); }),
              "sequence MANRUN: row 1, S2: blank is not a name");
    EXPECT_EQ(error_of<emu::InputError>(
                  [] { (void)encode(SequenceEntry::sa("MANRUNHEADTURN", "FRAMES", 0)); }),
              "sequence MANRUNHEADTURN: row 1, NAME: NAME MANRUNHEADTURN IS LONGER THAN 6 "
              "CHARACTERS");
    EXPECT_EQ(error_of<ArrayError>([] { (void)SequenceEntry::sa("RUN", "WOMANRUN", 0); }),
              "NAME WOMANRUN IS LONGER THAN 6 CHARACTERS");
    EXPECT_EQ(error_of<emu::InputError>([] {
                  (void)SequenceEntry::concatenation(SequenceCode::CSV, "SIX",
                                                     {"A", "B", "C", "D", "E", "F"});
              }),
              "sequence SIX: row 1, P: 6: a concatenation has 2 to 5 names");
}

// R-Q2: the in-core table holds the entries read; header H NA, H NU, H 20, H 0.
TEST(SequenceTable, RQ2InsertGrowsByCopyFindAndRemove) {
    Area t;
    SequenceTable table = SequenceTable::create(t.area, "SEQTAB", 2);
    const ArrayHandle handle = table.handle();
    EXPECT_EQ(table.insert(SequenceEntry::spst("MANRUN", "MAN", "RUN", 2)), 1);
    EXPECT_EQ(t.bytes(t.area.address(handle), 8), (Bytes{0, 2, 0, 1, 0, 20, 0, 0}));
    const SequenceEntry csc =
        SequenceEntry::concatenation(SequenceCode::CSC, "MRUNHT", {"MANRUN", "HDTURN", "WAVE"});
    EXPECT_EQ(table.insert(csc), 2); // rows 2-3: NA 2 -> 2 + max(1, 4) = 6
    EXPECT_EQ(table.handle(), handle);
    EXPECT_EQ(t.bytes(t.area.address(handle), 8), (Bytes{0, 6, 0, 3, 0, 20, 0, 0}));
    EXPECT_EQ(t.bytes(table.row_address(2), 40), encode(csc));
    EXPECT_EQ(table.find("MRUNHT"), csc);
    EXPECT_EQ(table.find("WAVE"), std::nullopt);
    EXPECT_EQ(table.find("MANRUNHEADTURN"), std::nullopt); // no row can hold it
    EXPECT_EQ(table.entry_count(), 2);
    EXPECT_EQ(
        error_of<ArrayError>([&] { (void)table.insert(SequenceEntry::sa("MANRUN", "FRAMES", 0)); }),
        "sequence table SEQTAB: sequence MANRUN is already in the table");
    table.remove("MANRUN");
    EXPECT_EQ(table.rows_used(), 2);
    EXPECT_EQ(table.row_of("MRUNHT"), 1);
    EXPECT_EQ(t.bytes(table.row_address(1), 40), encode(csc));
    EXPECT_EQ(t.bytes(table.row_address(3), 20), Bytes(20, 0));
    EXPECT_THROW(table.remove("MANRUN"), ArrayError);
}

// What decoding an entry of 1 or 2 rows charges (docs/cost-model.md, "The rest of the
// animation system's work"): 2 IC, CLI, SLL, L, LTR, CH and 4 BC not taken; per continuation
// row 2 CLI and 2 BC not taken; per slot L, LH, ST, STH, CLI and a BC not taken.
emu::Ticks decode_ns(const emu::Model44CostModel& model, std::uint64_t rows) {
    const std::uint64_t slots = 3 * rows - 1;
    const auto t = [&](emu::Op op) { return model.time_of(op); };
    return 2 * t(emu::Op::IC) + t(emu::Op::CLI) + t(emu::Op::SLL) + t(emu::Op::L) +
           t(emu::Op::LTR) + t(emu::Op::CH) + 4 * t(emu::Op::BC_not_taken) +
           (rows - 1) * 2 * (t(emu::Op::CLI) + t(emu::Op::BC_not_taken)) +
           slots * (t(emu::Op::L) + t(emu::Op::LH) + t(emu::Op::ST) + t(emu::Op::STH) +
                    t(emu::Op::CLI) + t(emu::Op::BC_not_taken));
}

// R-Q2: an entry read from the in-core table is decoded by the program, charged by its rows;
// find adds the header check and the name search over the rows used.
TEST(SequenceTable, RQ2FindAndEntriesChargeTheDecodeOfEachEntry) {
    Area t;
    SequenceTable table = SequenceTable::create(t.area, "SEQTAB", 4);
    (void)table.insert(SequenceEntry::spst("MANRUN", "MAN", "RUN", 2));
    const SequenceEntry csc =
        SequenceEntry::concatenation(SequenceCode::CSC, "MRUNHT", {"MANRUN", "HDTURN", "WAVE"});
    (void)table.insert(csc); // rows 2-3
    emu::Supervisor& sup = t.installation.machine->supervisor();
    const emu::Model44CostModel& model = t.installation.machine->cost_model();
    EXPECT_EQ(decode_ns(model, 1), 36'250);
    EXPECT_EQ(decode_ns(model, 2), 72'500);
    const emu::Ticks call =
        model.cost_of(emu::call_linkage_profile()) + model.cost_of(emu::segment_entry_profile());
    const auto t_of = [&](emu::Op op) { return model.time_of(op); };
    const emu::Ticks header =
        4 * t_of(emu::Op::LH) + 2 * t_of(emu::Op::CH) + 2 * t_of(emu::Op::BC_not_taken);
    const emu::Ticks search = 3 * (t_of(emu::Op::C) + t_of(emu::Op::CH) +
                                   2 * t_of(emu::Op::BC_not_taken) + t_of(emu::Op::BXLE));
    emu::Ticks before = sup.cpu().total_ns();
    EXPECT_EQ(table.find("MRUNHT"), csc);
    EXPECT_EQ(sup.cpu().total_ns() - before, call + header + search + decode_ns(model, 2));
    before = sup.cpu().total_ns();
    EXPECT_EQ(table.entries().size(), 2U);
    EXPECT_EQ(sup.cpu().total_ns() - before, call + decode_ns(model, 1) + decode_ns(model, 2));
}

TEST(SequenceTable, LibraryFormRoundTripsAndLoadChecksEveryRow) {
    Area t;
    SequenceTable table = SequenceTable::create(t.area, "SEQTAB", 20);
    for (const SequenceEntry& e : one_of_each()) {
        if (e.name != "MRUNHT" || e.code == SequenceCode::CSC) {
            (void)table.insert(e);
        }
    }
    const Bytes item = table.item_bytes();
    EXPECT_EQ(item.size(), 8U + 20U * table.rows_used());
    SequenceTable copy = SequenceTable::load(t.area, "SEQCPY", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(copy.entries(), table.entries());
    const auto load_error = [&](const Bytes& bytes) {
        return error_of<emu::InputError>([&] { (void)SequenceTable::load(t.area, "BAD", bytes); });
    };
    Bytes b = item;
    b[5] = 16;
    EXPECT_EQ(load_error(b), "sequence table BAD: header, row width: 16 where 20 is required");
    const int sm_row = table.row_of("STILL");
    b = item;
    b[8 + 20 * static_cast<std::size_t>(sm_row - 1)] = 0xFF;
    EXPECT_EQ(load_error(b), "sequence table BAD: sequence X'FFE3C9D3D340': row " +
                                 std::to_string(sm_row) +
                                 ", NAME: a continuation row where a primary row belongs");
    b = item;
    b[3] = static_cast<std::uint8_t>(b[3] - 1); // cuts SSAS's third row off
    b.resize(b.size() - 20);
    EXPECT_NE(load_error(b).find("CODE: SSAS takes 3 row(s), not 2"), std::string::npos);
    b = item;
    std::copy_n(item.begin() + 8, 6, b.begin() + 8 + 20); // row 2 renamed FLAME, row 1's name
    EXPECT_EQ(load_error(b),
              "sequence table BAD: sequence FLAME: row 2, NAME: the name is in the table twice");
}

} // namespace
} // namespace anim

namespace anim {
namespace {

Bytes joined(const std::vector<Bytes>& rows) {
    Bytes all;
    for (const Bytes& r : rows) {
        all.insert(all.end(), r.begin(), r.end());
    }
    return all;
}

// Issue 12, core the only truth: a mapped or converted entry is made in a sequence table in core
// and its rows are taken from there (rows_made_in_core): the same bytes as encode, the scratch
// table freed again (the array area as it was), every entry of its 1-3 rows.
TEST(SequenceTable, RQ4RQ6EntriesToFileAreMadeInCore) {
    Area t;
    ASSERT_EQ(t.area.blocks().size(), 1U); // the area is one free block
    for (const SequenceEntry& e : one_of_each()) {
        const std::vector<Bytes> rows = rows_made_in_core(t.area, e);
        EXPECT_EQ(joined(rows), encode(e)) << e.name;
    }
    ASSERT_EQ(t.area.blocks().size(), 1U);
    EXPECT_EQ(t.area.blocks().front().kind, ArrayKind::free);
}

// entry_rows finds the entry among others and takes exactly its rows; a name the table does not
// hold is refused naming the table and the sequence.
TEST(SequenceTable, RQ3EntryRowsAreTheEntrysRowsInCore) {
    Area t;
    SequenceTable table = SequenceTable::create(t.area, "SEQTAB", 4);
    int expected_row = 0;
    int next_row = 1;
    for (const SequenceEntry& e : one_of_each()) {
        if (table.row_of(e.name) != 0) {
            continue; // the SSRS MRUNHT after the CSC one
        }
        table.insert(e);
        expected_row = e.name == "MRUNHT" ? next_row : expected_row;
        next_row += static_cast<int>(encode(e).size() / sequence_row_bytes);
    }
    int row = 0;
    const std::vector<Bytes> csc = table.entry_rows("MRUNHT", &row);
    EXPECT_EQ(row, expected_row);
    EXPECT_EQ(csc.size(), 2U); // three names: the primary row and one continuation
    EXPECT_EQ(joined(csc), encode(SequenceEntry::concatenation(SequenceCode::CSC, "MRUNHT",
                                                               {"MANRUN", "HDTURN", "WAVE"})));
    EXPECT_EQ(error_of<ArrayError>([&] { (void)table.entry_rows("NONE"); }),
              "sequence table SEQTAB: sequence NONE is not in the table");
}

} // namespace
} // namespace anim
