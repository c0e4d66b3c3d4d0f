// IBM standard tape labels (IBM OS Tape Labels GC28-6680; Hercules sllib.h) and the labelled and
// unlabelled layouts of a 2400-series volume; see tape_labels.h.
#include "emulator/tape_labels/tape_labels.h"

#include "emulator/core/error.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <cctype>

namespace emu {

namespace {

constexpr std::uint8_t ebcdic_blank = 0x40;

bool national_or_alpha(char c) {
    return (c >= 'A' && c <= 'Z') || c == '$' || c == '#' || c == '@';
}

bool name_character(char c) {
    return national_or_alpha(c) || (c >= '0' && c <= '9');
}

// Writes text, blank-padded, into width bytes at offset; throws when it does not fit.
void put_text(LabelRecord& record, std::string_view label, std::string_view field,
              std::size_t offset, std::size_t width, std::string_view text) {
    if (text.size() > width) {
        throw InputError(std::string(label) + " " + std::string(field) + " '" + std::string(text) +
                         "' is longer than " + std::to_string(width) + " characters");
    }
    for (std::size_t i = 0; i < width; ++i) {
        record[offset + i] = i < text.size() ? emu::ascii_to_ebcdic(text[i]) : ebcdic_blank;
    }
}

void put_number(LabelRecord& record, std::string_view label, std::string_view field,
                std::size_t offset, std::size_t width, std::uint64_t value) {
    std::string digits = std::to_string(value);
    if (digits.size() > width) {
        throw InputError(std::string(label) + " " + std::string(field) + " " + digits +
                         " does not fit in " + std::to_string(width) + " digits");
    }
    digits.insert(0, width - digits.size(), '0');
    put_text(record, label, field, offset, width, digits);
}

std::string get_raw(std::span<const std::uint8_t> block, std::size_t offset, std::size_t width) {
    std::string text;
    for (std::size_t i = 0; i < width; ++i) {
        text += emu::ebcdic_to_ascii(block[offset + i]);
    }
    return text;
}

std::string get_text(std::span<const std::uint8_t> block, std::size_t offset, std::size_t width) {
    std::string text = get_raw(block, offset, width);
    while (!text.empty() && text.back() == ' ') {
        text.pop_back();
    }
    return text;
}

std::uint64_t get_number(std::span<const std::uint8_t> block, std::string_view label,
                         std::string_view field, std::size_t offset, std::size_t width) {
    const std::string text = get_raw(block, offset, width);
    std::uint64_t value = 0;
    for (const char c : text) {
        if (c < '0' || c > '9') {
            throw InputError(std::string(label) + " " + std::string(field) + " (bytes " +
                             std::to_string(offset) + "-" + std::to_string(offset + width - 1) +
                             ") is '" + text + "', not a number");
        }
        value = value * 10 + static_cast<std::uint64_t>(c - '0');
    }
    return value;
}

void put_date(LabelRecord& record, std::string_view label, std::string_view field,
              std::size_t offset, const TapeDate& date) {
    if (date.year == 0) {
        put_text(record, label, field, offset, 6, "000000");
        return;
    }
    if (date.year < 1900 || date.year > 2099 || date.day < 1 || date.day > 366) {
        throw InputError(std::string(label) + " " + std::string(field) + " " +
                         std::to_string(date.year) + "." + std::to_string(date.day) +
                         " is no label date (1900-2099, day 1-366)");
    }
    put_text(record, label, field, offset, 1, date.year < 2000 ? " " : "0");
    put_number(record, label, field, offset + 1, 2, static_cast<std::uint64_t>(date.year % 100));
    put_number(record, label, field, offset + 3, 3, static_cast<std::uint64_t>(date.day));
}

TapeDate get_date(std::span<const std::uint8_t> block, std::string_view label,
                  std::string_view field, std::size_t offset) {
    const char century = emu::ebcdic_to_ascii(block[offset]);
    if (century != ' ' && century != '0' && century != '1') {
        throw InputError(std::string(label) + " " + std::string(field) + " '" +
                         get_raw(block, offset, 6) + "' has no century digit");
    }
    const auto yy = static_cast<int>(get_number(block, label, field, offset + 1, 2));
    const auto ddd = static_cast<int>(get_number(block, label, field, offset + 3, 3));
    if (ddd == 0) {
        return TapeDate{};
    }
    if (ddd > 366) {
        throw InputError(std::string(label) + " " + std::string(field) + " '" +
                         get_raw(block, offset, 6) + "' has day " + std::to_string(ddd));
    }
    const int base = century == ' ' ? 1900 : (century == '0' ? 2000 : 2100);
    return TapeDate{.year = base + yy, .day = ddd};
}

LabelRecord blank_record() {
    LabelRecord record{};
    record.fill(ebcdic_blank);
    return record;
}

void expect_label(std::span<const std::uint8_t> block, std::string_view what,
                  std::initializer_list<std::string_view> ids) {
    const auto id = label_id(block);
    if (!id || std::find(ids.begin(), ids.end(), *id) == ids.end()) {
        throw InputError("not a " + std::string(what) + " label (" + std::to_string(block.size()) +
                         " bytes" + (id ? ", '" + *id + "'" : std::string{}) + ")");
    }
}

void check_id(std::string_view id, std::initializer_list<std::string_view> ids) {
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
        throw InputError("label identifier '" + std::string(id) + "' is not allowed here");
    }
}

} // namespace

