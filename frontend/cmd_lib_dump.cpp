// `m44 lib dump`, the pictures: the hex dump, the scratch installation whose array area items
// are loaded into, and the decoders of docs/layouts.md section 2 (the UPIC array: R-U1-R-U3,
// the row map pivot / hinges / free hinge slots / flesh, the intensity codes), section 3 (the
// SPIC array: R-S1-R-S4, N FN SN HFN BN, KIND and AREF), section 4 (the angle table: R-A1,
// R-A2) and section 6 (frame sets). The tables (sections 5, 7-10) are in cmd_lib_tables.cpp.
// Every item is loaded through its view's load(), which checks every field before anything is
// written; the lines printed are then read back from emulated core through the view.
#include "animsys/core/angle_table.h"
#include "animsys/core/frame_set.h"
#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"
#include "emulator/hfp/hfp.h"
#include "emulator/text/ebcdic.h"
#include "frontend/cmd_lib.h"
#include "frontend/cmd_lib_decode.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace front::cli::lib {

// --- the pieces every decoder uses -----------------------------------------------------------

Columns::Columns(std::vector<std::string> headers, std::string align)
    : m_headers(std::move(headers)), m_align(std::move(align)) {}

void Columns::add(std::vector<std::string> cells, std::string note) {
    m_rows.push_back(std::move(cells));
    m_notes.push_back(std::move(note));
}

void Columns::print(std::ostream& out) const {
    std::vector<std::size_t> widths;
    for (const auto& h : m_headers) {
        widths.push_back(h.size());
    }
    for (const auto& row : m_rows) {
        for (std::size_t i = 0; i < row.size() && i < widths.size(); ++i) {
            widths[i] = std::max(widths[i], row[i].size());
        }
    }
    auto line = [&](const std::vector<std::string>& cells) {
        std::string text;
        for (std::size_t i = 0; i < cells.size() && i < widths.size(); ++i) {
            const std::string pad(widths[i] - cells[i].size(), ' ');
            text += (i > 0 ? "  " : "") + (m_align.at(i) == 'R' ? pad + cells[i] : cells[i] + pad);
        }
        while (!text.empty() && text.back() == ' ') {
            text.pop_back();
        }
        out << text << "\n";
    };
    line(m_headers);
    for (std::size_t r = 0; r < m_rows.size(); ++r) {
        line(m_rows[r]);
        if (!m_notes[r].empty()) {
            out << "      " << m_notes[r] << "\n";
        }
    }
}

void hex_dump(std::span<const std::uint8_t> bytes, std::ostream& out) {
    for (std::size_t at = 0; at < bytes.size(); at += 16) {
        char text[32];
        std::snprintf(text, sizeof text, "%06zu ", at);
        std::string line = text;
        std::string chars;
        for (std::size_t i = 0; i < 16; ++i) {
            if (i % 4 == 0) {
                line += ' ';
            }
            if (at + i < bytes.size()) {
                const std::uint8_t b = bytes[at + i];
                line += emu::hex(b, 2);
                const auto c = static_cast<unsigned char>(emu::ebcdic_to_ascii(b));
                chars += c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '.';
            } else {
                line += "  ";
            }
        }
        out << line << "  *" << chars << "*\n";
    }
}

std::string e_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

