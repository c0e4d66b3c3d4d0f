// IBM standard tape labels (VOL1, HDR1/EOF1, HDR2/EOF2 in EBCDIC, 80 bytes) field by field,
// and the OS/360 labelled layout read back as a directory, with the bad cases refused.
#include "emulator/core/error.h"
#include "emulator/tape_labels/tape_labels.h"
#include "emulator/text/ebcdic.h"
#include "tests/devices/tape_2400/tape_test_support.h"

#include <gtest/gtest.h>
#include <span>
#include <string>

namespace dev {
namespace {

using emu::append_labelled_file;
using emu::build_dummy_hdr1;
using emu::build_label1;
using emu::build_label2;
using emu::build_vol1;
using emu::check_dsname;
using emu::check_volser;
using emu::dataset_id_of;
using emu::DataSetLabel1;
using emu::DataSetLabel2;
using emu::is_dummy_hdr1;
using emu::LabelRecord;
using emu::parse_label1;
using emu::parse_label2;
using emu::parse_vol1;
using emu::read_directory;
using emu::TapeDirectory;
using emu::Vol1Label;

using test::block;
using test::pattern;
using test::ScratchDir;
using test::tape_mark;
using test::write_file;

std::string text_of(const LabelRecord& record) {
    return emu::ebcdic_to_latin1(record);
}

TEST(TapeLabels, Vol1HasTheOwnerAtByte41AsHetinitWritesIt) {
    const LabelRecord vol1 =
        build_vol1({.volser = "TAPE01", .accessibility = ' ', .owner = "HERCULES"});
    EXPECT_EQ(text_of(vol1),
              "VOL1TAPE01" + std::string(31, ' ') + "HERCULES" + std::string(31, ' '));
    EXPECT_EQ(vol1[0], 0xE5); // EBCDIC 'V'
    EXPECT_EQ(parse_vol1(vol1),
              (Vol1Label{.volser = "TAPE01", .accessibility = ' ', .owner = "HERCULES"}));
}

TEST(TapeLabels, Hdr1FieldsAtTheirOffsets) {
    DataSetLabel1 hdr1;
    hdr1.dataset_id = "ANIM.FRAMES";
    hdr1.volser = "ANIMT1";
    hdr1.dataset_sequence = 2;
    hdr1.created = {.year = 1972, .day = 45};
    hdr1.block_count = 0;
    const LabelRecord record = build_label1(hdr1);
    const std::string text = text_of(record);
    EXPECT_EQ(text.substr(0, 4), "HDR1");
    EXPECT_EQ(text.substr(4, 17), "ANIM.FRAMES      ");
    EXPECT_EQ(text.substr(21, 6), "ANIMT1");
    EXPECT_EQ(text.substr(27, 4), "0001");
    EXPECT_EQ(text.substr(31, 4), "0002");
    EXPECT_EQ(text.substr(35, 6), "000100");
    EXPECT_EQ(text.substr(41, 6), " 72045");
    EXPECT_EQ(text.substr(47, 6), "000000");
    EXPECT_EQ(text.substr(53, 7), "0000000");
    EXPECT_EQ(text.substr(60, 13), "IBM OS/360   ");
    EXPECT_EQ(text.substr(73), std::string(7, ' '));
    EXPECT_EQ(parse_label1(record), hdr1);
    DataSetLabel1 eof1 = hdr1;
    eof1.id = "EOF1";
    eof1.block_count = 123'456;
    eof1.created = {.year = 2026, .day = 346};
    EXPECT_EQ(text_of(build_label1(eof1)).substr(41, 19), "0263460000000123456");
    EXPECT_EQ(parse_label1(build_label1(eof1)), eof1);
}

TEST(TapeLabels, Hdr2FieldsAtTheirOffsets) {
    DataSetLabel2 hdr2;
    hdr2.recfm = 'F';
    hdr2.blksize = 800;
    hdr2.lrecl = 80;
    hdr2.density = '3';
    hdr2.job_step = "ANIMJOB /STEP1";
    hdr2.block_attribute = 'B';
    const LabelRecord record = build_label2(hdr2);
    // hetmap -t's line for the same label (docs/tape-2400.md, "IBM standard labels").
    EXPECT_EQ(text_of(record).substr(0, 39), "HDR2F008000008030ANIMJOB /STEP1       B");
    EXPECT_EQ(parse_label2(record), hdr2);
}

TEST(TapeLabels, DummyHdr1OfIehinitt) {
    const LabelRecord dummy = build_dummy_hdr1();
    EXPECT_EQ(text_of(dummy), "HDR1" + std::string(76, '0'));
    EXPECT_TRUE(is_dummy_hdr1(dummy));
    EXPECT_FALSE(is_dummy_hdr1(build_label1(DataSetLabel1{.dataset_id = "A"})));
}

TEST(TapeLabels, BadFieldsAreRefusedByName) {
    LabelRecord record = build_label1(DataSetLabel1{.dataset_id = "A", .volser = "V"});
    record[54] = emu::ascii_to_ebcdic('X');
    try {
        parse_label1(record);
        ADD_FAILURE();
    } catch (const emu::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("HDR1 block count (bytes 54-59)"),
                  std::string::npos)
            << error.what();
    }
    LabelRecord hdr2 = build_label2(DataSetLabel2{});
    hdr2[4] = emu::ascii_to_ebcdic('X');
    EXPECT_THROW(parse_label2(hdr2), emu::InputError);
    EXPECT_THROW(parse_vol1(std::vector<std::uint8_t>(79, 0x40)), emu::InputError);
    EXPECT_THROW(build_label1(DataSetLabel1{.dataset_id = std::string(18, 'A')}), emu::InputError);
    EXPECT_THROW(build_vol1(Vol1Label{.volser = "TOOLONG"}), emu::InputError);
    EXPECT_THROW(build_label2(DataSetLabel2{.id = "HDR2", .recfm = 'X'}), emu::InputError);
}

TEST(TapeLabels, NamesAndSerials) {
    EXPECT_EQ(check_dsname("ANIM.FRAMES"), "");
    EXPECT_EQ(check_dsname("$SYS.A1#.@B"), "");
    EXPECT_NE(check_dsname("anim.frames"), "");
    EXPECT_NE(check_dsname("ANIM..X"), "");
    EXPECT_NE(check_dsname("1ANIM"), "");
    EXPECT_NE(check_dsname("ABCDEFGHI"), "");
    EXPECT_NE(check_dsname(std::string(45, 'A')), "");
    EXPECT_EQ(check_volser("T1"), "");
    EXPECT_NE(check_volser(""), "");
    EXPECT_NE(check_volser("a"), "");
    EXPECT_EQ(dataset_id_of("SYS1.ANIMATION.FRAMES.LIB"), "MATION.FRAMES.LIB");
}

TEST(TapeLabels, AppendAndReadTheLabelledLayout) {
    ScratchDir dir;
    const auto path = dir / "sl.aws";
    const LabelRecord vol1 = build_vol1({.volser = "ANIMT1", .owner = "M44"});
    const LabelRecord dummy = build_dummy_hdr1();
    write_file(path, AwsTape::encode(std::vector<AwsRecord>{block({vol1.begin(), vol1.end()}),
                                                            block({dummy.begin(), dummy.end()}),
                                                            tape_mark()}));
    AwsTape tape = AwsTape::open(path, AwsTape::Access::read_write);
    TapeDirectory directory = read_directory(tape);
    ASSERT_TRUE(directory.labelled());
    EXPECT_EQ(directory.files.size(), 0u);
    EXPECT_EQ(directory.append_position, 1u); // over the dummy HDR1
    const std::vector<std::vector<std::uint8_t>> first{pattern(800, 1), pattern(400, 2)};
    append_labelled_file(tape, directory, DataSetLabel1{.dataset_id = "A.ONE", .volser = "ANIMT1"},
                         DataSetLabel2{.recfm = 'U', .blksize = 800}, first);
    directory = read_directory(tape);
    ASSERT_EQ(directory.files.size(), 1u);
    const std::vector<std::vector<std::uint8_t>> second{pattern(80, 3)};
    append_labelled_file(
        tape, directory,
        DataSetLabel1{.dataset_id = "A.TWO", .volser = "ANIMT1", .dataset_sequence = 2},
        DataSetLabel2{.recfm = 'F', .blksize = 80, .lrecl = 80}, second);
    directory = read_directory(tape);
    ASSERT_EQ(directory.files.size(), 2u);
    // VOL1 HDR1 HDR2 TM d d TM EOF1 EOF2 TM | HDR1 HDR2 TM d TM EOF1 EOF2 TM TM
    EXPECT_EQ(tape.block_count(), 1 + 9 + 9u);
    EXPECT_TRUE(tape.block(18).tape_mark);
    EXPECT_TRUE(tape.block(17).tape_mark);
    EXPECT_EQ(directory.append_position, 18u);
    EXPECT_EQ(directory.files[0].hdr1->dataset_id, "A.ONE");
    EXPECT_EQ(directory.files[0].blocks, 2u);
    EXPECT_EQ(directory.files[0].bytes, 1200u);
    EXPECT_EQ(directory.files[0].first_block, 4u);
    EXPECT_EQ(directory.files[0].eof1->block_count, 2u);
    EXPECT_EQ(directory.files[0].eof1->id, "EOF1");
    EXPECT_EQ(directory.files[1].hdr2->recfm, 'F');
    EXPECT_EQ(directory.files[1].min_block, 80u);
}

TEST(TapeLabels, Eof1CountThatDisagreesIsReported) {
    ScratchDir dir;
    const auto path = dir / "bad.aws";
    const LabelRecord vol1 = build_vol1({.volser = "V1"});
    const LabelRecord hdr1 = build_label1({.dataset_id = "X", .volser = "V1"});
    const LabelRecord hdr2 = build_label2({});
    const LabelRecord eof1 =
        build_label1({.id = "EOF1", .dataset_id = "X", .volser = "V1", .block_count = 5});
    auto rec = [](const LabelRecord& r) { return block({r.begin(), r.end()}); };
    write_file(path, AwsTape::encode(std::vector<AwsRecord>{
                         rec(vol1), rec(hdr1), rec(hdr2), tape_mark(), block(pattern(10, 1)),
                         tape_mark(), rec(eof1), tape_mark(), tape_mark()}));
    AwsTape tape = AwsTape::open(path, AwsTape::Access::read_only);
    try {
        read_directory(tape);
        ADD_FAILURE();
    } catch (const emu::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("block 7: EOF1 says 5 blocks, data set 1 has 1"),
                  std::string::npos)
            << error.what();
    }
}