std::optional<std::string> label_id(std::span<const std::uint8_t> block) {
    if (block.size() != label_bytes) {
        return std::nullopt;
    }
    std::string id = get_raw(block, 0, 4);
    const bool letters =
        std::all_of(id.begin(), id.begin() + 3, [](char c) { return c >= 'A' && c <= 'Z'; });
    if (!letters || id[3] < '0' || id[3] > '9') {
        return std::nullopt;
    }
    return id;
}

bool is_dummy_hdr1(std::span<const std::uint8_t> block) {
    if (label_id(block) != std::optional<std::string>("HDR1")) {
        return false;
    }
    return std::all_of(block.begin() + 4, block.end(),
                       [](std::uint8_t b) { return b == emu::ascii_to_ebcdic('0'); });
}

std::string check_volser(std::string_view volser) {
    if (volser.empty() || volser.size() > 6) {
        return "a volume serial has 1 to 6 characters ('" + std::string(volser) + "')";
    }
    if (!std::all_of(volser.begin(), volser.end(), name_character)) {
        return "volume serial '" + std::string(volser) + "' may hold only A-Z, 0-9, $, # and @";
    }
    return {};
}

std::string check_dsname(std::string_view dsname) {
    if (dsname.empty() || dsname.size() > 44) {
        return "a data set name has 1 to 44 characters ('" + std::string(dsname) + "')";
    }
    std::size_t start = 0;
    while (start <= dsname.size()) {
        const std::size_t dot = std::min(dsname.find('.', start), dsname.size());
        const std::string_view qualifier = dsname.substr(start, dot - start);
        if (qualifier.empty() || qualifier.size() > 8 || !national_or_alpha(qualifier[0]) ||
            !std::all_of(qualifier.begin(), qualifier.end(), name_character)) {
            return "data set name '" + std::string(dsname) + "': qualifier '" +
                   std::string(qualifier) +
                   "' must be 1 to 8 of A-Z 0-9 $ # @, starting with a letter or $ # @";
        }
        start = dot + 1;
    }
    return {};
}

std::string dataset_id_of(std::string_view dsname) {
    return std::string(dsname.size() > 17 ? dsname.substr(dsname.size() - 17) : dsname);
}

LabelRecord build_vol1(const Vol1Label& label) {
    if (const std::string problem = check_volser(label.volser); !problem.empty()) {
        throw InputError("VOL1: " + problem);
    }
    LabelRecord record = blank_record();
    put_text(record, "VOL1", "label identifier", 0, 4, "VOL1");
    put_text(record, "VOL1", "volume serial", 4, 6, label.volser);
    put_text(record, "VOL1", "accessibility", 10, 1, std::string(1, label.accessibility));
    put_text(record, "VOL1", "owner", 41, 10, label.owner);
    return record;
}

LabelRecord build_dummy_hdr1() {
    LabelRecord record{};
    record.fill(emu::ascii_to_ebcdic('0'));
    put_text(record, "HDR1", "label identifier", 0, 4, "HDR1");
    return record;
}

