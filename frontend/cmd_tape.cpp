// `m44 tape`: init, ls, put and get on AWSTAPE reels of the 2400-series tape units, working on
// the image directly like Hercules' hetinit/hetmap/hetupd/hetget; see cmd_tape.h. Labels follow
// IBM OS Tape Labels (GC28-6680) through emulator/tape_labels/tape_labels.h; the blocking of F, FB,
// V, VB and U records follows the OS/360 record formats (IBM OS Data Management Services
// GC26-3746, "Record Formats").
#include "frontend/cmd_tape.h"

#include "devices/tape_2400/aws_tape.h"
#include "emulator/core/error.h"
#include "emulator/core/host_file.h"
#include "emulator/tape_labels/tape_labels.h"

#include <charconv>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace front::cli {

namespace {

constexpr std::uint32_t max_blksize = 32'760; // the OS/360 limit for a block

emu::TapeDate today() {
    const HostDate date = host_date();
    return emu::TapeDate{.year = date.year, .day = date.day};
}

std::optional<emu::TapeDate> parse_date(std::string_view text) {
    const std::size_t dot = text.find('.');
    if (dot == std::string_view::npos) {
        return std::nullopt;
    }
    const auto year = parse_number(text.substr(0, dot));
    const auto day = parse_number(text.substr(dot + 1));
    if (!year || !day || *year < 1900 || *year > 2099 || *day < 1 || *day > 366) {
        return std::nullopt;
    }
    return emu::TapeDate{.year = static_cast<int>(*year), .day = static_cast<int>(*day)};
}

std::string date_text(const emu::TapeDate& date) {
    if (date.year == 0) {
        return "-";
    }
    std::ostringstream out;
    out << date.year << "." << std::setw(3) << std::setfill('0') << date.day;
    return out.str();
}

std::string recfm_text(const emu::TapeFile& file) {
    if (!file.hdr2) {
        return "?";
    }
    std::string text(1, file.hdr2->recfm);
    if (file.hdr2->block_attribute != ' ') {
        text += file.hdr2->block_attribute;
    }
    return text;
}

int init(Args args) {
    const Options options(args, {"--owner"}, {});
    const std::string& path = options.words(2, "TAPE and VOLSER")[0];
    const std::string& volser = options.words()[1];
    if (const std::string problem = emu::check_volser(volser); !problem.empty()) {
        std::cerr << "m44 tape init: " << problem << "\n";
        return exit_failure;
    }
    std::error_code error;
    if (std::filesystem::exists(path, error)) {
        std::cerr << "m44 tape init: '" << path
                  << "' exists; it is left as it is (remove it to make a new volume)\n";
        return exit_failure;
    }
    const emu::LabelRecord vol1 = emu::build_vol1(
        emu::Vol1Label{.volser = volser, .owner = options.value("--owner").value_or("")});
    const emu::LabelRecord hdr1 = emu::build_dummy_hdr1();
    const std::vector<dev::AwsRecord> records{
        {.data = {vol1.begin(), vol1.end()}},
        {.data = {hdr1.begin(), hdr1.end()}},
        {.data = {}, .tape_mark = true},
    };
    const std::vector<std::uint8_t> bytes = dev::AwsTape::encode(records);
    emu::ReplacingFile out(path, "AWS tape image");
    out.stream().write(reinterpret_cast<const char*>(bytes.data()),
                       static_cast<std::streamsize>(bytes.size()));
    out.commit();
    std::cout << path << ": volume " << volser << " initialised (VOL1, dummy HDR1, tape mark)\n";
    return exit_ok;
}

int list(Args args) {
    const Options options(args, {}, {});
    const std::string& path = options.words(1, "TAPE")[0];
    dev::AwsTape tape = dev::AwsTape::open(path, dev::AwsTape::Access::read_only);
    const emu::TapeDirectory directory = emu::read_directory(tape);
    std::cout << path << ": " << tape.block_count() << " blocks and tape marks, "
              << tape.file_bytes() << " bytes of image\n";
    if (!directory.labelled()) {
        std::cout << "unlabelled tape\n";
        std::cout << "file  blocks       bytes  min block  max block\n";
        for (const auto& file : directory.files) {
            std::cout << std::setw(4) << file.number << std::setw(8) << file.blocks << std::setw(12)
                      << file.bytes << std::setw(11) << file.min_block << std::setw(11)
                      << file.max_block << "\n";
        }
        return exit_ok;
    }
    std::cout << "VOL1 volume " << directory.vol1->volser << ", owner '" << directory.vol1->owner
              << "'\n";
    std::cout << "file  data set name        recfm  lrecl  blksize  density  created   "
                 "blocks       bytes\n";
    for (const auto& file : directory.files) {
        std::cout << std::setw(4) << file.number << "  " << std::left << std::setw(19)
                  << file.hdr1->dataset_id << "  " << std::setw(5) << recfm_text(file) << std::right
                  << std::setw(7) << (file.hdr2 ? file.hdr2->lrecl : 0) << std::setw(9)
                  << (file.hdr2 ? file.hdr2->blksize : 0) << std::setw(9)
                  << (file.hdr2 ? (file.hdr2->density == '3'   ? "1600"
                                   : file.hdr2->density == '2' ? "800"
                                                               : "?")
                                : "-")
                  << "  " << std::left << std::setw(8) << date_text(file.hdr1->created)
                  << std::right << std::setw(8) << file.blocks << std::setw(12) << file.bytes
                  << "\n";
    }
    if (directory.files.empty()) {
        std::cout << "(no data sets)\n";
    }
    if (directory.incomplete) {
        // A put that was cut short: its labels or data end early; the next put writes over it.
        const auto& file = *directory.incomplete;
        std::cout << std::setw(4) << file.number << "  "
                  << (file.hdr1 ? file.hdr1->dataset_id : std::string("?"))
                  << "  incomplete: " << directory.incomplete_reason
                  << " (the next put writes over it)\n";
    }
    return exit_ok;
}

// The host file as blocks of the record format; throws emu::InputError when it does not fit.
struct Blocking {
    char recfm = 'U';
    bool blocked = false;
    std::uint32_t lrecl = 0;
    std::uint32_t blksize = max_blksize;
};

std::vector<std::vector<std::uint8_t>>
block_records(const std::string& bytes, const Blocking& blocking, const std::string& host) {
    std::vector<std::vector<std::uint8_t>> blocks;
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    if (blocking.recfm == 'F' || blocking.recfm == 'U') {
        if (blocking.recfm == 'F' && bytes.size() % blocking.lrecl != 0) {
            throw emu::InputError("host file '" + host + "' holds " + std::to_string(bytes.size()) +
                                  " bytes, not a whole number of " +
                                  std::to_string(blocking.lrecl) + "-byte records");
        }
        for (std::size_t at = 0; at < bytes.size(); at += blocking.blksize) {
            const std::size_t n = std::min<std::size_t>(blocking.blksize, bytes.size() - at);
            blocks.emplace_back(data + at, data + at + n);
        }
        return blocks;
    }
    // V and VB: the host file holds the records with their 4-byte record descriptor words.
    std::vector<std::uint8_t> block;
    auto close_block = [&] {
        if (!block.empty()) {
            const auto length = static_cast<std::uint16_t>(block.size() + 4);
            const std::uint8_t bdw[4] = {static_cast<std::uint8_t>(length >> 8),
                                         static_cast<std::uint8_t>(length & 0xFF), 0, 0};
            block.insert(block.begin(), bdw, bdw + 4);
            blocks.push_back(std::move(block));
            block.clear();
        }
    };
    std::size_t at = 0;
    std::size_t record = 1;
    while (at < bytes.size()) {
        if (bytes.size() - at < 4) {
            throw emu::InputError("host file '" + host + "', record " + std::to_string(record) +
                                  " at byte " + std::to_string(at) + ": a truncated RDW");
        }
        const std::uint32_t length = (std::uint32_t{data[at]} << 8) | data[at + 1];
        if (length < 5 || length > blocking.lrecl || data[at + 2] != 0 || data[at + 3] != 0 ||
            length > bytes.size() - at) {
            throw emu::InputError("host file '" + host + "', record " + std::to_string(record) +
                                  " at byte " + std::to_string(at) + ": RDW length " +
                                  std::to_string(length) + " is not 5 to LRECL " +
                                  std::to_string(blocking.lrecl) +
                                  " with zero bytes 2-3 within the file");
        }
        if (!blocking.blocked || block.size() + 4 + length > blocking.blksize) {
            close_block();
        }
        block.insert(block.end(), data + at, data + at + length);
        at += length;
        ++record;
    }
    close_block();
    return blocks;
}

// The blocking the options ask for; a UsageError when they do not make one.
Blocking blocking_of(const Options& options) {
    Blocking blocking;
    const std::string recfm = options.value("--recfm").value_or("U");
    if (recfm != "F" && recfm != "FB" && recfm != "V" && recfm != "VB" && recfm != "U") {
        throw UsageError("--recfm " + recfm + ": give F, FB, V, VB or U");
    }
    blocking.recfm = recfm[0];
    blocking.blocked = recfm.size() == 2;
    // Numbers kept as plain values with a "given" flag (0 = not given).
    std::uint32_t lrecl = 0;
    std::uint32_t blksize = 0;
    bool bad = false;
    if (const auto text = options.value("--lrecl")) {
        const auto value = parse_number(*text);
        bad = bad || !value || *value == 0 || *value > max_blksize;
        lrecl = value.value_or(0);
    }
    if (const auto text = options.value("--blksize")) {
        const auto value = parse_number(*text);
        bad = bad || !value || *value == 0 || *value > max_blksize;
        blksize = value.value_or(0);
    }
    if (bad) {
        throw UsageError("--lrecl and --blksize are numbers from 1 to 32760");
    }
    std::string problem;
    switch (blocking.recfm) {
    case 'U':
        if (lrecl != 0) {
            problem = "RECFM U has no LRECL";
        }
        blocking.blksize = blksize != 0 ? blksize : max_blksize;
        break;
    case 'F':
        if (lrecl == 0) {
            problem = "RECFM " + recfm + " needs --lrecl";
            break;
        }
        if (blocking.blocked && blksize == 0) {
            problem = "RECFM FB needs --blksize";
            break;
        }
        blocking.lrecl = lrecl;
        blocking.blksize = blksize != 0 ? blksize : lrecl;
        if (!blocking.blocked && blocking.blksize != blocking.lrecl) {
            problem = "RECFM F needs BLKSIZE = LRECL";
        } else if (blocking.blksize % blocking.lrecl != 0) {
            problem = "RECFM FB needs a BLKSIZE that is a multiple of LRECL";
        }
        break;
    default: // V, VB
        blocking.lrecl = lrecl != 0 ? lrecl : max_blksize - 4;
        blocking.blksize = blksize != 0 ? blksize : blocking.lrecl + 4;
        if (blocking.lrecl < 5 || blocking.blksize < blocking.lrecl + 4) {
            problem = "RECFM " + recfm + " needs LRECL >= 5 and BLKSIZE >= LRECL + 4";
        }
        break;
    }
    if (!problem.empty()) {
        throw UsageError(problem);
    }
    return blocking;
}

int put(Args args) {
    const Options options(args, {"--recfm", "--lrecl", "--blksize", "--density", "--created"}, {});
    const std::string& path = options.words(3, "TAPE, DSNAME and HOSTFILE")[0];
    const std::string& dsname = options.words()[1];
    const std::string& host = options.words()[2];
    if (const std::string problem = emu::check_dsname(dsname); !problem.empty()) {
        std::cerr << "m44 tape put: " << problem << "\n";
        return exit_failure;
    }
    const Blocking blocking = blocking_of(options);
    const std::string density = options.value("--density").value_or("1600");
    if (density != "800" && density != "1600") {
        throw UsageError("--density " + density + ": give 800 or 1600");
    }
    emu::TapeDate created = today();
    if (const auto text = options.value("--created")) {
        const auto date = parse_date(*text);
        if (!date) {
            throw UsageError("--created " + *text + ": give YYYY.DDD");
        }
        created = *date;
    }
    // Everything is read and checked before the tape is opened for writing.
    const auto blocks = block_records(emu::read_host_file(host, "host file"), blocking, host);
    dev::AwsTape tape = dev::AwsTape::open(path, dev::AwsTape::Access::read_write);
    const emu::TapeDirectory directory = emu::read_directory(tape);
    if (!directory.labelled()) {
        std::cerr << "m44 tape put: '" << path
                  << "' has no VOL1 label: put appends labelled data sets only\n";
        return exit_failure;
    }
    emu::DataSetLabel1 hdr1;
    hdr1.dataset_id = emu::dataset_id_of(dsname);
    hdr1.volser = directory.vol1->volser;
    hdr1.dataset_sequence = static_cast<std::uint16_t>(directory.files.size() + 1);
    hdr1.created = created;
    emu::DataSetLabel2 hdr2;
    hdr2.recfm = blocking.recfm;
    hdr2.blksize = blocking.blksize;
    hdr2.lrecl = blocking.lrecl;
    hdr2.density = density == "1600" ? '3' : '2';
    hdr2.job_step = "M44TAPE /PUT";
    hdr2.block_attribute = blocking.blocked ? 'B' : ' ';
    emu::append_labelled_file(tape, directory, hdr1, hdr2, blocks);
    std::uint64_t bytes = 0;
    for (const auto& block : blocks) {
        bytes += block.size();
    }
    std::cout << path << ": data set " << hdr1.dataset_sequence << " " << dsname << " written, "
              << blocks.size() << " blocks, " << bytes << " bytes\n";
    return exit_ok;
}

int get(Args args) {
    const Options options(args, {}, {});
    const std::string& path = options.words(3, "TAPE, FILENO and HOSTFILE")[0];
    const std::string& fileno = options.words()[1];
    const std::string& host = options.words()[2];
    const auto number = parse_number(fileno);
    dev::AwsTape tape = dev::AwsTape::open(path, dev::AwsTape::Access::read_only);
    const emu::TapeDirectory directory = emu::read_directory(tape);
    if (!number || *number == 0 || *number > directory.files.size()) {
        std::cerr << "m44 tape get: '" << path << "' has " << directory.files.size()
                  << " files; there is no file " << fileno << "\n";
        return exit_failure;
    }
    const emu::TapeFile& file = directory.files[*number - 1];
    const bool variable = file.hdr2 && file.hdr2->recfm == 'V';
    emu::ReplacingFile out(host, "host file");
    tape.seek(file.first_block);
    std::vector<std::uint8_t> block;
    for (std::size_t i = 0; i < file.blocks; ++i) {
        tape.read_forward(block);
        std::size_t from = 0;
        if (variable) {
            // Strip the block descriptor word; the records keep their RDWs.
            const std::size_t bdw = block.size() >= 4 ? (std::size_t{block[0]} << 8) | block[1] : 0;
            if (bdw != block.size()) {
                throw emu::InputError("tape '" + path + "', block " +
                                      std::to_string(file.first_block + i + 1) + ": BDW " +
                                      std::to_string(bdw) + " but the block holds " +
                                      std::to_string(block.size()) + " bytes");
            }
            from = 4;
        }
        out.stream().write(reinterpret_cast<const char*>(block.data() + from),
                           static_cast<std::streamsize>(block.size() - from));
    }
    out.commit();
    std::cout << host << ": file " << *number << " of '" << path << "', " << file.blocks
              << " blocks\n";
    return exit_ok;
}

constexpr Command verbs[] = {
    {.name = "tape init",
     .synopsis = "tape init TAPE VOLSER [--owner NAME]",
     .summary = "write a new labelled volume: VOL1, IEHINITT's dummy HDR1 and a tape mark (TAPE\n"
                "must not exist)",
     .run = init},
    {.name = "tape ls",
     .synopsis = "tape ls TAPE",
     .summary = "list the tape's files: their labels, blocks and bytes (the blocks alone for an\n"
                "unlabelled tape)",
     .run = list},
    {.name = "tape put",
     .synopsis = "tape put TAPE DSNAME HOSTFILE [--recfm F|FB|V|VB|U] [--lrecl N] [--blksize N]\n"
                 "         [--density 800|1600] [--created YYYY.DDD]",
     .summary = "append HOSTFILE as a labelled data set, blocked by the record format (RECFM U,\n"
                "32760-byte blocks, 1600 bpi and today's date unless given)",
     .run = put},
    {.name = "tape get",
     .synopsis = "tape get TAPE FILENO HOSTFILE",
     .summary = "copy file FILENO (1, 2, ...) of the tape into HOSTFILE; V and VB records keep\n"
                "their RDWs",
     .run = get},
};

constexpr Command command_line{
    .name = "tape",
    .summary = "make, list, fill and read 2400 tape images (AWS format, IBM standard labels), as\n"
               "the operator's utilities did",
    .verbs = verbs,
};

} // namespace

const Command& tape_command_line() {
    return command_line;
}

int tape_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
