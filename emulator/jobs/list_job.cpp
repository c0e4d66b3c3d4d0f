// The demonstration job: list a card deck on the 1403; see list_job.h.
#include "emulator/jobs/list_job.h"

#include "emulator/core/time_text.h"
#include "emulator/supervisor/channel_program.h"
#include "emulator/text/ebcdic.h"

#include <cstdio>
#include <stdexcept>

namespace emu {

namespace {

// The LIST segment: 768 bytes of code (the stand-in) followed by its data areas. The offsets
// are the program's own layout (reconstructed: a listing program of this kind assembles to well
// under 1K on a 360).
constexpr std::uint32_t segment_bytes = 1'152; // 768 of code, then its data areas
constexpr std::uint32_t card_buffer_0 = 768;
constexpr std::uint32_t card_buffer_1 = 848;
constexpr std::uint32_t number_field = 928; // "  0001  "
constexpr std::uint32_t heading_line = 936; // up to 132 bytes
constexpr std::uint32_t ccw_list = 1'072;   // 8 CCWs
constexpr std::uint32_t number_bytes = 8;
constexpr std::uint32_t heading_bytes = 132;

constexpr std::uint8_t read_card = 0x02;
constexpr std::uint8_t write_space_1 = 0x09;
constexpr std::uint8_t write_space_2 = 0x11;
constexpr std::uint8_t skip_to_channel_1_now = 0x8B;

// What the program does per card besides its I/O: four divisions by ten to make the card number
// (the base Model 44 has no UNPK, so CVD's packed result could not be printed), the stores of
// the digits, the CCW set-up and the loop (reconstructed instruction counts).
constexpr std::array<OpCount, 8> per_card_profile{{{Op::D, 4},
                                                   {Op::STC, 4},
                                                   {Op::LA, 6},
                                                   {Op::L, 6},
                                                   {Op::ST, 6},
                                                   {Op::BCT, 4},
                                                   {Op::CH, 2},
                                                   {Op::BC_taken, 3}}};
constexpr std::array<OpCount, 4> per_page_profile{
    {{Op::L, 8}, {Op::ST, 8}, {Op::D, 2}, {Op::BC_taken, 2}}};

void put_text(CoreStorage& storage, std::uint32_t address, std::uint32_t width,
              const std::string& text) {
    std::string padded = text.substr(0, width);
    padded.resize(width, ' ');
    const auto bytes = latin1_to_ebcdic(padded);
    storage.store_bytes(address, bytes);
}

void check(const IoResult& result, const char* what) {
    if (!result.ok() && !result.unit_exception()) {
        throw std::runtime_error(std::string("list job: ") + what + ": " + result.describe());
    }
}

std::string ms(Ticks ns) {
    return ms_text(ns) + " ms";
}

// The cards read into two buffers in turn, each listed while the next is read; a heading on
// each page.
void list_cards(Installation& m, std::uint32_t base, const std::string& deck_name,
                ListJobReport& report) {
    Supervisor& s = m.supervisor();
    CoreStorage& core = m.storage();
    const DeviceAddresses& a = m.config().addresses;

    auto new_page = [&] {
        ++report.pages;
        s.charge(per_page_profile);
        put_text(core, base + heading_line, heading_bytes,
                 "M44 CARD LIST   DECK " + deck_name + "   PAGE " + std::to_string(report.pages));
        ChannelProgramWriter program(core, base + ccw_list, 64);
        program.add(skip_to_channel_1_now, base + heading_line, Ccw::chain_command, 1);
        program.add(write_space_2, base + heading_line, Ccw::suppress_length, heading_bytes);
        check(s.execute(a.printer, base + ccw_list), "heading on the 1403");
    };
    auto start_read = [&](std::uint32_t buffer) {
        ChannelProgramWriter program(core, base + ccw_list + 48, 16);
        program.add(read_card, base + buffer, 0, 80);
        return s.start_io(a.reader, base + ccw_list + 48);
    };

    new_page();
    std::uint32_t buffers[2] = {card_buffer_0, card_buffer_1};
    int current = 0;
    IoResult read = s.wait(start_read(buffers[current]));
    check(read, "read on the 2540");
    while (!read.unit_exception()) {
        ++report.cards;
        s.charge(per_card_profile);
        char number[16];
        std::snprintf(number, sizeof number, "  %04llu  ",
                      static_cast<unsigned long long>(report.cards));
        put_text(core, base + number_field, number_bytes, number);
        // The line: the card number, then the card, gathered by data chaining.
        ChannelProgramWriter program(core, base + ccw_list, 32);
        program.add(write_space_1, base + number_field, Ccw::chain_data, number_bytes);
        program.add(write_space_1, base + buffers[current], Ccw::suppress_length, 80);
        const IoRequestId print = s.start_io(a.printer, base + ccw_list);
        // While the line prints, the next card is read into the other buffer.
        current = 1 - current;
        const IoRequestId next = start_read(buffers[current]);
        read = s.wait(next);
        check(read, "read on the 2540");
        const IoResult printed = s.wait(print);
        check(printed, "line on the 1403");
        if (printed.unit_exception() && !read.unit_exception()) {
            new_page(); // channel 12 passed: the form is full
        }
    }
}

} // namespace

std::string ListJobReport::text() const {
    char line[160];
    std::string out = "list job report (emulated time)\n";
    auto add = [&](const char* name, const std::string& value) {
        std::snprintf(line, sizeof line, "  %-36s %s\n", name, value.c_str());
        out += line;
    };
    add("cards read", std::to_string(cards));
    add("lines printed (with headings)", std::to_string(lines));
    add("pages", std::to_string(pages));
    add("LIST segment load (overlay)", ms(segment_load_ns));
    add("console messages (1052)", ms(console_ns));
    add("listing, first read to last line", ms(listing_ns));
    if (cards > 0) {
        add("per card, heading included", ms(listing_ns / cards));
    }
    add("whole job", ms(elapsed_ns));
    add("CPU time (Model 44 cost model)",
        ms(cpu_ns) + ", " + std::to_string(instructions) + " instructions");
    add("I/O requests / interruptions / CCWs", std::to_string(io_requests) + " / " +
                                                   std::to_string(interruptions) + " / " +
                                                   std::to_string(ccws));
    return out;
}

ListJobReport run_list_job(Installation& m, std::string_view deck_text,
                           const std::string& deck_name) {
    return run_list_job(m, dev::parse_deck(deck_text, deck_name), deck_name);
}

ListJobReport run_list_job(Installation& m, const std::vector<dev::CardImage>& deck,
                           const std::string& deck_name) {
    Supervisor& s = m.supervisor();
    ListJobReport report;
    const Ticks job_start = s.now();
    const Ticks cpu_start = s.cpu().total_ns();
    const std::uint64_t instructions_start = s.cpu().instructions();
    const auto counters_start = s.counters();
    const std::uint64_t ccws_start = m.channel(0).counters().ccws_executed;
    const std::uint64_t lines_start = m.printer().lines_printed();

    OverlaySupervisor& overlays = m.overlays();
    const auto declared = overlays.find("LIST");
    const SegmentId segment =
        declared ? *declared
                 : overlays.declare("LIST", card_buffer_0, segment_bytes - card_buffer_0);
    report.segment_load_ns = overlays.enter(segment);
    const std::uint32_t base = overlays.place(segment).origin;

    Ticks before = s.now();
    s.write_console("M44 LIST JOB STARTED: " + deck_name + ", " + std::to_string(deck.size()) +
                    " CARDS");
    report.console_ns += s.now() - before;

    m.reader().load_cards(deck);
    const Ticks listing_start = s.now();
    list_cards(m, base, deck_name, report);
    report.listing_ns = s.now() - listing_start;

    before = s.now();
    s.write_console("M44 LIST JOB ENDED: " + std::to_string(report.cards) + " CARDS LISTED");
    report.console_ns += s.now() - before;

    report.lines = m.printer().lines_printed() - lines_start;
    report.elapsed_ns = s.now() - job_start;
    report.cpu_ns = s.cpu().total_ns() - cpu_start;
    report.instructions = s.cpu().instructions() - instructions_start;
    report.io_requests = s.counters().io_requests - counters_start.io_requests;
    report.interruptions = s.counters().interruptions_taken - counters_start.interruptions_taken;
    report.ccws = m.channel(0).counters().ccws_executed - ccws_start;
    return report;
}

} // namespace emu