TEST(TapeLabels, HeaderWithoutTapeMarkIsReported) {
    ScratchDir dir;
    const auto path = dir / "bad.aws";
    const LabelRecord vol1 = build_vol1({.volser = "V1"});
    const LabelRecord hdr1 = build_label1({.dataset_id = "X", .volser = "V1"});
    write_file(path, AwsTape::encode(std::vector<AwsRecord>{block({vol1.begin(), vol1.end()}),
                                                            block({hdr1.begin(), hdr1.end()}),
                                                            block(pattern(10, 1))}));
    AwsTape tape = AwsTape::open(path, AwsTape::Access::read_only);
    EXPECT_THROW(read_directory(tape), emu::InputError);
}

TEST(TapeLabels, AppendKilledPartWayKeepsTheEarlierFilesReadable) {
    const LabelRecord vol1 = build_vol1({.volser = "V1"});
    auto rec = [](const LabelRecord& r) { return block({r.begin(), r.end()}); };
    auto labels = [&](const std::string& id, std::uint32_t sequence, std::uint32_t blocks) {
        const DataSetLabel1 label1{.id = id + "1",
                                   .dataset_id = "A.F" + std::to_string(sequence),
                                   .volser = "V1",
                                   .dataset_sequence = static_cast<std::uint16_t>(sequence),
                                   .block_count = blocks};
        return std::vector<AwsRecord>{rec(build_label1(label1)),
                                      rec(build_label2({.id = id + "2"}))};
    };
    // VOL1 | HDR1 HDR2 TM d d TM EOF1 EOF2 TM | HDR1 HDR2 TM d TM EOF1 EOF2 TM TM
    std::vector<AwsRecord> whole{rec(vol1)};
    auto add = [&](std::vector<AwsRecord> more) {
        whole.insert(whole.end(), more.begin(), more.end());
    };
    add(labels("HDR", 1, 0));
    add({tape_mark(), block(pattern(100, 1)), block(pattern(50, 2)), tape_mark()});
    add(labels("EOF", 1, 2));
    add({tape_mark()});
    add(labels("HDR", 2, 0));
    add({tape_mark(), block(pattern(30, 3)), tape_mark()});
    add(labels("EOF", 2, 1));
    add({tape_mark(), tape_mark()});
    ASSERT_EQ(whole.size(), 19u);
    ScratchDir dir;
    // Every point a kill during the append of data set 2 can leave (a whole block at a time).
    for (std::size_t length = 11; length <= 17; ++length) {
        const auto path = dir / ("cut" + std::to_string(length) + ".aws");
        write_file(path, AwsTape::encode(std::span(whole).first(length)));
        AwsTape tape = AwsTape::open(path, AwsTape::Access::read_write);
        TapeDirectory directory;
        ASSERT_NO_THROW(directory = read_directory(tape)) << length;
        ASSERT_EQ(directory.files.size(), 1u) << length;
        EXPECT_EQ(directory.files[0].hdr1->dataset_id, "A.F1");
        EXPECT_EQ(directory.files[0].blocks, 2u);
        ASSERT_TRUE(directory.incomplete.has_value()) << length;
        EXPECT_EQ(directory.incomplete->number, 2u);
        EXPECT_EQ(directory.incomplete->hdr1->dataset_id, "A.F2");
        EXPECT_FALSE(directory.incomplete_reason.empty());
        EXPECT_EQ(directory.append_position, 10u) << length; // over its HDR1
        // A new append writes over the incomplete data set.
        append_labelled_file(tape, directory, DataSetLabel1{.dataset_id = "A.NEW", .volser = "V1"},
                             DataSetLabel2{.recfm = 'U', .blksize = 80},
                             std::vector<std::vector<std::uint8_t>>{pattern(80, 4)});
        directory = read_directory(tape);
        ASSERT_EQ(directory.files.size(), 2u) << length;
        EXPECT_EQ(directory.files[1].hdr1->dataset_id, "A.NEW");
        EXPECT_FALSE(directory.incomplete.has_value());
    }
    // Killed before the last tape mark only: data set 2 is complete.
    const auto path = dir / "cut18.aws";
    write_file(path, AwsTape::encode(std::span(whole).first(18)));
    AwsTape tape = AwsTape::open(path, AwsTape::Access::read_only);
    const TapeDirectory directory = read_directory(tape);
    EXPECT_EQ(directory.files.size(), 2u);
    EXPECT_FALSE(directory.incomplete.has_value());
}

TEST(TapeLabels, UnlabelledTapeFiles) {
    ScratchDir dir;
    const auto path = dir / "nl.aws";
    write_file(path, AwsTape::encode(std::vector<AwsRecord>{
                         block(pattern(100, 1)), block(pattern(50, 2)), tape_mark(),
                         block(pattern(7, 3)), tape_mark(), tape_mark()}));
    AwsTape tape = AwsTape::open(path, AwsTape::Access::read_only);
    const TapeDirectory directory = read_directory(tape);
    EXPECT_FALSE(directory.labelled());
    ASSERT_EQ(directory.files.size(), 2u);
    EXPECT_EQ(directory.files[0].blocks, 2u);
    EXPECT_EQ(directory.files[0].min_block, 50u);
    EXPECT_EQ(directory.files[0].max_block, 100u);
    EXPECT_EQ(directory.files[1].first_block, 3u);
    EXPECT_EQ(directory.append_position, 5u);
}

} // namespace
} // namespace dev
