// `m44 pack`: init, ls, put, get and check on 2314 pack images, working on the image directly
// like Hercules' dasdinit/dasdload/dasdls/dasdseq; see cmd_pack.h. Records are blocked by the
// OS/360 record formats (IBM OS Data Management Services GC26-3746, "Record Formats": F, FB,
// V with BDW/RDW, VB, U); the volume work is emulator/dasd (docs/volumes-2314.md).
#include "frontend/cmd_pack.h"

#include "emulator/core/error.h"
#include "emulator/core/host_file.h"
#include "emulator/dasd/image_volume_store.h"
#include "emulator/dasd/pack_checker.h"
#include "emulator/dasd/volume.h"
#include "emulator/text/ebcdic.h"

#include <charconv>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace front::cli {

namespace {

// The operator's utilities date what they write by the host's calendar, as Hercules' do; the
// machine itself never reads the host clock.
emu::dasd::DasdDate host_today() {
    const HostDate date = host_date();
    return emu::dasd::DasdDate{date.year, date.day};
}

using emu::dasd::Bytes;

std::uint32_t number_option(const Options& options, std::string_view name, std::uint32_t fallback,
                            std::uint32_t max = 0xFFFF) {
    const auto text = options.value(name);
    if (!text) {
        return fallback;
    }
    const auto value = parse_number(*text);
    if (!value || *value > max) {
        throw UsageError(std::string(name) + " " + *text + ": give a number 0-" +
                         std::to_string(max));
    }
    return *value;
}

int init(Args args) {
    const Options options(args, {"--owner", "--vtoc-tracks"}, {"--alternates"});
    const std::vector<std::string>& words = options.words(2, "PACK and VOLSER");
    const std::filesystem::path pack = words[0];
    if (std::filesystem::exists(pack)) {
        throw emu::ConfigError("pack '" + pack.string() + "' already exists; init makes a new one");
    }
    const auto vtoc = static_cast<std::uint16_t>(
        number_option(options, "--vtoc-tracks", emu::dasd::Volume::default_vtoc_tracks, 19));
    if (auto problem = emu::dasd::volser_problem(words[1])) {
        throw emu::ConfigError(*problem);
    }
    // Built beside the target and renamed when complete: a kill leaves no half volume.
    std::filesystem::path building = pack;
    building += ".init";
    std::filesystem::remove(building);
    {
        dev::CkdImage image = dev::CkdImage::create(
            building, options.flag("--alternates") ? dev::CkdImage::cylinders_with_alternates
                                                   : dev::CkdImage::primary_cylinders);
        emu::dasd::ImageVolumeStore store(image);
        emu::dasd::Volume::init(store, words[1], options.value("--owner").value_or("M44"), vtoc);
    }
    std::filesystem::rename(building, pack);
    std::cout << "m44 pack: volume " << words[1] << " written to " << pack.string() << "\n";
    return exit_ok;
}

std::string date_text(const emu::dasd::DasdDate& date) {
    if (date.empty()) {
        return "-";
    }
    std::ostringstream out;
    out << date.year << "." << std::setw(3) << std::setfill('0') << date.day;
    return out.str();
}

int list(Args args) {
    const Options options(args, {}, {});
    const std::vector<std::string>& words = options.words(1, "PACK");
    dev::CkdImage image = dev::CkdImage::open(words[0], dev::CkdImage::Access::read_only);
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume volume(store);
    volume.set_today(host_today());
    std::cout << words[0] << ": VOLSER=" << volume.label().volser << "  owner '"
              << volume.label().owner << "'  free tracks " << volume.free_tracks() << "\n";
    std::cout << std::left << std::setw(44) << "DSNAME" << std::right << " CREATED  ORG RECFM"
              << " LRECL BLKSIZE TRKS USED EXT  EXTENTS (CCHH-CCHH)\n";
    for (const emu::dasd::DatasetInfo& dataset : volume.datasets()) {
        const emu::dasd::Format1Dscb& f1 = dataset.f1;
        const std::uint32_t used = f1.last_used == emu::dasd::Ttr{} ? 0u : f1.last_used.track + 1u;
        std::cout << std::left << std::setw(44) << f1.dsname << std::right << " " << std::setw(8)
                  << date_text(f1.created) << " " << std::setw(3) << emu::dasd::dsorg_text(f1.dsorg)
                  << " " << std::setw(5) << emu::dasd::recfm_text(f1.recfm) << " " << std::setw(5)
                  << f1.lrecl << " " << std::setw(7) << f1.blksize << " " << std::setw(4)
                  << dataset.tracks() << " " << std::setw(4) << used << " " << std::setw(3)
                  << dataset.extents.size() << " ";
        for (const emu::dasd::Extent& extent : dataset.extents) {
            std::cout << " " << std::setfill('0') << std::setw(3) << extent.begin_cylinder
                      << std::setw(2) << extent.begin_head << "-" << std::setw(3)
                      << extent.end_cylinder << std::setw(2) << extent.end_head
                      << std::setfill(' ');
        }
        std::cout << "\n";
    }
    return exit_ok;
}

std::vector<std::string> host_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) {
            end = text.size();
        }
        std::string line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        lines.push_back(std::move(line));
        start = end + 1;
    }
    return lines;
}

