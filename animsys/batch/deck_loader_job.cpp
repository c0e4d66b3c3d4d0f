// The R-I6 LOAD job as a 360 job (deck_loader.h): the cards read from the 2540 one Read CCW a
// card, the deck loaded (load_deck), the listing printed on the 1403 through the supervisor,
// with the LOAD overlay segment holding the buffers and CCWs, as emulator/jobs/list_job.cpp
// does it (IBM 2540 and 1403 component descriptions: docs/devices-unit-record.md). The
// listing's lines (StoredItem, LoadReport) are made here too.
#include "animsys/batch/deck_cards.h"
#include "animsys/batch/deck_loader.h"
#include "animsys/core/routines.h"
#include "animsys/jobs/printer_listing.h"
#include "emulator/core/error.h"
#include "emulator/core/time_text.h"
#include "emulator/supervisor/channel_program.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace anim::batch {

namespace {

std::string ms(emu::Ticks ns) {
    return emu::ms_text(ns) + " ms";
}

} // namespace

std::string StoredItem::line() const {
    char text[160];
    std::snprintf(text, sizeof text, "%-5s %-13s %6u  %-17s %-28s", kind.c_str(), name.c_str(),
                  static_cast<unsigned>(bytes), library.c_str(), where.c_str());
    std::string out = text;
    std::string r;
    for (const std::string& ref : refs) {
        r += (r.empty() ? "" : ", ") + ref;
    }
    out += "REFS " + (r.empty() ? std::string("NONE") : r);
    return out + (replaced ? " (REPLACED)" : "");
}

std::string LoadReport::listing() const {
    char text[160];
    std::snprintf(text, sizeof text, "%-5s %-13s %6s  %-17s %-28s%s\n", "KIND", "NAME", "BYTES",
                  "LIBRARY", "BLOCK/OFFSET", "REFERS TO");
    std::string out = text;
    for (const StoredItem& item : items) {
        out += item.line() + "\n";
    }
    return out;
}

std::string LoadReport::text() const {
    std::string out = listing();
    for (const std::string& note : notes) {
        out += "NOTE " + note + "\n";
    }
    char line[160];
    auto add = [&](const char* name, const std::string& value) {
        std::snprintf(line, sizeof line, "  %-40s %s\n", name, value.c_str());
        out += line;
    };
    add("items filed", std::to_string(items.size()));
    add("checking (index searches, items read)", ms(checking_ns));
    add("building in core", ms(building_ns));
    add("filing (library and index writes)", ms(filing_ns));
    add("CPU time charged (Model 44 cost model)", ms(cpu_ns));
    add("index blocks read / written",
        std::to_string(index_blocks_read) + " / " + std::to_string(index_blocks_written));
    add("library blocks read / written",
        std::to_string(library_blocks_read) + " / " + std::to_string(library_blocks_written));
    return out;
}

