// DSCB and VOL1 encode/decode against exact bytes (dasdload's and dasdinit's, read here with
// Hercules 3.13; docs/volumes-2314.md, "Volume layout"), and the name rules.
#include "emulator/dasd/dscb.h"

#include <gtest/gtest.h>

namespace emu::dasd {
namespace {

Bytes hex(std::string_view text) {
    Bytes out;
    for (std::size_t i = 0; i + 1 < text.size(); i += 2) {
        out.push_back(
            static_cast<std::uint8_t>(std::stoi(std::string(text.substr(i, 2)), nullptr, 16)));
    }
    return out;
}

DscbRecord record_of(const Bytes& key, const Bytes& data) {
    DscbRecord record;
    std::copy(key.begin(), key.end(), record.key.begin());
    std::copy(data.begin(), data.end(), record.data.begin());
    return record;
}

// The F4 dasdload wrote for a 5-track VTOC (cyl 0 head 1 rec 1).
constexpr std::string_view dasdload_f4 =
    "f40000000105007800c8000000008001000000c800141c7e922d2d0102161911000000000000000000000000"
    "0000000000000000000000000000000000010000000001000000050000000000000000000000000000000000"
    "0000000000000000";
// The F1 of ANIM.TEXT (PS FB 80 800, one 240-byte block + EOF).
constexpr std::string_view dasdload_f1 =
    "f1c1d5c9d4f0f100017e0159000000010100c8c5d9c3e4d3c5e24040404040000000000000004000900003200050"
    "000000a0800000000000021b0e000001000000000600000006000000000000000000000000000000000000000000"
    "00000000";

TEST(Dscb, Format4DecodesDasdloadBytesAndEncodesThemBack) {
    const DscbRecord record = record_of(Bytes(44, 0x04), hex(dasdload_f4));
    const Format4Dscb f4 = Format4Dscb::decode(record);
    EXPECT_EQ(f4.last_format1, (Cchhr{0, 1, 5}));
    EXPECT_EQ(f4.format0_count, 120);
    EXPECT_EQ(f4.alternate_cylinder, 200);
    EXPECT_EQ(f4.vtoc_indicators, vtoci_dos);
    EXPECT_EQ(f4.device_cylinders, 200);
    EXPECT_EQ(f4.device_heads, 20);
    EXPECT_EQ(f4.track_length, 7294);
    EXPECT_EQ(f4.keyed_overhead, 146);
    EXPECT_EQ(f4.last_keyed_overhead, 45);
    EXPECT_EQ(f4.keyless_difference, 45);
    EXPECT_EQ(f4.device_flags, 1);
    EXPECT_EQ(f4.tolerance, 534);
    EXPECT_EQ(f4.dscbs_per_track, 25);
    EXPECT_EQ(f4.dir_blocks_per_track, 17);
    EXPECT_EQ(f4.vtoc_extent, Extent::of_tracks(1, 0, 1, 5));
    EXPECT_EQ(f4.encode(), record);
    // for_2314 gives the same constants.
    Format4Dscb ours = Format4Dscb::for_2314(f4.vtoc_extent, 0);
    ours.last_format1 = f4.last_format1;
    ours.format0_count = 120;
    ours.vtoc_indicators = vtoci_dos;
    EXPECT_EQ(ours.encode(), record);
}

TEST(Dscb, Format1DecodesDasdloadBytesAndEncodesThemBack) {
    const DscbRecord record = record_of(dsname_key("ANIM.TEXT"), hex(dasdload_f1));
    const Format1Dscb f1 = Format1Dscb::decode(record);
    EXPECT_EQ(f1.dsname, "ANIM.TEXT");
    EXPECT_EQ(f1.volser, "ANIM01");
    EXPECT_EQ(f1.volume_sequence, 1);
    EXPECT_EQ(f1.created, (DasdDate{2026, 345}));
    EXPECT_TRUE(f1.expires.empty());
    EXPECT_EQ(f1.extent_count, 1);
    EXPECT_EQ(f1.system_code, "HERCULES");
    EXPECT_EQ(f1.dsorg, dsorg_ps);
    EXPECT_EQ(recfm_text(f1.recfm), "FB");
    EXPECT_EQ(f1.blksize, 800);
    EXPECT_EQ(f1.lrecl, 80);
    EXPECT_EQ(f1.dsind, 0xA0);
    EXPECT_EQ(f1.secondary_units, scalo_tracks);
    EXPECT_EQ(f1.last_used, (Ttr{0, 2}));
    EXPECT_EQ(f1.track_balance, 6926);
    EXPECT_EQ(f1.extents[0], Extent::of_tracks(1, 0, 6, 1));
    EXPECT_FALSE(f1.extents[1].used());
    EXPECT_EQ(f1.encode(), record);
}

TEST(Dscb, Format1FieldsLandAtTheReferenceOffsets) {
    Format1Dscb f1;
    f1.dsname = "A.B";
    f1.volser = "VOL001";
    f1.created = {1972, 366};
    f1.dsorg = dsorg_po;
    f1.recfm = recfm_v | recfm_blocked;
    f1.blksize = 0x1234;
    f1.lrecl = 0x0102;
    f1.secondary_units = scalo_cylinders;
    f1.secondary_quantity = 0x030405;
    f1.last_used = {0x0607, 0x08};
    f1.track_balance = 0x090A;
    f1.extents[2] = Extent{0x81, 2, 0x0B0C, 0, 0x0D0E, 19};
    f1.next = {0x0102, 3, 4};
    const DscbRecord r = f1.encode();
    auto at = [&](std::size_t offset) { return offset < 44 ? r.key[offset] : r.data[offset - 44]; };
    EXPECT_EQ(at(0), 0xC1); // 'A'
    EXPECT_EQ(at(1), 0x4B); // '.'
    EXPECT_EQ(at(3), 0x40);
    EXPECT_EQ(at(44), 0xF1);
    EXPECT_EQ(at(45), 0xE5); // 'V'
    EXPECT_EQ(at(53), 72);
    EXPECT_EQ(at(54), 0x01);
    EXPECT_EQ(at(55), 0x6E); // day 366
    EXPECT_EQ(at(82), 0x02);
    EXPECT_EQ(at(84), 0x50);
    EXPECT_EQ(at(86), 0x12);
    EXPECT_EQ(at(87), 0x34);
    EXPECT_EQ(at(88), 0x01);
    EXPECT_EQ(at(94), 0xC0);
    EXPECT_EQ(at(95), 0x03);
    EXPECT_EQ(at(97), 0x05);
    EXPECT_EQ(at(98), 0x06);
    EXPECT_EQ(at(100), 0x08);
    EXPECT_EQ(at(101), 0x09);
    EXPECT_EQ(at(125), 0x81);
    EXPECT_EQ(at(126), 2);
    EXPECT_EQ(at(127), 0x0B);
    EXPECT_EQ(at(131), 0x0D);
    EXPECT_EQ(at(134), 19);
    EXPECT_EQ(at(135), 0x01);
    EXPECT_EQ(at(139), 4);
    EXPECT_EQ(Format1Dscb::decode(r).extents[2], f1.extents[2]);
}

TEST(Dscb, Format3And5SplitTheirExtentsBetweenKeyAndData) {
    Format3Dscb f3;
    for (std::size_t i = 0; i < 13; ++i) {
        f3.extents[i] = Extent::of_tracks(1, static_cast<std::uint8_t>(i + 3),
                                          static_cast<std::uint32_t>(100 + 10 * i), 2);
    }
    const DscbRecord r3 = f3.encode();
    EXPECT_EQ(r3.key[0], 0x03);
    EXPECT_EQ(r3.key[3], 0x03);
    EXPECT_EQ(r3.key[4], 0x01);
    EXPECT_EQ(r3.key[5], 3);     // extent 4's sequence number
    EXPECT_EQ(r3.data[0], 0xF3); // offset 44
    EXPECT_EQ(r3.data[2], 7);    // offset 46: the 5th extent's sequence
    EXPECT_EQ(Format3Dscb::decode(r3).extents, f3.extents);
    Format5Dscb f5;
    f5.extents[0] = FreeExtent{20, 199, 0};
    f5.extents[8] = FreeExtent{0x0102, 0x0304, 5};
    f5.next = {0, 1, 3};
    const DscbRecord r5 = f5.encode();
    EXPECT_EQ(r5.key[0], 0x05);
    EXPECT_EQ(r5.key[5], 20);
    EXPECT_EQ(r5.key[7], 199);
    EXPECT_EQ(r5.data[0], 0xF5);
    EXPECT_EQ(r5.data[1], 0x01);
    EXPECT_EQ(r5.data[5], 5);
    EXPECT_EQ(r5.data[95], 3);
    EXPECT_EQ(Format5Dscb::decode(r5).extents, f5.extents);
}

TEST(Dscb, Vol1MatchesDasdinitBytes) {
    // dasdinit t.2314 2314 VOL001: R3 data.
    const Bytes dasdinit =
        hex("e5d6d3f1e5d6d3f0f0f140000000010140404040404040404040404040404040404040404040404040c8"
            "c5d9c3e4d3c5e240404040404040404040404040404040404040404040404040404040404040");
    Vol1Label label = Vol1Label::decode(dasdinit);
    EXPECT_EQ(label.volser, "VOL001");
    EXPECT_EQ(label.vtoc, (Cchhr{0, 1, 1}));
    EXPECT_EQ(label.owner, "    HERCULES");
    EXPECT_EQ(label.encode(), dasdinit);
    EXPECT_THROW(Vol1Label::decode(Bytes(80, 0x40)), std::exception);
}

TEST(Dscb, DatesAreYearAndDayOfYear) {
    EXPECT_FALSE(date_problem({1972, 366}));
    EXPECT_TRUE(date_problem({1973, 366}));
    EXPECT_TRUE(date_problem({1972, 0}));
    EXPECT_FALSE(date_problem({}));
    EXPECT_EQ(date_after({1972, 1}, 0), (DasdDate{1972, 1}));
    EXPECT_EQ(date_after({1972, 365}, 1), (DasdDate{1972, 366})); // 1972 is a leap year
    EXPECT_EQ(date_after({1972, 366}, 1), (DasdDate{1973, 1}));
    EXPECT_EQ(date_after({1972, 1}, 366 + 365), (DasdDate{1974, 1}));
    EXPECT_FALSE(date_problem(date_after({1972, 1}, 10'000)));
}

TEST(DatasetNames, FollowTheOs360Rules) {
    for (const char* good : {"A", "SYS1.MACLIB", "$X.#Y.@Z", "ANIM.FRAME-01", "A1234567.B",
                             "AAAAAAAA.BBBBBBBB.CCCCCCCC.DDDDDDDD.EEEEEEEE"}) {
        EXPECT_FALSE(dataset_name_problem(good)) << good;
    }
    for (const char* bad : {"", "1ABC", "ABCDEFGHI", "A..B", ".A", "A.", "A.B C", "a.b", "A_B",
                            "-A", "A.9", "AAAAAAAA.BBBBBBBB.CCCCCCCC.DDDDDDDD.EEEEEEEE.F"}) {
        EXPECT_TRUE(dataset_name_problem(bad)) << bad;
    }
    EXPECT_FALSE(member_name_problem("HELLO"));
    EXPECT_FALSE(member_name_problem("@X1"));
    EXPECT_TRUE(member_name_problem("A-B"));
    EXPECT_TRUE(member_name_problem("TOOLONGNM"));
    EXPECT_TRUE(member_name_problem(""));
    EXPECT_FALSE(volser_problem("ANIM01"));
    EXPECT_TRUE(volser_problem("ANIM012"));
    EXPECT_TRUE(volser_problem("AN IM"));
}

TEST(Dscb, RecfmTextAndParse) {
    EXPECT_EQ(parse_recfm("FB"), recfm_f | recfm_blocked);
    EXPECT_EQ(parse_recfm("VB"), recfm_v | recfm_blocked);
    EXPECT_EQ(parse_recfm("U"), recfm_u);
    EXPECT_EQ(parse_recfm("FBA"), recfm_f | recfm_blocked | recfm_ansi);
    EXPECT_FALSE(parse_recfm("X"));
    EXPECT_EQ(recfm_text(0x90), "FB");
    EXPECT_EQ(dsorg_text(dsorg_po), "PO");
}

} // namespace
} // namespace emu::dasd
