// R-S7, "items can be put on tape" (l. 2400-2402): an item with no dependants goes to a 2401
// tape as one IBM standard-labelled file (IBM OS Tape Labels GC28-6680; the layout of
// emulator/tape_labels/tape_labels.h: VOL1, then for each file HDR1 HDR2 TM data TM EOF1 EOF2 TM,
// and TM TM at the end), every block moved by a channel program through the supervisor. The
// tape must have been initialised by the operator (`m44 tape init TAPE ANIMnn`, as IEHINITT):
// the item's row keeps ADDR = (nn, file number) and FLAGS X'40' while it is on tape only.
#include "animsys/core/routines.h"
#include "animsys/library/libraries.h"
#include "emulator/dasd/dscb.h"
#include "emulator/services/tape_commands.h"
#include "emulator/supervisor/channel_program.h"
#include "emulator/tape_labels/tape_labels.h"

#include <cctype>

namespace anim {

namespace {

using emu::TapeCommand;
constexpr std::uint8_t op(TapeCommand c) {
    return static_cast<std::uint8_t>(c);
}
constexpr std::uint8_t sli = emu::Ccw::suppress_length;
constexpr std::uint16_t read_count = block_bytes + 1; // one more: a longer block shows

std::string volser_of(std::uint16_t number) {
    return std::string("ANIM") + (number < 10 ? "0" : "") + std::to_string(number);
}

// The tape file's data set name: ANIM.<index>.<name>[.<name2>] (HDR1 keeps its last 17
// characters).
std::string tape_dsname(const ItemRef& item) {
    std::string dsname = std::string("ANIM.") + index_short_name(item.index);
    for (const std::string* part : {&item.name, &item.name2}) {
        if (!part->empty()) {
            dsname += "." + *part;
        }
    }
    return dsname;
}

bool supported_on_tape(IndexId index) {
    return index == IndexId::upic || index == IndexId::spic || index == IndexId::angt ||
           index == IndexId::cc || index == IndexId::flm;
}

} // namespace

emu::IoResult Libraries::tape_command(int drive, std::uint8_t command, std::uint16_t count,
                                      std::uint8_t flags) {
    emu::Supervisor& supervisor = m_installation.supervisor();
    if (m_tape_buffer == 0) {
        m_tape_buffer = supervisor.allocate_resident("ANIM tape buffer", block_bytes + 8);
        m_tape_ccws = supervisor.allocate_resident("ANIM tape CCW", 8);
    }
    emu::ChannelProgramWriter program(supervisor.storage(), m_tape_ccws, 8);
    program.add(command, m_tape_buffer, flags, count);
    return supervisor.execute(m_installation.tape_address(drive), m_tape_ccws);
}

Bytes Libraries::tape_block(std::uint32_t length) const {
    const auto bytes = m_installation.supervisor().storage().view(m_tape_buffer, length);
    return {bytes.begin(), bytes.end()};
}

std::string Libraries::tape_volser(int drive) {
    const std::string where = "tape drive " + std::to_string(drive);
    const emu::IoResult rewound = tape_command(drive, op(TapeCommand::rewind), 1, sli);
    if (!rewound.ok()) {
        throw emu::InputError(where + ": rewind failed: " + rewound.describe());
    }
    const emu::IoResult read = tape_command(drive, op(TapeCommand::read), read_count, sli);
    ++m_counters.tape_blocks_read;
    const std::uint32_t length = read_count - read.csw.count;
    const Bytes vol1 = read.ok() ? tape_block(length) : Bytes{};
    if (!read.ok() || emu::label_id(vol1) != "VOL1") {
        throw emu::InputError(
            where + ": no VOL1 label at the load point (" +
            (read.ok() ? std::to_string(length) + "-byte block" : read.describe()) +
            "): the tape must be initialised with standard labels");
    }
    return emu::parse_vol1(vol1).volser;
}

std::uint16_t Libraries::append_position(int drive, const std::string& volser) {
    // Positioned after VOL1: each file is HDR1 HDR2 TM data TM EOF1 EOF2 TM; a tape mark (the
    // second of the final pair) or a dummy HDR1 (a new tape) is where the next file goes.
    const std::string where = "tape " + volser + " on drive " + std::to_string(drive);
    auto back_one = [&]() {
        const emu::IoResult back = tape_command(drive, op(TapeCommand::backspace_block), 1, sli);
        if (back.unit_check()) {
            throw emu::InputError(where + ": backspace failed: " + back.describe());
        }
    };
    for (std::uint16_t file = 1; file < 0xFFFF; ++file) {
        const emu::IoResult read = tape_command(drive, op(TapeCommand::read), read_count, sli);
        ++m_counters.tape_blocks_read;
        if (read.unit_exception() && !read.unit_check()) {
            back_one(); // before the final tape mark
            return file;
        }
        if (!read.ok()) {
            throw emu::InputError(where + ": reading the labels of file " + std::to_string(file) +
                                  ": " + read.describe());
        }
        const Bytes block = tape_block(read_count - read.csw.count);
        if (emu::label_id(block) != "HDR1") {
            throw emu::InputError(where + ": the block where file " + std::to_string(file) +
                                  " begins is not a HDR1 label");
        }
        if (emu::is_dummy_hdr1(block)) {
            back_one();
            return file;
        }
        for (int mark = 0; mark < 3; ++mark) {
            const emu::IoResult skip =
                tape_command(drive, op(TapeCommand::forward_space_file), 1, sli);
            if (skip.unit_check()) {
                throw emu::InputError(where + ": file " + std::to_string(file) + " is cut short (" +
                                      skip.describe() + ")");
            }
        }
    }
    throw emu::InputError(where + ": no room for another file number");
}

void Libraries::write_tape_file(int drive, const std::string& volser, std::uint16_t file,
                                const std::string& dsname, const Bytes& data) {
    const std::string where = "tape " + volser + " on drive " + std::to_string(drive);
    emu::CoreStorage& core = m_installation.supervisor().storage();
    auto write = [&](std::span<const std::uint8_t> block) {
        core.store_bytes(m_tape_buffer, block);
        const emu::IoResult r = tape_command(drive, op(TapeCommand::write),
                                             static_cast<std::uint16_t>(block.size()), 0);
        ++m_counters.tape_blocks_written;
        if (!r.ok()) {
            throw emu::InputError(
                where + ": writing file " + std::to_string(file) + ": " +
                (r.unit_exception() ? "past the end-of-tape marker" : r.describe()));
        }
    };
    auto mark = [&]() {
        const emu::IoResult r = tape_command(drive, op(TapeCommand::write_tape_mark), 1, sli);
        if (!r.ok()) {
            throw emu::InputError(where + ": writing a tape mark: " + r.describe());
        }
    };
    const emu::dasd::DasdDate today =
        emu::dasd::date_after(emu::dasd::installation_epoch,
                              m_installation.supervisor().now() / (86'400 * emu::ns_per_s));
    emu::DataSetLabel1 label1{.id = "HDR1",
                              .dataset_id = emu::dataset_id_of(dsname),
                              .volser = volser,
                              .dataset_sequence = file,
                              .created = emu::TapeDate{today.year, today.day}};
    const emu::DataSetLabel2 label2{.id = "HDR2", .recfm = 'U', .blksize = block_bytes};
    std::uint32_t blocks = 0;
    write(emu::build_label1(label1));
    write(emu::build_label2(label2));
    mark();
    for (std::size_t at = 0; at < data.size(); at += block_bytes) {
        write(std::span(data).subspan(at, std::min<std::size_t>(block_bytes, data.size() - at)));
        ++blocks;
    }
    mark();
    label1.id = "EOF1";
    label1.block_count = blocks;
    emu::DataSetLabel2 trailer2 = label2;
    trailer2.id = "EOF2";
    write(emu::build_label1(label1));
    write(emu::build_label2(trailer2));
    mark();
    mark();
}

Bytes Libraries::read_tape_file(int drive, const std::string& volser, std::uint16_t file,
                                const std::string& dsname, std::uint32_t len) {
    const std::string mounted = tape_volser(drive);
    if (mounted != volser) {
        throw emu::InputError("the item is on tape " + volser + "; tape drive " +
                              std::to_string(drive) + " holds " + mounted);
    }
    const std::string where = "tape " + volser + " file " + std::to_string(file);
    auto skip_file = [&]() {
        const emu::IoResult skip = tape_command(drive, op(TapeCommand::forward_space_file), 1, sli);
        if (skip.unit_check()) {
            throw emu::InputError(where + ": the tape ends before it (" + skip.describe() + ")");
        }
    };
    for (std::uint32_t i = 0; i < 3u * (file - 1u); ++i) {
        skip_file();
    }
    const emu::IoResult hdr = tape_command(drive, op(TapeCommand::read), read_count, sli);
    ++m_counters.tape_blocks_read;
    const Bytes label = hdr.ok() ? tape_block(read_count - hdr.csw.count) : Bytes{};
    if (!hdr.ok() || emu::label_id(label) != "HDR1" || emu::is_dummy_hdr1(label) ||
        emu::parse_label1(label).dataset_id != emu::dataset_id_of(dsname)) {
        throw emu::InputError(where + ": not the HDR1 of " + dsname);
    }
    skip_file(); // HDR2 and the tape mark
    Bytes data;
    for (;;) {
        const emu::IoResult r = tape_command(drive, op(TapeCommand::read), read_count, sli);
        if (r.unit_exception() && !r.unit_check()) {
            break; // the tape mark after the data
        }
        ++m_counters.tape_blocks_read;
        if (!r.ok() || r.csw.count == 0) {
            throw emu::InputError(where + ": reading block " +
                                  std::to_string(data.size() / block_bytes + 1) + ": " +
                                  (r.ok() ? "longer than 3520 bytes" : r.describe()));
        }
        const Bytes block = tape_block(read_count - r.csw.count);
        data.insert(data.end(), block.begin(), block.end());
        if (data.size() > len) {
            break;
        }
    }
    if (data.size() != len) {
        throw emu::InputError(where + ": " + std::to_string(data.size()) +
                              " bytes of data; the index row's LEN field says " +
                              std::to_string(len));
    }
    return data;
}

IndexRow Libraries::put_on_tape(const ItemRef& item, int tape_drive) {
    const Entry called(m_installation.supervisor(), Group::library);
    IndexRow row = require(item);
    const std::string where = row_where(item.index, row) + ": ";
    if (!supported_on_tape(item.index)) {
        throw emu::InputError(where + "only pictures, angle tables, control curves and films "
                                      "go to tape as one item");
    }
    if (row.on_tape()) {
        throw emu::InputError(where + item_text(item) + " is on tape already");
    }
    if (row.refs > 0) {
        throw ItemInUseError(item, dependants(item), row.refs);
    }
    const std::string volser = tape_volser(tape_drive);
    if (volser.size() != 6 || volser.rfind("ANIM", 0) != 0 || !std::isdigit(volser[4]) ||
        !std::isdigit(volser[5]) || volser == "ANIM00") {
        throw emu::InputError("tape drive " + std::to_string(tape_drive) + " holds volume " +
                              volser + ": library tapes are ANIM01-ANIM99");
    }
    const auto number = static_cast<std::uint16_t>(std::stoi(volser.substr(4)));
    const Bytes data = fetch(item.index, item.name, item.name2);
    // The tape is still just after VOL1.
    const std::uint16_t file = append_position(tape_drive, volser);
    write_tape_file(tape_drive, volser, file, tape_dsname(item), data);
    // The tape holds it now: the row says so, then the space goes.
    const IndexRow was = row;
    row.flags = static_cast<std::uint8_t>(row.flags | row_on_tape);
    row.addr = std::uint32_t{number} << 16 | file;
    write_row(item.index, row);
    release_space(item.index, was);
    return row;
}

IndexRow Libraries::read_from_tape(const ItemRef& item, int tape_drive) {
    const Entry called(m_installation.supervisor(), Group::library);
    Search s;
    IndexRow row = require(item, &s);
    if (!row.on_tape()) {
        throw emu::InputError(row_where(item.index, row) + ": " + item_text(item) +
                              " is not on tape (FLAGS X'40' is not set)");
    }
    const Bytes data =
        read_tape_file(tape_drive, volser_of(static_cast<std::uint16_t>(row.addr >> 16)),
                       static_cast<std::uint16_t>(row.addr & 0xFFFF), tape_dsname(item), row.len);
    // Into the library at its high-water mark: the data, the mark, then the row.
    const LibraryId library = library_of(item.index, row.kind);
    s.control = control(item.index);
    std::uint32_t& mark = high_water(s.control, item.index, library);
    const LibraryAddress at = LibraryAddress::of(mark);
    const LibraryAddress end = after(at, row.len);
    write_stream(library, at, data);
    mark = end.packed();
    write_control(item.index, s.control);
    row.flags = static_cast<std::uint8_t>(row.flags & ~row_on_tape);
    row.addr = at.packed();
    write_row(item.index, row);
    return row;
}

} // namespace anim