Bytes with_length(std::uint16_t length) {
    Bytes word(4, 0);
    emu::dasd::put_u16(word, length);
    return word;
}

// Host file -> blocks by the record format.
std::vector<Bytes> make_blocks(const std::string& host, const std::string& what,
                               const emu::dasd::DatasetAttributes& a, bool binary) {
    const std::uint8_t format = a.recfm & emu::dasd::recfm_format_mask;
    std::vector<Bytes> records;
    if (binary) {
        const std::size_t size = format == emu::dasd::recfm_u ? a.blksize : a.lrecl;
        if (format == emu::dasd::recfm_v) {
            throw UsageError("--binary is for RECFM F, FB or U");
        }
        if (format == emu::dasd::recfm_f && host.size() % size != 0) {
            throw emu::InputError(what + ": " + std::to_string(host.size()) +
                                  " bytes are not a whole number of " + std::to_string(size) +
                                  "-byte records");
        }
        for (std::size_t at = 0; at < host.size(); at += size) {
            const std::string_view part = std::string_view(host).substr(at, size);
            records.emplace_back(part.begin(), part.end());
        }
    } else {
        const std::vector<std::string> lines = host_lines(host);
        for (std::size_t n = 0; n < lines.size(); ++n) {
            const emu::EbcdicConversion converted = emu::to_ebcdic_strict(lines[n]);
            const std::string place = what + " line " + std::to_string(n + 1);
            if (!converted.ok()) {
                throw emu::InputError(place + " column " + std::to_string(converted.bad_index + 1) +
                                      ": " + emu::describe_ebcdic_error(converted));
            }
            Bytes record = converted.bytes;
            if (format == emu::dasd::recfm_f) {
                if (record.size() > a.lrecl) {
                    throw emu::InputError(place + " is " + std::to_string(record.size()) +
                                          " characters; LRECL is " + std::to_string(a.lrecl));
                }
                record.resize(a.lrecl, 0x40);
            } else if (format == emu::dasd::recfm_v) {
                if (record.size() + 4 > a.lrecl) {
                    throw emu::InputError(place + " is " + std::to_string(record.size()) +
                                          " characters; LRECL " + std::to_string(a.lrecl) +
                                          " holds " + std::to_string(a.lrecl - 4));
                }
                Bytes rdw = with_length(static_cast<std::uint16_t>(record.size() + 4));
                record.insert(record.begin(), rdw.begin(), rdw.end());
            } else {
                if (record.empty() || record.size() > a.blksize) {
                    throw emu::InputError(place + " is " + std::to_string(record.size()) +
                                          " characters; RECFM U blocks are 1-" +
                                          std::to_string(a.blksize));
                }
            }
            records.push_back(std::move(record));
        }
    }
    std::vector<Bytes> blocks;
    const bool blocked = (a.recfm & emu::dasd::recfm_blocked) != 0;
    for (Bytes& record : records) {
        if (format == emu::dasd::recfm_v) {
            if (blocks.empty() || !blocked || blocks.back().size() + record.size() > a.blksize) {
                blocks.push_back(with_length(4));
            }
            blocks.back().insert(blocks.back().end(), record.begin(), record.end());
            emu::dasd::put_u16(blocks.back(), static_cast<std::uint16_t>(blocks.back().size()));
        } else if (format == emu::dasd::recfm_f && blocked) {
            if (blocks.empty() || blocks.back().size() + record.size() > a.blksize) {
                blocks.emplace_back();
            }
            blocks.back().insert(blocks.back().end(), record.begin(), record.end());
        } else {
            blocks.push_back(std::move(record));
        }
    }
    return blocks;
}

