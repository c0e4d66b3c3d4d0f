// `m44 lib`: format, ls and dump of the animation libraries on a 2314 pack image; see
// cmd_lib.h. The lists follow the library screens of the thesis's appendix A (FMT3 UPIC.LIB,
// FMT7 SPIC.LIB, FMT11 SEQ.LIB, FMT15 SCN.LIB, FMT20 FLM.LIB; docs/layouts.md section 12) as far as
// their columns go, and add what a librarian needs: the index row (ROW), REFS (R-S7, R-F4), LEN,
// ADDR (relative block / offset, docs/layouts.md section 12) and the on-tape flag (section 11).
// Every block is read by channel program through the dataset services of an emulated
// installation, so a listing ends with the emulated time it took.
#include "frontend/cmd_lib.h"

#include "animsys/core/sequence_table.h"
#include "animsys/library/libraries.h"
#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"
#include "emulator/core/time_text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace front::cli {

namespace {

using anim::IndexId;
using anim::IndexRow;
using anim::LibraryId;
using lib::Columns;

// The words people type for the libraries, in `ls` order (fig 3.1's indexes IA-IH, IJ).
struct LibraryWord {
    std::string_view word;
    IndexId index;
};
constexpr std::array<LibraryWord, 8> library_words{{{"UPIC", IndexId::upic},
                                                    {"SPIC", IndexId::spic},
                                                    {"SEQ", IndexId::seq},
                                                    {"ANGT", IndexId::angt},
                                                    {"CC", IndexId::cc},
                                                    {"SCN", IndexId::scn},
                                                    {"FLM", IndexId::flm},
                                                    {"SEQFS", IndexId::seqfs}}};

IndexId library_of(const std::string& word) {
    std::string upper = word;
    std::transform(upper.begin(), upper.end(), upper.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    for (const LibraryWord& w : library_words) {
        if (upper == w.word) {
            return w.index;
        }
    }
    throw emu::InputError("unknown library '" + word +
                          "': give UPIC, SPIC, SEQ, ANGT, CC, SCN, FLM or SEQFS");
}

constexpr std::array<LibraryId, anim::library_count> every_library{
    LibraryId::upic, LibraryId::spic, LibraryId::seq,  LibraryId::angt,
    LibraryId::act,  LibraryId::tcc,  LibraryId::rscc, LibraryId::cit,
    LibraryId::scnt, LibraryId::work, LibraryId::xref};

// "12.345 MS", the microseconds cut off below.
std::string ms_text(emu::Ticks ns) {
    return emu::ms_text(ns, 3, emu::Rounding::down) + " MS";
}

std::uint16_t spec_h(const IndexRow& row, std::size_t offset) {
    return anim::get_h(std::span(row.specific).subspan(offset, 2));
}

std::string addr_text(std::uint32_t addr) {
    const anim::LibraryAddress at = anim::LibraryAddress::of(addr);
    return std::to_string(at.block) + "/" + std::to_string(at.offset);
}

// R-S7: an item put on tape keeps its row, ADDR = (tape nn of ANIMnn, file number).
std::string tape_text(const IndexRow& row) {
    char text[40];
    std::snprintf(text, sizeof text, "ON TAPE ANIM%02u FILE %u", row.addr >> 16, row.addr & 0xFFFF);
    return text;
}

std::string hex2(std::uint8_t value) {
    return emu::hex_constant(value, 2);
}

// The fullword of codes of a scene or film row (layouts.md section 11), bit 0 leftmost.
std::string codes_text(std::uint32_t codes) {
    if (codes == 0) {
        return "-";
    }
    std::string out;
    auto add = [&](const std::string& part) { out += (out.empty() ? "" : " ") + part; };
    const std::uint32_t month = codes >> 20;
    const std::uint32_t tape = (codes >> 16) & 0xF;
    const std::uint32_t copies = (codes >> 13) & 0x7;
    const std::uint32_t length = (codes >> 6) & 0x7F;
    const std::uint32_t output = (codes >> 3) & 0x7;
    const std::uint32_t creation = codes & 0x7;
    static constexpr std::array<const char*, 8> output_limits{"-",    "<1M",  "<2M",  "<5M",
                                                              "<10M", "<20M", "<60M", ">=1H"};
    static constexpr std::array<const char*, 8> creation_limits{"-",   "<10M", "<30M", "<1H",
                                                                "<2H", "<5H",  "<10H", ">=10H"};
    if (month != 0) {
        char text[24];
        std::snprintf(text, sizeof text, "DONE %u-%02u", 1970 + (month - 1) / 12,
                      (month - 1) % 12 + 1);
        add(text);
    }
    if (tape != 0) {
        char text[24];
        std::snprintf(text, sizeof text, "TAPE ANIM%02u", tape);
        add(text);
    }
    if (copies != 0) {
        add("COPIES " + std::string(copies == 7 ? ">=7" : std::to_string(copies)));
    }
    if (length != 0) {
        add("LENGTH " + std::string(length == 127 ? ">=" : "<=") + std::to_string(length * 5) +
            "S");
    }
    if (output != 0) {
        add(std::string("CPU OUT ") + output_limits[output]);
    }
    if (creation != 0) {
        add(std::string("CPU ALL ") + creation_limits[creation]);
    }
    return out;
}

// "A.B" for a UPIC row, ".B" for a standalone UPIC, the name alone otherwise.
std::string row_name(IndexId index, const IndexRow& row) {
    if (index == IndexId::upic && row.kind == 0x01) {
        return row.name + "." + row.name2;
    }
    if (index == IndexId::seqfs && !row.name2.empty()) {
        return row.name + "." + row.name2;
    }
    return row.name;
}

// The pack on drive 0 of an installation of its own, its volume mounted in the dataset
// services, and the libraries on it.
class PackSession {
public:
    PackSession(const std::string& path, bool writable)
        : m_path(path),
          m_machine(std::make_unique<emu::Installation>(
              animation_installation(), emu::HostBindings{.printer_paper = &m_paper,
                                                           .console_paper = &m_typewriter,
                                                           .console_keyboard = nullptr})) {
        m_machine->disk(0).mount(dev::CkdImage::open(
            path, writable ? dev::CkdImage::Access::read_write : dev::CkdImage::Access::read_only));
        try {
            m_services.mount(0);
        } catch (const emu::InputError& error) {
            throw emu::InputError("pack " + path + " holds no OS/360 volume (" + error.what() +
                                  "): run m44 pack init");
        }
        m_volser = m_services.volumes().at(0);
    }
    ~PackSession() {
        m_libraries.close();
        if (dev::CkdImage* pack = m_machine->disk(0).pack();
            pack != nullptr && !pack->read_only()) {
            pack->sync();
        }
    }
    PackSession(const PackSession&) = delete;
    PackSession& operator=(const PackSession&) = delete;

    // Opens the libraries; a pack with none of the eight indexes is told to be formatted.
    void open_libraries() {
        bool any = false;
        for (const IndexId index : anim::all_indexes) {
            try {
                m_services.close(m_services.open(anim::index_dsname(index)));
                any = true;
            } catch (const emu::InputError&) {
                // not there
            }
        }
        if (!any) {
            throw emu::InputError("PACK " + m_path +
                                  " HOLDS NO ANIMATION LIBRARIES: RUN m44 lib format");
        }
        m_libraries.open();
    }

    anim::Libraries& libraries() { return m_libraries; }
    const std::string& volser() const { return m_volser; }
    emu::Ticks now() { return m_machine->supervisor().now(); }

private:
    std::string m_path;
    std::ostringstream m_paper;
    std::ostringstream m_typewriter;
    std::unique_ptr<emu::Installation> m_machine;
    emu::DatasetServices m_services{*m_machine};
    anim::Libraries m_libraries{*m_machine, m_services, 0};
    std::string m_volser;
};

// --- format ----------------------------------------------------------------------------------

int format(Args args) {
    const Options options(args, {}, {});
    const std::vector<std::string>& words = options.words(1, "PACK");
    PackSession pack(words[0], true);
    const emu::Ticks start = pack.now();
    pack.libraries().format();
    const emu::Ticks took = pack.now() - start;
    std::cout << "m44 lib: the animation libraries formatted on volume " << pack.volser() << " ("
              << words[0] << "):\n";
    for (const IndexId index : anim::all_indexes) {
        std::cout << "  " << anim::index_dsname(index) << "\n";
    }
    for (const LibraryId library : every_library) {
        std::cout << "  " << anim::library_dsname(library) << "\n";
    }
    std::cout << "FORMATTED IN " << ms_text(took) << " OF EMULATED TIME\n";
    return exit_ok;
}

// --- ls --------------------------------------------------------------------------------------

// Where the row's item is, or that it is on tape; the flags column.
std::string where_text(const IndexRow& row) {
    return row.on_tape() ? "TAPE" : addr_text(row.addr);
}
std::string flags_text(const IndexRow& row) {
    return row.on_tape() ? tape_text(row) : "-";
}

std::string count_text(std::uint32_t n) {
    return std::to_string(n);
}

// UPIC.LIB (FMT3).
void list_upic(const std::vector<IndexRow>& rows, const std::string& dsname, std::ostream& out) {
    out << "UPIC.LIB LIST (FMT3), " << dsname << "\n";
    Columns table({"ROW", "NAME", "KIND", "#PTS", "#HINGES", "#FRAMES", "REFS", "LEN",
                   "ADDR BLK/OFF", "FLAGS"},
                  "RLLRRRRRRL");
    for (const IndexRow& row : rows) {
        const bool set = row.kind == 0x02;
        // FMT2's count (layouts.md section 2): NU - 1 - (HA - HU), from H NU, HU, NA, HA.
        const int points = spec_h(row, 0) - 1 - (spec_h(row, 6) - spec_h(row, 2));
        table.add({count_text(row.row), row_name(IndexId::upic, row), set ? "FRAME SET" : "UPIC",
                   set ? "-" : std::to_string(points), set ? "-" : count_text(spec_h(row, 2)),
                   set ? count_text(spec_h(row, 0)) : "-", count_text(row.refs),
                   count_text(row.len), where_text(row), flags_text(row)});
    }
    table.print(out);
}

// SPIC.LIB (FMT7).
void list_spic(const std::vector<IndexRow>& rows, const std::string& dsname, std::ostream& out) {
    out << "SPIC.LIB LIST (FMT7), " << dsname << "\n";
    Columns table({"ROW", "NAME", "KIND", "#ROWS", "#NODES", "#FRAMES", "REFS", "LEN",
                   "ADDR BLK/OFF", "FLAGS"},
                  "RLLRRRRRRL");
    for (const IndexRow& row : rows) {
        const bool set = row.kind == 0x02;
        table.add({count_text(row.row), row.name, set ? "FRAME SET" : "SPIC",
                   set ? "-" : count_text(spec_h(row, 0)), set ? "-" : count_text(spec_h(row, 2)),
                   set ? count_text(spec_h(row, 0)) : "-", count_text(row.refs),
                   count_text(row.len), where_text(row), flags_text(row)});
    }
    table.print(out);
}

// SEQ.LIB (FMT11).
void list_seq(const std::vector<IndexRow>& rows, const std::string& dsname, std::ostream& out) {
    out << "SEQ.LIB LIST (FMT11), " << dsname << "\n";
    Columns table({"ROW", "NAME", "TYPE", "#FRAMES", "REFS", "ROWS", "ADDR BLK/ROW", "FLAGS"},
                  "RLLRRRRL");
    for (const IndexRow& row : rows) {
        // ADDR is the entry's first row in ANIM.SEQ.LIB (layouts.md section 11).
        const std::string at = std::to_string(row.addr / anim::seq_rows_per_block) + "/" +
                               std::to_string(row.addr % anim::seq_rows_per_block);
        table.add({count_text(row.row), row.name,
                   std::string(anim::sequence_mnemonic(static_cast<anim::SequenceCode>(row.kind))),
                   count_text(spec_h(row, 0)), count_text(row.refs), count_text(row.len),
                   row.on_tape() ? "TAPE" : at, flags_text(row)});
    }
    table.print(out);
}

// ANGT.LIB.
void list_angt(const std::vector<IndexRow>& rows, const std::string& dsname, std::ostream& out) {
    out << "ANGT.LIB LIST, " << dsname << "\n";
    Columns table({"ROW", "NAME", "#ROWS", "#KEYS", "REFS", "LEN", "ADDR BLK/OFF", "FLAGS"},
                  "RLRRRRRL");
    for (const IndexRow& row : rows) {
        table.add({count_text(row.row), row.name, count_text(spec_h(row, 0)),
                   count_text(spec_h(row, 2)), count_text(row.refs), count_text(row.len),
                   where_text(row), flags_text(row)});
    }
    table.print(out);
}

// the control curves.
void list_cc(const std::vector<IndexRow>& rows, const std::string& dsname, std::ostream& out) {
    out << "CONTROL CURVES (TCC.LIB, RSCC.LIB), " << dsname << "\n";
    Columns table(
        {"ROW", "NAME", "KIND", "#PTS", "LIBRARY", "REFS", "LEN", "ADDR BLK/OFF", "FLAGS"},
        "RLLRLRRRL");
    static constexpr std::array<const char*, 5> kinds{"?", "TCC", "ACC", "RCC", "SCC"};
    for (const IndexRow& row : rows) {
        const bool path = row.kind == 0x01 || row.kind == 0x02;
        table.add({count_text(row.row), row.name, kinds.at(row.kind <= 4 ? row.kind : 0),
                   count_text(spec_h(row, 0)), path ? "TCC.LIB" : "RSCC.LIB", count_text(row.refs),
                   count_text(row.len), where_text(row), flags_text(row)});
    }
    table.print(out);
}

// SCN.LIB (FMT15).
void list_scn(const std::vector<IndexRow>& rows, const std::string& dsname, std::ostream& out) {
    out << "SCN.LIB DATA (FMT15), " << dsname << "\n";
    Columns table(
        {"ROW", "NAME", "#ACTS", "#CAMS", "ACT BLK/OFF", "CIT BLK/OFF", "REFS", "FLAGS", "CODES"},
        "RLRRRRRLL");
    for (const IndexRow& row : rows) {
        // ADDR: the activity table in ACT.LIB; the LEN field: the camera table in CIT.LIB.
        table.add({count_text(row.row), row.name, count_text(spec_h(row, 0)),
                   count_text(spec_h(row, 2)), addr_text(row.addr), addr_text(row.len),
                   count_text(row.refs), flags_text(row),
                   codes_text(anim::get_f(std::span(row.specific).subspan(4, 4)))});
    }
    table.print(out);
}

// FLM.LIB (FMT20); false when a film's table could not be read for its scene names.
bool list_flm(const std::vector<IndexRow>& rows, const std::string& dsname,
              anim::Libraries& libraries, std::unique_ptr<lib::ScratchCore>& scratch,
              std::ostream& out) {
    bool readable = true;
    out << "FLM.LIB NAMES (FMT20), " << dsname << "\n";
    Columns table(
        {"ROW", "NAME", "#SCENES", "#FRAMES", "REFS", "LEN", "ADDR BLK/OFF", "FLAGS", "CODES"},
        "RLRRRRRLL");
    for (const IndexRow& row : rows) {
        // FMT20 shows the SCENES CONTAINED in each film: its table is read from SCNT.LIB.
        std::string note;
        if (!row.on_tape()) {
            try {
                if (!scratch) {
                    scratch = std::make_unique<lib::ScratchCore>();
                }
                const auto scenes =
                    scratch->film_scenes(row.name, libraries.fetch(IndexId::flm, row.name));
                note = "SCENES CONTAINED:";
                for (const std::string& scene : scenes) {
                    note += " " + scene;
                }
            } catch (const std::exception& error) {
                note = std::string("SCENES CONTAINED: CANNOT BE READ: ") + error.what();
                readable = false;
            }
        }
        table.add({count_text(row.row), row.name, count_text(spec_h(row, 0)),
                   count_text(spec_h(row, 2)), count_text(row.refs), count_text(row.len),
                   where_text(row), flags_text(row),
                   codes_text(anim::get_f(std::span(row.specific).subspan(4, 4)))},
                  note);
    }
    table.print(out);
    return readable;
}

// the frame sets.
void list_seqfs(const std::vector<IndexRow>& rows, const std::string& dsname, std::ostream& out) {
    out << "FRAME SETS, " << dsname << "\n";
    Columns table({"ROW", "NAME", "BASE SPIC", "KIND", "#FRAMES", "REFS", "LEN", "ITEM", "FLAGS"},
                  "RLLLRRRLL");
    for (const IndexRow& row : rows) {
        // ADDR is the row of the item in UPIC.INDEX (kind 1) or SPIC.INDEX (kind 2).
        const bool structured = row.kind == 0x02;
        table.add(
            {count_text(row.row), row.name, row.name2.empty() ? "-" : row.name2,
             structured ? "S" : "U", count_text(spec_h(row, 0)), count_text(row.refs),
             count_text(row.len),
             std::string(structured ? "SPIC" : "UPIC") + ".INDEX ROW " + std::to_string(row.addr),
             flags_text(row)});
    }
    table.print(out);
}

// One index as its screen lists it. Returns false when a film's table could not be read for
// its scene names (the listing goes on; the command then exits 1).
bool list_index(anim::Libraries& libraries, std::unique_ptr<lib::ScratchCore>& scratch,
                IndexId index, std::ostream& out) {
    const std::vector<IndexRow> rows = libraries.list(index);
    const std::string dsname = anim::index_dsname(index);
    bool readable = true;
    switch (index) {
    case IndexId::upic:
        list_upic(rows, dsname, out);
        break;
    case IndexId::spic:
        list_spic(rows, dsname, out);
        break;
    case IndexId::seq:
        list_seq(rows, dsname, out);
        break;
    case IndexId::angt:
        list_angt(rows, dsname, out);
        break;
    case IndexId::cc:
        list_cc(rows, dsname, out);
        break;
    case IndexId::scn:
        list_scn(rows, dsname, out);
        break;
    case IndexId::flm:
        readable = list_flm(rows, dsname, libraries, scratch, out);
        break;
    case IndexId::seqfs:
        list_seqfs(rows, dsname, out);
        break;
    }
    out << (rows.empty() ? std::string("NO ITEMS") : std::to_string(rows.size()) + " ITEM(S)")
        << "\n";
    return readable;
}

int list(Args args) {
    const Options options(args, {}, {});
    // PACK, and one LIBRARY if you like.
    const std::vector<std::string>& words =
        options.words(options.words().size() < 2 ? 1 : 2, "PACK");
    std::vector<IndexId> indexes;
    if (words.size() == 2) {
        indexes.push_back(library_of(words[1]));
    } else {
        for (const LibraryWord& w : library_words) {
            indexes.push_back(w.index);
        }
    }
    PackSession pack(words[0], false);
    pack.open_libraries();
    const anim::LibraryCounters before = pack.libraries().counters();
    const emu::Ticks start = pack.now();
    std::unique_ptr<lib::ScratchCore> scratch;
    bool readable = true;
    std::cout << "ANIMATION LIBRARIES ON VOLUME " << pack.volser() << " (" << words[0] << ")\n";
    for (const IndexId index : indexes) {
        std::cout << "\n";
        readable = list_index(pack.libraries(), scratch, index, std::cout) && readable;
    }
    const anim::LibraryCounters& after = pack.libraries().counters();
    std::cout << "\nLISTED IN " << ms_text(pack.now() - start)
              << " OF EMULATED TIME: " << after.index_blocks_read - before.index_blocks_read
              << " INDEX BLOCK(S) READ, " << after.library_blocks_read - before.library_blocks_read
              << " LIBRARY BLOCK(S) READ\n";
    return readable ? exit_ok : exit_failure;
}

// --- dump ------------------------------------------------------------------------------------

struct Target {
    std::string name;
    std::string name2;
    bool name2_given = false;
};

// NAME, NAME.B or .B: the B part only where the index has a NAME2 (a UPIC's B; a frame set's
// base SPIC).
Target parse_target(IndexId index, const std::string& text) {
    const std::size_t dot = text.find('.');
    if (dot == std::string::npos) {
        return {text, {}, false};
    }
    if (index != IndexId::upic && index != IndexId::seqfs) {
        throw emu::InputError("'" + text + "': a " + anim::index_short_name(index) +
                              " name has no .B part");
    }
    Target target{text.substr(0, dot), text.substr(dot + 1), true};
    if (target.name2.empty() || target.name2.find('.') != std::string::npos) {
        throw emu::InputError("'" + text + "': give NAME, NAME.B or .B");
    }
    return target;
}

// The row named. Without a .B part the row with NAME2 blank is taken, or else the only row of
// that NAME; several are refused, naming them.
IndexRow resolve(anim::Libraries& libraries, IndexId index, const Target& target) {
    const std::string dsname = anim::index_dsname(index);
    if (auto row = libraries.find(index, target.name, target.name2)) {
        return *row;
    }
    if (!target.name2_given && (index == IndexId::upic || index == IndexId::seqfs)) {
        std::vector<IndexRow> same;
        for (const IndexRow& row : libraries.list(index)) {
            if (row.name == target.name) {
                same.push_back(row);
            }
        }
        if (same.size() == 1) {
            return same.front();
        }
        if (same.size() > 1) {
            std::string names;
            for (const IndexRow& row : same) {
                names += (names.empty() ? "" : ", ") + row_name(index, row);
            }
            throw emu::InputError(std::string(anim::index_item_word(index)) + " " + target.name +
                                  " is ambiguous in " + dsname + ": give one of " + names);
        }
    }
    throw emu::InputError(anim::item_text(anim::ItemRef{index, target.name, target.name2}) +
                          " is not in " + dsname);
}

std::string kind_text(IndexId index, std::uint8_t kind) {
    switch (index) {
    case IndexId::upic:
        return kind == 0x01 ? "UPIC" : kind == 0x02 ? "FRAME SET (UNSTRUCTURED)" : "?";
    case IndexId::spic:
        return kind == 0x01 ? "SPIC" : kind == 0x02 ? "FRAME SET (STRUCTURED)" : "?";
    case IndexId::seq:
        return std::string(anim::sequence_mnemonic(static_cast<anim::SequenceCode>(kind)));
    case IndexId::angt:
        return "ANGLE TABLE";
    case IndexId::cc: {
        static constexpr std::array<const char*, 5> kinds{"?", "TCC", "ACC", "RCC", "SCC"};
        return kinds.at(kind <= 4 ? kind : 0);
    }
    case IndexId::scn:
        return "SCENE";
    case IndexId::flm:
        return "FILM";
    case IndexId::seqfs:
        return kind == 0x01 ? "UNSTRUCTURED" : kind == 0x02 ? "STRUCTURED" : "?";
    }
    return "?";
}

LibraryId item_library(IndexId index, std::uint8_t kind) {
    switch (index) {
    case IndexId::upic:
        return LibraryId::upic;
    case IndexId::spic:
        return LibraryId::spic;
    case IndexId::angt:
        return LibraryId::angt;
    case IndexId::cc:
        return kind == 0x03 || kind == 0x04 ? LibraryId::rscc : LibraryId::tcc;
    case IndexId::flm:
        return LibraryId::scnt;
    case IndexId::seq:
        return LibraryId::seq;
    case IndexId::scn:
        return LibraryId::act;
    case IndexId::seqfs:
        break;
    }
    return kind == 0x02 ? LibraryId::spic : LibraryId::upic;
}

// "BLOCK 3 OFFSET 120 OF ANIM.UPIC.LIB (BLOCKS 3-4)": an item of len bytes at addr.
std::string stream_place(std::uint32_t addr, std::uint32_t len, LibraryId library) {
    const anim::LibraryAddress at = anim::LibraryAddress::of(addr);
    const std::uint64_t last =
        len == 0 ? at.block : at.block + (std::uint64_t{at.offset} + len - 1) / anim::block_bytes;
    return "BLOCK " + std::to_string(at.block) + " OFFSET " + std::to_string(at.offset) + " OF " +
           anim::library_dsname(library) + " (BLOCK" +
           (last == at.block ? " " + std::to_string(at.block)
                             : "S " + std::to_string(at.block) + "-" + std::to_string(last)) +
           ")";
}

// The 32-byte row of section 11, field by field.
// What bytes 24-31 of an index row hold, by index.
std::string specific_text(IndexId index, const IndexRow& row) {
    const std::uint32_t codes = anim::get_f(std::span(row.specific).subspan(4, 4));
    std::string meaning;
    switch (index) {
    case IndexId::upic:
    case IndexId::spic:
        if (row.kind == 0x02) {
            meaning = "NF " + std::to_string(spec_h(row, 0));
        } else if (index == IndexId::upic) {
            meaning = "NU " + std::to_string(spec_h(row, 0)) + ", HU " +
                      std::to_string(spec_h(row, 2)) + ", NA " + std::to_string(spec_h(row, 4)) +
                      ", HA " + std::to_string(spec_h(row, 6));
        } else {
            meaning = "NU " + std::to_string(spec_h(row, 0)) + ", UPIC NODES " +
                      std::to_string(spec_h(row, 2)) + ", NA " + std::to_string(spec_h(row, 4));
        }
        break;
    case IndexId::seq:
        meaning = "FRAMES " + std::to_string(spec_h(row, 0));
        break;
    case IndexId::angt:
        meaning =
            "NU " + std::to_string(spec_h(row, 0)) + ", NKU " + std::to_string(spec_h(row, 2));
        break;
    case IndexId::cc:
        meaning =
            std::string(row.kind <= 2 ? "POINTS " : "VALUES ") + std::to_string(spec_h(row, 0));
        break;
    case IndexId::scn:
        meaning = "ACTIVITY ROWS " + std::to_string(spec_h(row, 0)) + ", CAMERA ROWS " +
                  std::to_string(spec_h(row, 2)) + ", CODES " + codes_text(codes);
        break;
    case IndexId::flm:
        meaning = "SCENES " + std::to_string(spec_h(row, 0)) + ", FRAMES " +
                  std::to_string(spec_h(row, 2)) + ", CODES " + codes_text(codes);
        break;
    case IndexId::seqfs:
        meaning = "NF " + std::to_string(spec_h(row, 0));
        break;
    }
    return meaning;
}

void print_row(anim::Libraries& libraries, IndexId index, const IndexRow& row, std::ostream& out) {
    const bool frame_set = (index == IndexId::upic || index == IndexId::spic) && row.kind == 0x02;
    out << anim::index_dsname(index) << " ROW " << row.row << ": "
        << (frame_set ? "FRAME SET " + row.name
                      : anim::item_text(anim::ItemRef{index, row.name, row.name2}))
        << "\n";
    out << "  NAME      " << (row.name.empty() ? "(blank)" : row.name) << "\n";
    out << "  NAME2     " << (row.name2.empty() ? "(blank)" : row.name2) << "\n";
    out << "  KIND      " << hex2(row.kind) << " " << kind_text(index, row.kind) << "\n";
    out << "  FLAGS     " << hex2(row.flags) << (row.on_tape() ? " " + tape_text(row) : "") << "\n";
    out << "  REFS      " << row.refs;
    if (row.refs > 0) {
        // R-S7: who depends on it, from ANIM.XREF.
        std::string users;
        for (const anim::ItemRef& user :
             libraries.dependants(anim::ItemRef{index, row.name, row.name2})) {
            users += (users.empty() ? "" : ", ") + anim::item_text(user);
        }
        out << ", USED BY " << (users.empty() ? "(none named in ANIM.XREF)" : users);
    }
    out << "\n";
    out << "  ADDR      " << emu::hex_constant(row.addr, 8) << " ";
    if (row.on_tape()) {
        out << "TAPE ANIM" << (row.addr >> 16 < 10 ? "0" : "") << (row.addr >> 16) << " FILE "
            << (row.addr & 0xFFFF) << "\n";
    } else if (index == IndexId::seq) {
        out << "ROW " << row.addr << " OF ANIM.SEQ.LIB (BLOCK "
            << row.addr / anim::seq_rows_per_block << ", ROW "
            << row.addr % anim::seq_rows_per_block << " IN IT)\n";
    } else if (index == IndexId::seqfs) {
        out << "ROW " << row.addr << " OF "
            << anim::index_dsname(row.kind == 0x02 ? IndexId::spic : IndexId::upic) << "\n";
    } else if (index == IndexId::scn) {
        out << stream_place(row.addr, 8 + 52U * spec_h(row, 0), LibraryId::act)
            << ", THE ACTIVITY TABLE\n";
    } else {
        out << stream_place(row.addr, row.len, item_library(index, row.kind)) << "\n";
    }
    if (index == IndexId::scn) {
        out << "  LEN       " << emu::hex_constant(row.len, 8) << " "
            << stream_place(row.len, 8 + 52U * spec_h(row, 2), LibraryId::cit)
            << ", THE CAMERA TABLE\n";
    } else {
        out << "  LEN       " << row.len << (index == IndexId::seq ? " ROW(S)" : " BYTES") << "\n";
    }
    out << "  BYTES 24-31 X'" << emu::hex(row.specific) << "' " << specific_text(index, row)
        << "\n";
}

int dump(Args args) {
    const Options options(args, {}, {});
    const std::vector<std::string>& words = options.words(3, "PACK, LIBRARY and NAME");
    const IndexId index = library_of(words[1]);
    const Target target = parse_target(index, words[2]);
    PackSession pack(words[0], false);
    pack.open_libraries();
    anim::Libraries& libraries = pack.libraries();
    const anim::LibraryCounters before = libraries.counters();
    const emu::Ticks start = pack.now();
    const IndexRow row = resolve(libraries, index, target);
    print_row(libraries, index, row, std::cout);
    lib::RawItem item{.library = static_cast<lib::LibraryName>(index),
                      .kind = row.kind,
                      .name = row.name,
                      .name2 = row.name2};
    std::cout << "\n";
    if (index == IndexId::seq) {
        for (const anim::Bytes& r : libraries.fetch_sequence(row.name)) {
            item.bytes.insert(item.bytes.end(), r.begin(), r.end());
        }
        std::cout << "ENTRY: " << row.len << " ROW(S) OF 20 BYTES FROM ANIM.SEQ.LIB BLOCK "
                  << row.addr / anim::seq_rows_per_block << "\n";
        lib::hex_dump(item.bytes, std::cout);
    } else if (index == IndexId::scn) {
        anim::SceneTables tables = libraries.fetch_scene(row.name);
        item.bytes = std::move(tables.activities);
        item.second = std::move(tables.cameras);
        std::cout << "ACTIVITY TABLE: " << item.bytes.size() << " BYTES\n";
        lib::hex_dump(item.bytes, std::cout);
        std::cout << "\nCAMERA TABLE: " << item.second.size() << " BYTES\n";
        lib::hex_dump(item.second, std::cout);
    } else {
        IndexRow at = row;
        if (index == IndexId::seqfs) {
            // The frame set's item row in its picture index, which ADDR names by number.
            const IndexId picture = row.kind == 0x02 ? IndexId::spic : IndexId::upic;
            for (const IndexRow& r : libraries.list(picture)) {
                if (r.row == row.addr) {
                    at = r;
                }
            }
            if (at.row != row.addr) {
                throw emu::InputError(std::string(anim::index_dsname(index)) + " row " +
                                      std::to_string(row.row) + ": ADDR field names row " +
                                      std::to_string(row.addr) + " of " +
                                      anim::index_dsname(picture) + ", which is not in use");
            }
            print_row(libraries, picture, at, std::cout);
            std::cout << "\n";
        }
        item.bytes = libraries.fetch(index, row.name, row.name2);
        std::cout << "ITEM: " << item.bytes.size() << " BYTES AT "
                  << stream_place(at.addr, at.len, item_library(index, row.kind)) << "\n";
        lib::hex_dump(item.bytes, std::cout);
    }
    const anim::LibraryCounters& after = libraries.counters();
    std::cout << "READ IN " << ms_text(pack.now() - start)
              << " OF EMULATED TIME: " << after.index_blocks_read - before.index_blocks_read
              << " INDEX BLOCK(S), " << after.library_blocks_read - before.library_blocks_read
              << " LIBRARY BLOCK(S)\n";
    // Decoded in full before anything is printed: a refused item shows no half decoding.
    std::ostringstream fields;
    lib::ScratchCore scratch;
    scratch.decode(item, fields);
    std::cout << "\n" << fields.str();
    return exit_ok;
}

constexpr std::string_view library_note =
    "LIBRARY is UPIC, SPIC, SEQ, ANGT, CC, SCN, FLM or SEQFS; ls lists them all by default.\n"
    "NAME.B names a UPIC A.B (.B a standalone UPIC) or a frame set and its base SPIC.";

constexpr Command verbs[] = {
    {.name = "lib format",
     .synopsis = "lib format PACK",
     .summary = "allocate the animation libraries and their indexes on the pack's volume",
     .run = format},
    {.name = "lib ls",
     .synopsis = "lib ls PACK [LIBRARY]",
     .summary = "list the libraries' indexes as the 2250's library screens do, with the emulated\n"
                "time the listing took",
     .run = list,
     .notes = library_note},
    {.name = "lib dump",
     .synopsis = "lib dump PACK LIBRARY NAME[.B]",
     .summary = "dump one item: its index row, its bytes in hex and EBCDIC, and its fields\n"
                "decoded row by row",
     .run = dump,
     .notes = library_note},
    {.name = "lib load",
     .synopsis = "lib load PACK DECK [--replace] [--core-map PNG] [--listing FILE]",
     .summary =
         "load a card deck of items (the batch input) through the 2540 into the libraries,\n"
         "the listing on the 1403 (or in FILE); --replace files items over ones of the same\n"
         "name; --core-map draws the core map after the load",
     .run = lib_load},
};

constexpr Command command_line{
    .name = "lib",
    .summary = "the librarian's view of the animation libraries on a 2314 pack: allocate them,\n"
               "list their indexes as the 2250 screens do, dump one item decoded, load a card\n"
               "deck of items (the batch input) with its core map",
    .verbs = verbs,
    .notes = library_note,
};

} // namespace

const Command& lib_command_line() {
    return command_line;
}

int lib_command(Args args) {
    return dispatch(command_line, args);
}

} // namespace front::cli