namespace {

// An E field as it sits in core: two halfwords where the 10-byte rows leave it on a halfword
// boundary (layouts.md section 0, "Alignment").
double core_e(const anim::ArrayArea& area, std::uint32_t address) {
    const emu::CoreStorage& core = area.storage();
    const std::uint32_t bits =
        (std::uint32_t{core.load_u16(address)} << 16) | core.load_u16(address + 2);
    return emu::from_hfp_short(bits);
}

// --- section 2: the UPIC array ---------------------------------------------------------------

// What the I halfword of a row means for its role (layouts.md section 2, "Intensity values").
std::string intensity_meaning(int row, int first_flesh, bool hinge, int intensity) {
    if (hinge) {
        return intensity == 1 ? "SHOWN" : "NOT SHOWN";
    }
    if (row == first_flesh) {
        return "BEAM OFF (FIRST FLESH POINT)";
    }
    if (intensity == 0) {
        return "BEAM OFF";
    }
    return intensity == 1 ? "BEAM ON" : "BEAM ON (I RESERVED, DRAWN AS 1)";
}

void print_upic(anim::ArrayArea& area, const anim::UpicArray& upic, std::ostream& out) {
    const int na = upic.rows_allowed();
    const int nu = upic.rows_used();
    const int ha = upic.hinges_allowed();
    const int hu = upic.hinges_used();
    out << "HEADER  NA " << na << "  NU " << nu << "  HA " << ha << "  HU " << hu << "  HALFWORD 5 "
        << area.storage().load_u16(upic.row_address(1) + 8) << "\n";
    out << "POINTS " << upic.point_count() << " OF " << upic.points_allowed() << " ALLOWED, HINGES "
        << hu << " OF " << ha << ", FLESH POINTS " << upic.flesh_count() << "\n";
    Columns table({"ROW", "ROLE", "X", "Y", "I", "MEANING"}, "RLRRRL");
    for (int row = 2; row <= nu; ++row) {
        if (row > hu + 1 && row <= ha + 1) {
            // A free hinge slot: all zero (checked by load), never drawn; point() refuses it.
            const std::uint32_t at = upic.row_address(row);
            table.add({num(row), "FREE HINGE SLOT", e_text(core_e(area, at)),
                       e_text(core_e(area, at + 4)), num(area.storage().load_u16(at + 8)),
                       "NOT DRAWN"});
            continue;
        }
        const anim::UpicPoint p = upic.point(row);
        const bool hinge = row <= ha + 1;
        const std::string role = row == anim::UpicArray::pivot_row ? "PIVOT"
                                 : hinge                           ? "HINGE (ATTACHMENT)"
                                                                   : "FLESH";
        table.add({num(row), role, e_text(p.x), e_text(p.y), num(p.intensity),
                   intensity_meaning(row, upic.first_flesh_row(), hinge, p.intensity)});
    }
    table.print(out);
}

void decode_upic(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    const anim::UpicArray upic = anim::UpicArray::load(area, item.name, item.name2, item.bytes);
    const Loaded guard(area, upic.handle());
    out << "UPIC " << item.name << "." << item.name2 << " (docs/layouts.md section 2)\n";
    print_upic(area, upic, out);
}

// --- section 3: the SPIC array ---------------------------------------------------------------

const char* row_kind_word(anim::SpicRowKind kind) {
    switch (kind) {
    case anim::SpicRowKind::upic:
        return "UPIC";
    case anim::SpicRowKind::label:
        return "LABEL";
    case anim::SpicRowKind::prefix:
        return "PREFIX";
    case anim::SpicRowKind::frame_set:
        return "FRAME-SET UPIC";
    case anim::SpicRowKind::free:
        return "FREE";
    }
    return "?";
}

bool upic_node(anim::SpicRowKind kind) {
    return kind == anim::SpicRowKind::upic || kind == anim::SpicRowKind::frame_set;
}

// The rows, then the tree they make (pre-order from row 2, a label written *NAME as fig 3.6a
// shows it). Returns the B names of the KIND X'03' nodes in ascending row order.
std::vector<std::string> print_spic(anim::ArrayArea& area, const anim::SpicArray& spic,
                                    std::ostream& out) {
    out << "HEADER  NA " << spic.rows_allowed() << "  NU " << spic.rows_used() << "  CP "
        << spic.continuation() << "\n";
    Columns table({"ROW", "KIND", "N", "FN", "SN", "HFN", "BN", "AREF", "UPIC A.B"}, "RLLRRRRRL");
    std::vector<std::string> frame_set_nodes;
    for (int row = 2; row <= spic.last_row(); ++row) {
        const anim::SpicNode n = spic.node(row);
        const int aref = area.storage().load_u8(spic.row_address(row) + 15);
        const std::string pic = upic_node(n.kind) ? n.a_name + "." + n.name : "-";
        if (n.kind == anim::SpicRowKind::frame_set) {
            frame_set_nodes.push_back(n.name);
        }
        table.add({num(row), row_kind_word(n.kind), n.name.empty() ? "(blank)" : n.name,
                   num(n.father), num(n.son), num(n.hinge), num(n.brother), num(aref), pic});
    }
    table.print(out);
    const std::vector<anim::SpicNode> tree = spic.nodes();
    if (!tree.empty()) {
        out << "TREE (PRINCIPAL NODE FIRST; HFN IS THE FATHER'S HINGE ROW)\n";
        std::map<int, int> depth;
        for (const anim::SpicNode& n : tree) {
            const int d = n.father == 0 ? 0 : depth[n.father] + 1;
            depth[n.row] = d;
            std::string line(2 + 2 * static_cast<std::size_t>(d), ' ');
            line += n.kind == anim::SpicRowKind::label ? "*" + n.name : n.a_name + "." + n.name;
            if (n.hinge != 0) {
                line += " (HFN " + num(n.hinge) + ")";
            }
            out << line << "\n";
        }
    }
    return frame_set_nodes;
}

void decode_spic(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    const anim::SpicArray spic = anim::SpicArray::load(area, item.name, item.bytes);
    const Loaded guard(area, spic.handle());
    out << "SPIC " << item.name << " (docs/layouts.md section 3)\n";
    print_spic(area, spic, out);
}

// --- section 4: the angle table --------------------------------------------------------------

const char* angle_kind_word(anim::AngleRowKind kind) {
    switch (kind) {
    case anim::AngleRowKind::segment:
        return "SEGMENT";
    case anim::AngleRowKind::xaxis:
        return "XAXIS (DX)";
    case anim::AngleRowKind::yaxis:
        return "YAXIS (DY)";
    case anim::AngleRowKind::rotate:
        return "ROTATE (DTHETA)";
    case anim::AngleRowKind::scale:
        return "SCALE (S)";
    }
    return "?";
}

void decode_angle_table(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    const anim::AngleTable table = anim::AngleTable::load(area, item.name, item.bytes);
    const Loaded guard(area, table.handle());
    out << "ANGLE TABLE " << item.name << " (docs/layouts.md section 4)\n";
    out << "HEADER  NA " << table.rows_allowed() << "  NU " << table.rows_used() << "  NKA "
        << table.key_frames_allowed() << "  NKU " << table.key_frames_used() << "  ROW WIDTH "
        << table.row_width() << "\n";
    out << "V(K): SEGMENT AND ROTATE IN DEGREES, XAXIS AND YAXIS IN INCHES, SCALE A FACTOR\n";
    std::vector<std::string> headers{"ROW", "NAME", "RKIND", "STATE"};
    std::string align = "RLLL";
    const int keys = table.key_frames_used();
    for (int k = 1; k <= keys; ++k) {
        headers.push_back("V(" + num(k) + ")");
        align += 'R';
    }
    Columns rows(headers, align);
    for (int r = 1; r <= table.rows_used(); ++r) {
        const anim::AngleRowKind kind = table.row_kind(r);
        std::vector<std::string> cells{num(r), table.name(r), angle_kind_word(kind),
                                       kind != anim::AngleRowKind::segment ? "-"
                                       : table.free_hinges(r)              ? "FREE"
                                                                           : "LOCKED"};
        for (int k = 1; k <= keys; ++k) {
            cells.push_back(e_text(table.value(r, k)));
        }
        rows.add(cells);
    }
    rows.print(out);
}

// --- section 6: frame sets -------------------------------------------------------------------

std::uint32_t be16(std::span<const std::uint8_t> bytes, std::size_t at) {
    return (std::uint32_t{bytes[at]} << 8) | bytes[at + 1];
}

// A UPIC array of a frame: loaded, printed, freed (frames' UPICs share names frame to frame).
std::uint32_t frame_upic(anim::ArrayArea& area, const std::string& set, const std::string& b,
                         std::span<const std::uint8_t> bytes, std::ostream& out) {
    const std::uint32_t length = be16(bytes, 2) * anim::upic_row_bytes;
    const anim::UpicArray upic = anim::UpicArray::load(area, set, b, bytes.subspan(0, length));
    const Loaded guard(area, upic.handle());
    print_upic(area, upic, out);
    return length;
}

void decode_frame_set(anim::ArrayArea& area, const RawItem& item, std::ostream& out) {
    const std::span<const std::uint8_t> bytes = item.bytes;
    anim::FrameSetDirectory::check_item(item.name, bytes);
    const std::uint32_t nf = be16(bytes, 0);
    const anim::FrameSetDirectory directory =
        anim::FrameSetDirectory::load(area, item.name, bytes.subspan(0, 8 + 4 * nf));
    const Loaded directory_guard(area, directory.handle());
    const bool structured = directory.kind() == anim::FrameSetKind::structured;
    out << "FRAME SET " << item.name << " (docs/layouts.md section 6)\n";
    out << "DIRECTORY  NF " << directory.frame_count() << "  KIND "
        << static_cast<int>(directory.kind()) << (structured ? " STRUCTURED" : " UNSTRUCTURED")
        << "  LEN " << directory.item_length() << "\n";
    Columns frames({"FRAME", "OFF", "LENGTH"}, "RRR");
    for (int k = 1; k <= directory.frame_count(); ++k) {
        frames.add({num(k), num(directory.frame_offset(k)), num(directory.frame_length(k))});
    }
    frames.print(out);
    std::vector<std::string> shared;
    if (structured) {
        out << "\nSHARED TREE: " << directory.tree_length() << " BYTES AT OFFSET "
            << directory.tree_offset() << "\n";
        const anim::SpicArray tree = anim::SpicArray::load(
            area, item.name, bytes.subspan(directory.tree_offset(), directory.tree_length()));
        const Loaded guard(area, tree.handle());
        shared = print_spic(area, tree, out);
    }
    for (int k = 1; k <= directory.frame_count(); ++k) {
        auto frame = bytes.subspan(directory.frame_offset(k), directory.frame_length(k));
        out << "\nFRAME " << k << "\n";
        if (!structured) {
            frame_upic(area, item.name, {}, frame, out);
            continue;
        }
        const anim::FrameHeader header{static_cast<std::uint16_t>(be16(frame, 0)),
                                       static_cast<std::uint16_t>(be16(frame, 2))};
        out << "FRAME HEADER  TREE " << header.tree
            << (header.tree == 0 ? " (THE SHARED TREE)" : " (ITS OWN TREE FOLLOWS)") << "  NUP "
            << header.nup << "\n";
        std::uint32_t at = 4;
        std::vector<std::string> nodes = shared;
        if (header.tree == 1) {
            const std::uint32_t length = be16(frame, at + 2) * anim::spic_row_bytes;
            const anim::SpicArray own =
                anim::SpicArray::load(area, item.name, frame.subspan(at, length));
            const Loaded guard(area, own.handle());
            out << "ITS OWN TREE\n";
            nodes = print_spic(area, own, out);
            at += length;
        }
        for (std::size_t u = 0; u < nodes.size(); ++u) {
            out << "UPIC " << u + 1 << " OF " << nodes.size() << ": " << item.name << "."
                << nodes[u] << "\n";
            at += frame_upic(area, item.name, nodes[u], frame.subspan(at), out);
        }
    }
}

} // namespace

