// IBM standard tape labels (OS/360 "SL" tapes) and unlabelled ("NL") tapes on a 2400-series reel:
// the 80-byte EBCDIC VOL1, HDR1/EOF1/EOV1 and HDR2/EOF2/EOV2 label records, field by field as
// IBM OS Tape Labels (GC28-6680) lays them out and Hercules' sllib.h and hetmap decode them
// (docs/tape-2400.md, "IBM standard labels", verified against hetinit, hetmap and tapemap), and the
// layout of a labelled volume: VOL1 HDR1 HDR2 TM data TM EOF1 EOF2 TM, further files each
// starting after the first tape mark of the pair, and TM TM at the end of the volume.
#pragma once

#include "devices/tape_2400/aws_tape.h"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace emu {

inline constexpr std::size_t label_bytes = 80;
using LabelRecord = std::array<std::uint8_t, label_bytes>;

// A label date "cyyddd": c blank for 19xx, '0' for 20xx; year 0 means no date ("000000" as
// IEHINITT's dummy HDR1 has it; a blank-century " 00000" also reads as none).
struct TapeDate {
    int year = 0; // 1900-2099, or 0 for none
    int day = 0;  // 1-366
    bool operator==(const TapeDate&) const = default;
};

struct Vol1Label {
    std::string volser{};     // 1-6 characters, blank-padded on tape
    char accessibility = ' '; // byte 10
    std::string owner{};      // bytes 41-50 (10 characters)
    bool operator==(const Vol1Label&) const = default;
};

// HDR1, EOF1 or EOV1.
struct DataSetLabel1 {
    std::string id = "HDR1";  // HDR1, EOF1 or EOV1
    std::string dataset_id{}; // bytes 4-20: the last 17 characters of the data set name
    std::string volser{};     // bytes 21-26
    std::uint16_t volume_sequence = 1;
    std::uint16_t dataset_sequence = 1;
    std::uint16_t generation = 1; // 4 digits; 0001 when not a generation data group member
    std::uint8_t version = 0;     // 2 digits
    TapeDate created{};
    TapeDate expires{};
    char security = '0';
    std::uint32_t block_count = 0;          // 6 digits: 0 in HDR1, the data blocks in EOF1/EOV1
    std::string system_code = "IBM OS/360"; // bytes 60-72 (13 characters)
    bool operator==(const DataSetLabel1&) const = default;
};

// HDR2, EOF2 or EOV2.
struct DataSetLabel2 {
    std::string id = "HDR2";
    char recfm = 'U';            // F, V or U
    std::uint32_t blksize = 0;   // 5 digits
    std::uint32_t lrecl = 0;     // 5 digits
    char density = '3';          // 2 = 800 bpi, 3 = 1600 bpi
    char dataset_position = '0'; // 0 = no volume switch has occurred
    std::string job_step{};      // bytes 17-33, "JOBNAME/STEPNAME" (17 characters)
    char control = ' ';          // A, M or blank
    char block_attribute = ' ';  // B, S, R or blank
    bool operator==(const DataSetLabel2&) const = default;
};

// The four-character label identifier of an 80-byte block ("VOL1", "HDR1", ...), or nothing
// when the block is no label.
std::optional<std::string> label_id(std::span<const std::uint8_t> block);
// True for IEHINITT's (and hetinit's) dummy HDR1: "HDR1" followed by 76 EBCDIC zeros.
bool is_dummy_hdr1(std::span<const std::uint8_t> block);

LabelRecord build_vol1(const Vol1Label& label);
LabelRecord build_label1(const DataSetLabel1& label);
LabelRecord build_label2(const DataSetLabel2& label);
LabelRecord build_dummy_hdr1();
// Parse 80-byte label blocks; throw emu::InputError naming the label and field that is wrong.
Vol1Label parse_vol1(std::span<const std::uint8_t> block);
DataSetLabel1 parse_label1(std::span<const std::uint8_t> block);
DataSetLabel2 parse_label2(std::span<const std::uint8_t> block);

// Checks an OS/360 data set name (1-44 characters, qualifiers of 1-8 letters, digits or
// national characters $ # @, each starting with a letter or national character) and a volume
// serial (1-6 letters, digits, national characters); the message says what is wrong, empty
// when good.
std::string check_dsname(std::string_view dsname);
std::string check_volser(std::string_view volser);
// The HDR1 data set identifier: the last 17 characters of the name.
std::string dataset_id_of(std::string_view dsname);

// One file on a tape: a labelled data set (with its labels) or an unlabelled physical file.
struct TapeFile {
    std::size_t number = 0; // from 1
    std::optional<DataSetLabel1> hdr1, eof1;
    std::optional<DataSetLabel2> hdr2, eof2;
    std::size_t first_block = 0; // position of its first data block
    std::size_t blocks = 0;      // data blocks
    std::uint64_t bytes = 0;
    std::uint32_t min_block = 0, max_block = 0;
};

struct TapeDirectory {
    std::optional<Vol1Label> vol1; // set on a labelled tape
    std::vector<TapeFile> files;
    // Where a new labelled file begins: the second tape mark of the final pair, the dummy
    // HDR1 of a newly initialised tape, or the end of data.
    std::size_t append_position = 0;
    // A last labelled data set that the tape ends inside (an append killed part way), with what
    // was read of it, and what is missing; the files before it are complete and readable. The
    // next append starts at its HDR1 (append_position) and so writes over it.
    std::optional<TapeFile> incomplete;
    std::string incomplete_reason;
    bool labelled() const { return vol1.has_value(); }
};

// Reads the structure of the tape (the position is left at the load point). Throws
// emu::InputError naming the block that breaks the labelled layout (a HDR1 not followed by a
// tape mark, an EOF1 whose block count disagrees with the blocks, ...). A last data set that
// the end of the tape cuts short is not an error: it is reported in `incomplete`.
TapeDirectory read_directory(dev::AwsTape& tape);

// Appends a labelled data set at directory.append_position: HDR1 HDR2 TM blocks TM EOF1 EOF2 TM
// TM. The HDR1/HDR2 given are written as they are (with id HDR1/HDR2); EOF1/EOF2 repeat them
// with the block count. The blocks are durable when this returns (the final tape mark syncs).
void append_labelled_file(dev::AwsTape& tape, const TapeDirectory& directory,
                          const DataSetLabel1& hdr1, const DataSetLabel2& hdr2,
                          std::span<const std::vector<std::uint8_t>> blocks);

} // namespace emu