emu::dasd::DatasetAttributes attributes_from(const Options& options, bool binary) {
    emu::dasd::DatasetAttributes a;
    const std::string recfm = options.value("--recfm").value_or(binary ? "U" : "FB");
    const auto parsed = emu::dasd::parse_recfm(recfm);
    if (!parsed) {
        throw UsageError("--recfm " + recfm + ": give F, FB, V, VB or U");
    }
    a.recfm = *parsed;
    const std::uint8_t format = a.recfm & emu::dasd::recfm_format_mask;
    const bool blocked = (a.recfm & emu::dasd::recfm_blocked) != 0;
    const std::uint32_t lrecl_default = format == emu::dasd::recfm_f   ? 80
                                        : format == emu::dasd::recfm_v ? 255
                                                                       : 0;
    a.lrecl = static_cast<std::uint16_t>(number_option(options, "--lrecl", lrecl_default, 32760));
    std::uint32_t blksize = 0;
    if (format == emu::dasd::recfm_f) {
        blksize = blocked && a.lrecl > 0 ? 3520 / a.lrecl * a.lrecl : a.lrecl;
    } else if (format == emu::dasd::recfm_v) {
        blksize = blocked ? 3520 : a.lrecl + 4u;
    } else {
        blksize = binary ? 7294 : 3520;
    }
    a.blksize = static_cast<std::uint16_t>(number_option(options, "--blksize", blksize, 32760));
    return a;
}

int put(Args args) {
    const Options options(args,
                          {"--recfm", "--lrecl", "--blksize", "--member", "--space", "--primary",
                           "--secondary", "--directory"},
                          {"--binary"});
    const std::vector<std::string>& words = options.words(3, "PACK, DSNAME and HOSTFILE");
    if (auto problem = emu::dasd::dataset_name_problem(words[1])) {
        throw emu::InputError(*problem);
    }
    const bool binary = options.flag("--binary");
    emu::dasd::DatasetAttributes attributes = attributes_from(options, binary);
    const std::string host = emu::read_host_file(words[2], "host file");
    dev::CkdImage image = dev::CkdImage::open(words[0]);
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume volume(store);
    volume.set_today(host_today());
    std::vector<Bytes> blocks = make_blocks(host, words[2], attributes, binary);
    emu::dasd::SpaceRequest space;
    const std::string unit = options.value("--space").value_or("TRK");
    if (unit != "TRK" && unit != "CYL") {
        throw UsageError("--space " + unit + ": give TRK or CYL");
    }
    space.unit = unit == "CYL" ? emu::dasd::SpaceUnit::cylinders : emu::dasd::SpaceUnit::tracks;
    const auto member = options.value("--member");
    if (!member) {
        space.primary = number_option(options, "--primary", 0, 4000);
        space.secondary = number_option(options, "--secondary", 5, 4000);
        volume.put_sequential(words[1], attributes, space, blocks);
        std::cout << "m44 pack: " << words[1] << " written, " << blocks.size() << " blocks\n";
        return exit_ok;
    }
    if (auto problem = emu::dasd::member_name_problem(*member)) {
        throw emu::InputError(*problem);
    }
    if (const auto existing = volume.find(words[1])) {
        // An existing PDS keeps its DCB: the member is blocked by it.
        const emu::dasd::Format1Dscb& f1 = existing->f1;
        const bool given =
            options.value("--recfm") || options.value("--lrecl") || options.value("--blksize");
        const emu::dasd::DatasetAttributes theirs{f1.dsorg, f1.recfm, f1.lrecl, f1.blksize};
        if (!given) {
            attributes = theirs;
            blocks = make_blocks(host, words[2], attributes, binary);
        }
    } else {
        attributes.dsorg = emu::dasd::dsorg_po;
        space.directory_blocks = number_option(options, "--directory", 10, 4000);
        const std::uint32_t per_track =
            std::max<std::uint32_t>(1, dev::Capacity2314::records_per_track(0, attributes.blksize));
        const std::uint32_t needed =
            1 + space.directory_blocks / 17 +
            static_cast<std::uint32_t>(blocks.size() + 1 + per_track - 1) / per_track;
        space.primary =
            number_option(options, "--primary",
                          space.unit == emu::dasd::SpaceUnit::cylinders ? 1 : needed + 10, 4000);
        space.secondary = number_option(options, "--secondary", 10, 4000);
        volume.allocate(words[1], attributes, space);
    }
    volume.put_member(words[1], *member, blocks);
    std::cout << "m44 pack: " << words[1] << "(" << *member << ") written, " << blocks.size()
              << " blocks\n";
    return exit_ok;
}

std::string text_of(const std::vector<Bytes>& blocks, const emu::dasd::Format1Dscb& f1) {
    std::string out;
    auto line = [&](std::span<const std::uint8_t> record) {
        std::string text = emu::from_ebcdic_to_utf8(record);
        while (!text.empty() && text.back() == ' ') {
            text.pop_back();
        }
        out += text + "\n";
    };
    const std::uint8_t format = f1.recfm & emu::dasd::recfm_format_mask;
    for (const Bytes& block : blocks) {
        const std::span<const std::uint8_t> all(block);
        if (format == emu::dasd::recfm_f && f1.lrecl > 0) {
            for (std::size_t at = 0; at + f1.lrecl <= block.size(); at += f1.lrecl) {
                line(all.subspan(at, f1.lrecl));
            }
        } else if (format == emu::dasd::recfm_v) {
            std::size_t at = 4;
            while (at + 4 <= block.size()) {
                const std::size_t rdw = emu::dasd::get_u16(all.subspan(at, 2));
                if (rdw < 4 || at + rdw > block.size()) {
                    throw emu::InputError(f1.dsname + ": a RECFM V record whose RDW is " +
                                          std::to_string(rdw));
                }
                line(all.subspan(at + 4, rdw - 4));
                at += rdw;
            }
        } else {
            line(all);
        }
    }
    return out;
}