LabelRecord build_label1(const DataSetLabel1& label) {
    check_id(label.id, {"HDR1", "EOF1", "EOV1"});
    const std::string_view id = label.id;
    LabelRecord record = blank_record();
    put_text(record, id, "label identifier", 0, 4, label.id);
    put_text(record, id, "data set identifier", 4, 17, label.dataset_id);
    put_text(record, id, "volume serial", 21, 6, label.volser);
    put_number(record, id, "volume sequence number", 27, 4, label.volume_sequence);
    put_number(record, id, "data set sequence number", 31, 4, label.dataset_sequence);
    put_number(record, id, "generation number", 35, 4, label.generation);
    put_number(record, id, "version number", 39, 2, label.version);
    put_date(record, id, "creation date", 41, label.created);
    put_date(record, id, "expiration date", 47, label.expires);
    put_text(record, id, "security", 53, 1, std::string(1, label.security));
    put_number(record, id, "block count", 54, 6, label.block_count);
    put_text(record, id, "system code", 60, 13, label.system_code);
    return record;
}

LabelRecord build_label2(const DataSetLabel2& label) {
    check_id(label.id, {"HDR2", "EOF2", "EOV2"});
    const std::string_view id = label.id;
    if (label.recfm != 'F' && label.recfm != 'V' && label.recfm != 'U') {
        throw InputError(std::string(id) + " record format '" + std::string(1, label.recfm) +
                         "' is not F, V or U");
    }
    LabelRecord record = blank_record();
    put_text(record, id, "label identifier", 0, 4, label.id);
    put_text(record, id, "record format", 4, 1, std::string(1, label.recfm));
    put_number(record, id, "block length", 5, 5, label.blksize);
    put_number(record, id, "record length", 10, 5, label.lrecl);
    put_text(record, id, "density", 15, 1, std::string(1, label.density));
    put_text(record, id, "data set position", 16, 1, std::string(1, label.dataset_position));
    put_text(record, id, "job/step identification", 17, 17, label.job_step);
    put_text(record, id, "control character", 36, 1, std::string(1, label.control));
    put_text(record, id, "block attribute", 38, 1, std::string(1, label.block_attribute));
    return record;
}

Vol1Label parse_vol1(std::span<const std::uint8_t> block) {
    expect_label(block, "VOL1", {"VOL1"});
    return Vol1Label{.volser = get_text(block, 4, 6),
                     .accessibility = emu::ebcdic_to_ascii(block[10]),
                     .owner = get_text(block, 41, 10)};
}

DataSetLabel1 parse_label1(std::span<const std::uint8_t> block) {
    expect_label(block, "HDR1/EOF1/EOV1", {"HDR1", "EOF1", "EOV1"});
    const std::string id = get_raw(block, 0, 4);
    DataSetLabel1 label;
    label.id = id;
    label.dataset_id = get_text(block, 4, 17);
    label.volser = get_text(block, 21, 6);
    label.volume_sequence =
        static_cast<std::uint16_t>(get_number(block, id, "volume sequence number", 27, 4));
    label.dataset_sequence =
        static_cast<std::uint16_t>(get_number(block, id, "data set sequence number", 31, 4));
    const std::string generation = get_raw(block, 35, 4);
    label.generation =
        generation == "    "
            ? 0
            : static_cast<std::uint16_t>(get_number(block, id, "generation number", 35, 4));
    label.version = get_raw(block, 39, 2) == "  "
                        ? 0
                        : static_cast<std::uint8_t>(get_number(block, id, "version number", 39, 2));
    label.created = get_date(block, id, "creation date", 41);
    label.expires = get_date(block, id, "expiration date", 47);
    label.security = emu::ebcdic_to_ascii(block[53]);
    label.block_count = static_cast<std::uint32_t>(get_number(block, id, "block count", 54, 6));
    label.system_code = get_text(block, 60, 13);
    return label;
}