namespace {

constexpr std::uint8_t read_card = 0x02;

// The LOAD segment's data areas, after its code (animsys/core/routines.cpp): the card image,
// the listing line (132 bytes) and two CCWs.
constexpr std::uint32_t card_buffer = 0;
constexpr std::uint32_t line_buffer = 80;
constexpr std::uint32_t ccw_area = 216;

// What the program does per card besides its I/O: the EBCDIC image moved to the deck buffer,
// the CCW set-up and the loop (reconstructed instruction counts).
constexpr std::array<emu::OpCount, 4> per_card_profile{
    {{emu::Op::L, 22}, {emu::Op::ST, 20}, {emu::Op::LA, 3}, {emu::Op::BC_taken, 2}}};

// The columns the scan examines: the statement field; 73-80 are the deck's sequence numbers.
constexpr int scanned_columns = 72;

bool letter_or_digit(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

bool number_character(char c) {
    return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

void check_io(const emu::IoResult& result, const char* what) {
    if (!result.ok() && !result.unit_exception()) {
        throw std::runtime_error(std::string("load job: ") + what + ": " + result.describe());
    }
}

} // namespace

std::vector<Card> read_cards(emu::SystemServices& m, std::uint32_t buffer, std::uint32_t ccw) {
    const Entry called(m.supervisor(), Group::deck);
    emu::Supervisor& s = m.supervisor();
    emu::CoreStorage& core = m.storage();
    std::vector<Card> cards;
    for (;;) {
        emu::ChannelProgramWriter program(core, ccw, 8);
        program.add(read_card, buffer, 0, 80);
        const emu::IoResult read = s.execute(m.addresses().reader, ccw);
        check_io(read, "read on the 2540");
        if (read.unit_exception()) {
            return cards; // the end of the deck
        }
        s.charge(per_card_profile);
        std::array<std::uint8_t, 80> image{};
        core.load_bytes(buffer, image);
        cards.push_back(card_from_image(static_cast<int>(cards.size()) + 1, image));
    }
}

std::array<emu::OpCount, 10> deck_scan_profile(std::span<const Card> cards) {
    std::uint64_t fields = 0;
    std::uint64_t digits = 0;
    std::uint64_t keywords = 0;
    for (const Card& card : cards) {
        const std::string& t = card.text;
        const int end = std::min<int>(scanned_columns, static_cast<int>(t.size()));
        // A number is a run of digits, signs and points that does not go on a name (ZQ1 is a
        // name, not a number after ZQ); it is converted when it holds a digit.
        for (int c = 0; c < end;) {
            if (!number_character(t[c]) || (c > 0 && letter_or_digit(t[c - 1]))) {
                ++c;
                continue;
            }
            std::uint64_t run_digits = 0;
            for (; c < end && number_character(t[c]); ++c) {
                run_digits += t[c] >= '0' && t[c] <= '9' ? 1 : 0;
            }
            if (run_digits > 0 && !(c < end && letter_or_digit(t[c]))) {
                ++fields;
                digits += run_digits;
            }
        }
        const std::string word = detail::statement_word(card);
        if (!word.empty()) {
            keywords += detail::keywords_compared(word);
        }
    }
    const std::uint64_t columns = std::uint64_t{scanned_columns} * cards.size();
    return {{{emu::Op::L, columns + digits},
             {emu::Op::C, columns + 2 * keywords},
             {emu::Op::BC_not_taken, columns + 2 * fields + keywords},
             {emu::Op::BXLE, columns + digits + keywords},
             {emu::Op::LA, 2 * fields},
             {emu::Op::SR, fields},
             {emu::Op::ST, fields},
             {emu::Op::S, digits},
             {emu::Op::MH, digits},
             {emu::Op::AR, digits}}};
}

std::string LoadJobReport::text() const {
    std::string out = "load job report (emulated time)\n";
    char line[160];
    auto add = [&](const char* name, const std::string& value) {
        std::snprintf(line, sizeof line, "  %-40s %s\n", name, value.c_str());
        out += line;
    };
    add("cards read", std::to_string(cards));
    add("LOAD segment load (overlay)", ms(segment_load_ns));
    add("reading (2540)", ms(reading_ns));
    if (load) {
        out += load->text();
    } else {
        add("refused", error);
    }
    add("listing (1403), lines", ms(printing_ns) + ", " + std::to_string(lines));
    add("whole job", ms(elapsed_ns));
    add("CPU time charged, whole job", ms(cpu_ns));
    return out;
}

LoadJobReport run_load_job(emu::SystemServices& m, ArrayArea& area, Libraries& libraries,
                           const std::vector<emu::CardImage>& deck, const std::string& deck_name,
                           LoadOptions options) {
    emu::Supervisor& s = m.supervisor();
    LoadJobReport report;
    const emu::Ticks job_start = s.now();
    const emu::Ticks cpu_start = s.cpu().total_ns();
    const std::uint64_t lines_start = m.printer_lines_printed();
    emu::OverlaySupervisor& overlays = m.overlays();
    const std::optional<emu::SegmentId> load_segment = overlays.find("LOAD");
    const emu::Ticks load_ns_before = load_segment ? overlays.stats(*load_segment).load_ns : 0;
    const Entry called(area, Group::loader);

    // The call above made LOAD resident; what that took is its load time.
    report.segment_load_ns = overlays.stats(*load_segment).load_ns - load_ns_before;
    const std::uint32_t base = data_origin(overlays, "LOAD");
    s.write_console("M44 LOAD JOB STARTED: " + deck_name + ", " + std::to_string(deck.size()) +
                    " CARDS");

    m.operator_loads_reader(deck);
    const emu::Ticks t = s.now();
    const std::vector<Card> cards = read_cards(m, base + card_buffer, base + ccw_area);
    report.cards = cards.size();
    report.reading_ns = s.now() - t;

    std::vector<std::string> lines{"M44 LOAD JOB   DECK " + deck_name};
    try {
        s.charge(deck_scan_profile(cards));
        report.load = load_deck(m, area, libraries, parse_deck(cards), options);
        std::string text = report.load->listing();
        for (const std::string& note : report.load->notes) {
            text += "NOTE " + note + "\n";
        }
        for (std::string& line : lines_of(text)) {
            lines.push_back(std::move(line));
        }
        lines.push_back(std::to_string(report.load->items.size()) + " ITEMS STORED");
    } catch (const FilingStopped& e) {
        report.error = e.what();
        lines.push_back("LOAD STOPPED: " + report.error);
    } catch (const emu::InputError& e) {
        report.error = e.what();
        lines.push_back("DECK REFUSED, NOTHING STORED: " + report.error);
    }

    // The listing on the 1403: a long line goes on over more lines, indented.
    report.printing_ns = print_listing(
        m, PrinterArea{.line_buffer = base + line_buffer, .ccw_area = base + ccw_area}, lines,
        "load job");
    s.write_console("M44 LOAD JOB ENDED: " +
                    (report.load ? std::to_string(report.load->items.size()) + " ITEMS STORED"
                                 : std::string("DECK REFUSED")));
    report.lines = m.printer_lines_printed() - lines_start;
    report.elapsed_ns = s.now() - job_start;
    report.cpu_ns = s.cpu().total_ns() - cpu_start;
    return report;
}

} // namespace anim::batch