int get(Args args) {
    const Options options(args, {}, {"--binary"});
    const std::vector<std::string>& words = options.words(3, "PACK, DSNAME[(MEMBER)] and HOSTFILE");
    std::string dsname = words[1];
    std::optional<std::string> member;
    if (const std::size_t open = dsname.find('('); open != std::string::npos) {
        if (dsname.back() != ')') {
            throw UsageError("'" + dsname + "': give DSNAME(MEMBER)");
        }
        member = dsname.substr(open + 1, dsname.size() - open - 2);
        dsname.resize(open);
    }
    dev::CkdImage image = dev::CkdImage::open(words[0], dev::CkdImage::Access::read_only);
    emu::dasd::ImageVolumeStore store(image);
    emu::dasd::Volume volume(store);
    volume.set_today(host_today());
    const auto dataset = volume.find(dsname);
    if (!dataset) {
        throw emu::InputError("dataset " + dsname + " is not on volume " + volume.label().volser);
    }
    const std::vector<Bytes> blocks =
        member ? volume.read_member(dsname, *member) : volume.read_sequential(dsname);
    emu::ReplacingFile out(words[2], "host file");
    if (options.flag("--binary")) {
        for (const Bytes& block : blocks) {
            out.stream().write(reinterpret_cast<const char*>(block.data()),
                               static_cast<std::streamsize>(block.size()));
        }
    } else {
        out.stream() << text_of(blocks, dataset->f1);
    }
    out.commit();
    std::cout << "m44 pack: " << words[1] << " read, " << blocks.size() << " blocks\n";
    return exit_ok;
}

int check(Args args) {
    const Options options(args, {}, {});
    const std::vector<std::string>& words = options.words(1, "PACK");
    dev::CkdImage image = dev::CkdImage::open(words[0], dev::CkdImage::Access::read_only);
    const emu::dasd::CheckReport report = emu::dasd::check_pack(image);
    for (const emu::dasd::Finding& finding : report.findings) {
        std::cout << words[0] << ": " << finding.text() << "\n";
    }
    std::cout << words[0] << ": " << report.errors() << " error(s), "
              << report.findings.size() - report.errors()
              << " note(s): " << (report.accepted() ? "accepted" : "REJECTED") << "\n";
    return report.accepted() ? exit_ok : exit_failure;
}

constexpr Command verbs[] = {
    {.name = "pack init",
     .synopsis = "pack init PACK VOLSER [--owner NAME] [--vtoc-tracks N] [--alternates]",
     .summary = "write a new OS/360 volume on a new 2314 pack image: IPL records, VOL1 and a\n"
                "VTOC of N tracks (--alternates adds the alternate cylinders)",
     .run = init},
    {.name = "pack ls",
     .synopsis = "pack ls PACK",
     .summary = "list the VTOC: every dataset with its DCB, tracks and extents",
     .run = list},
    {.name = "pack put",
     .synopsis = "pack put PACK DSNAME HOSTFILE [--recfm F|FB|V|VB|U] [--lrecl N] [--blksize N]\n"
                 "         [--member NAME] [--binary] [--space TRK|CYL] [--primary N]\n"
                 "         [--secondary N] [--directory N]",
     .summary = "store HOSTFILE as a sequential dataset, or with --member as a member of a PDS;\n"
                "lines become EBCDIC records (--binary: the bytes as they are)",
     .run = put},
    {.name = "pack get",
     .synopsis = "pack get PACK DSNAME[(MEMBER)] HOSTFILE [--binary]",
     .summary = "copy a dataset or a member into HOSTFILE as lines of text (--binary: the blocks\n"
                "as they are)",
     .run = get},
    {.name = "pack check",
     .synopsis = "pack check PACK",
     .summary = "run the strict pack checker: the image, VOL1, the VTOC and every extent; exit 1\n"
                "when it rejects the pack",
     .run = check},
};

constexpr Command command_line{
    .name = "pack",
    .summary = "make, list, fill, read and check OS/360 volumes on 2314 pack images (Hercules\n"
               "CKD), as the operator's utilities did",
    .verbs = verbs,
};

} // namespace

const Command& pack_command_line() {
    return command_line;
}

int pack_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