DataSetLabel2 parse_label2(std::span<const std::uint8_t> block) {
    expect_label(block, "HDR2/EOF2/EOV2", {"HDR2", "EOF2", "EOV2"});
    const std::string id = get_raw(block, 0, 4);
    DataSetLabel2 label;
    label.id = id;
    label.recfm = emu::ebcdic_to_ascii(block[4]);
    if (label.recfm != 'F' && label.recfm != 'V' && label.recfm != 'U') {
        throw InputError(id + " record format (byte 4) '" + std::string(1, label.recfm) +
                         "' is not F, V or U");
    }
    label.blksize = static_cast<std::uint32_t>(get_number(block, id, "block length", 5, 5));
    label.lrecl = static_cast<std::uint32_t>(get_number(block, id, "record length", 10, 5));
    label.density = emu::ebcdic_to_ascii(block[15]);
    label.dataset_position = emu::ebcdic_to_ascii(block[16]);
    label.job_step = get_text(block, 17, 17);
    label.control = emu::ebcdic_to_ascii(block[36]);
    label.block_attribute = emu::ebcdic_to_ascii(block[38]);
    return label;
}

namespace {

// Reads the tape block by block for read_directory, naming blocks from 1 in errors.
class DirectoryReader {
public:
    explicit DirectoryReader(dev::AwsTape& tape) : m_tape(tape) { m_tape.rewind(); }

    std::size_t position() const { return m_tape.position(); }
    bool at_end() const { return m_tape.at_end_of_data(); }
    bool at_tape_mark() const { return !at_end() && m_tape.block(position()).tape_mark; }
    // The block at the position, read without moving.
    const std::vector<std::uint8_t>& peek() {
        const std::size_t at = position();
        m_tape.read_forward(m_data);
        m_tape.seek(at);
        return m_data;
    }
    std::optional<std::string> peek_label() {
        if (at_end() || at_tape_mark()) {
            return std::nullopt;
        }
        return label_id(peek());
    }
    void skip() { m_tape.seek(position() + 1); }
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError("tape '" + m_tape.path().string() + "', block " +
                         std::to_string(position() + 1) + ": " + what);
    }
    void expect_tape_mark(const std::string& after) {
        if (!at_tape_mark()) {
            fail("expected a tape mark after " + after);
        }
        skip();
    }
    template <class Parse> auto parse(Parse parse_label) {
        try {
            return parse_label(peek());
        } catch (const InputError& error) {
            fail(error.what());
        }
    }

private:
    dev::AwsTape& m_tape;
    std::vector<std::uint8_t> m_data;
};

// Counts data blocks up to the next tape mark (not passing it).
void count_data(dev::AwsTape& tape, TapeFile& file) {
    file.first_block = tape.position();
    while (!tape.at_end_of_data() && !tape.block(tape.position()).tape_mark) {
        const std::uint32_t length = tape.block(tape.position()).length;
        file.min_block = file.blocks == 0 ? length : std::min(file.min_block, length);
        file.max_block = std::max(file.max_block, length);
        ++file.blocks;
        file.bytes += length;
        tape.seek(tape.position() + 1);
    }
}

bool is_label(const std::optional<std::string>& id, std::initializer_list<std::string_view> ids) {
    return id && std::any_of(ids.begin(), ids.end(),
                             [&](std::string_view prefix) { return id->rfind(prefix, 0) == 0; });
}

void read_unlabelled(dev::AwsTape& tape, TapeDirectory& directory) {
    while (!tape.at_end_of_data()) {
        TapeFile file;
        file.number = directory.files.size() + 1;
        count_data(tape, file);
        if (tape.at_end_of_data()) {
            if (file.blocks > 0) {
                directory.files.push_back(file);
            }
            break;
        }
        if (file.blocks == 0 && !directory.files.empty()) {
            directory.append_position = tape.position(); // the second tape mark of the pair
            tape.rewind();
            return;
        }
        directory.files.push_back(file);
        tape.seek(tape.position() + 1);
    }
    directory.append_position = tape.position();
    tape.rewind();
}