// --- the scratch installation ----------------------------------------------------------------

struct ScratchCore::Machine {
    std::ostringstream paper;
    std::ostringstream typewriter;
    emu::Installation installation{animation_installation(),
                                   emu::HostBindings{.printer_paper = &paper,
                                                     .console_paper = &typewriter,
                                                     .console_keyboard = nullptr}};
    anim::ArrayArea area{installation.supervisor()};
};

ScratchCore::ScratchCore() : m_machine(std::make_unique<Machine>()) {}
ScratchCore::~ScratchCore() = default;

void ScratchCore::decode(const RawItem& item, std::ostream& out) {
    anim::ArrayArea& area = m_machine->area;
    switch (item.library) {
    case LibraryName::upic:
        if (item.kind == 0x02) {
            decode_frame_set(area, item, out);
        } else {
            decode_upic(area, item, out);
        }
        return;
    case LibraryName::spic:
        if (item.kind == 0x02) {
            decode_frame_set(area, item, out);
        } else {
            decode_spic(area, item, out);
        }
        return;
    case LibraryName::seqfs:
        decode_frame_set(area, item, out);
        return;
    case LibraryName::angt:
        decode_angle_table(area, item, out);
        return;
    case LibraryName::seq:
    case LibraryName::scn:
    case LibraryName::cc:
    case LibraryName::flm:
        decode_table(area, item, out);
        return;
    }
}

std::vector<std::string> ScratchCore::film_scenes(const std::string& film,
                                                  std::span<const std::uint8_t> bytes) {
    return film_scene_names(m_machine->area, film, bytes);
}

} // namespace front::cli::lib