// One data set's labels and data after its HDR1; the reason when the tape ends inside it.
std::optional<std::string> read_labelled_file(DirectoryReader& reader, dev::AwsTape& tape,
                                              TapeFile& file) {
    file.hdr1 = reader.parse(parse_label1);
    reader.skip();
    if (reader.peek_label() == std::optional<std::string>("HDR2")) {
        file.hdr2 = reader.parse(parse_label2);
        reader.skip();
    }
    while (is_label(reader.peek_label(), {"HDR", "UHL"})) {
        reader.skip();
    }
    if (reader.at_end()) {
        return "the tape ends after its header labels";
    }
    reader.expect_tape_mark("the header labels of data set " + std::to_string(file.number));
    count_data(tape, file);
    if (reader.at_end()) {
        return "the tape ends in its data, before the tape mark after it";
    }
    reader.skip();
    if (reader.at_end()) {
        return "the tape ends before its trailer labels";
    }
    const auto trailer = reader.peek_label();
    if (trailer != std::optional<std::string>("EOF1") &&
        trailer != std::optional<std::string>("EOV1")) {
        reader.fail("expected the EOF1 (or EOV1) label of data set " + std::to_string(file.number));
    }
    file.eof1 = reader.parse(parse_label1);
    if (file.eof1->block_count != file.blocks % 1'000'000) {
        reader.fail(file.eof1->id + " says " + std::to_string(file.eof1->block_count) +
                    " blocks, data set " + std::to_string(file.number) + " has " +
                    std::to_string(file.blocks));
    }
    reader.skip();
    if (is_label(reader.peek_label(), {"EOF2", "EOV2"})) {
        file.eof2 = reader.parse(parse_label2);
        reader.skip();
    }
    while (is_label(reader.peek_label(), {"EOF", "EOV", "UTL"})) {
        reader.skip();
    }
    if (reader.at_end()) {
        return "the tape ends after its trailer labels, before their tape mark";
    }
    reader.expect_tape_mark("the trailer labels of data set " + std::to_string(file.number));
    return std::nullopt;
}

} // namespace

TapeDirectory read_directory(dev::AwsTape& tape) {
    TapeDirectory directory;
    DirectoryReader reader(tape);
    if (reader.peek_label() != std::optional<std::string>("VOL1")) {
        read_unlabelled(tape, directory);
        return directory;
    }
    directory.vol1 = reader.parse(parse_vol1);
    reader.skip();
    while (is_label(reader.peek_label(), {"VOL", "UVL"})) {
        reader.skip();
    }
    while (true) {
        if (reader.at_end() || reader.at_tape_mark()) {
            directory.append_position = reader.position();
            break;
        }
        if (is_dummy_hdr1(reader.peek())) {
            directory.append_position = reader.position();
            break;
        }
        if (reader.peek_label() != std::optional<std::string>("HDR1")) {
            reader.fail("expected a HDR1 label (or the end of the volume)");
        }
        TapeFile file;
        file.number = directory.files.size() + 1;
        const std::size_t start = reader.position();
        if (const auto reason = read_labelled_file(reader, tape, file)) {
            // The tape ends inside this data set (an append killed part way): keep the files
            // before it, report this one, and append over it.
            directory.incomplete = file;
            directory.incomplete_reason = *reason;
            directory.append_position = start;
            break;
        }
        directory.files.push_back(file);
    }
    tape.rewind();
    return directory;
}

void append_labelled_file(dev::AwsTape& tape, const TapeDirectory& directory,
                          const DataSetLabel1& hdr1, const DataSetLabel2& hdr2,
                          std::span<const std::vector<std::uint8_t>> blocks) {
    if (blocks.size() > 999'999) {
        throw InputError("a data set of " + std::to_string(blocks.size()) +
                         " blocks does not fit the 6-digit EOF1 block count");
    }
    DataSetLabel1 header1 = hdr1;
    header1.id = "HDR1";
    header1.block_count = 0;
    DataSetLabel2 header2 = hdr2;
    header2.id = "HDR2";
    DataSetLabel1 trailer1 = header1;
    trailer1.id = "EOF1";
    trailer1.block_count = static_cast<std::uint32_t>(blocks.size());
    DataSetLabel2 trailer2 = header2;
    trailer2.id = "EOF2";
    // Build every label before the tape is touched, so a bad field changes nothing.
    const LabelRecord h1 = build_label1(header1);
    const LabelRecord h2 = build_label2(header2);
    const LabelRecord e1 = build_label1(trailer1);
    const LabelRecord e2 = build_label2(trailer2);
    tape.seek(directory.append_position);
    tape.write_block(h1);
    tape.write_block(h2);
    tape.write_tape_mark();
    for (const auto& block : blocks) {
        tape.write_block(block);
    }
    tape.write_tape_mark();
    tape.write_block(e1);
    tape.write_block(e2);
    tape.write_tape_mark();
    tape.write_tape_mark();
}

} // namespace emu
