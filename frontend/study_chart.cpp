// The core-budget study's table and chart; see study_chart.h. The chart is plain SVG text with
// integer coordinates, so it is the same bytes for the same figures on every host.
#include "frontend/study_chart.h"

#include "emulator/core/time_text.h"

#include <algorithm>
#include <array>
#include <optional>

namespace front::cli {

namespace {

std::string pad_left(const std::string& text, std::size_t width) {
    return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

std::size_t segment_width(const std::string& name) {
    return std::max<std::size_t>(name.size(), 4) + 1;
}

// 23040 -> "23,040": the chart's labels (the tables keep plain numbers, to be read by tools).
std::string grouped(std::uint64_t n) {
    std::string digits = std::to_string(n);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) {
            out += ',';
        }
        out += digits[i];
    }
    return out;
}

std::string xml_text(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '&':
            out += "&amp;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

// An axis from 0 to `top` in ticks of `step`: step is 1, 2 or 5 times a power of ten, and the
// axis leaves at least a tenth of headroom above the largest value, so nothing touches the top.
struct Scale {
    std::uint64_t top = 1;
    std::uint64_t step = 1;
};

Scale nice_scale(std::uint64_t largest) {
    const std::uint64_t want = largest + std::max<std::uint64_t>(largest / 10, 1);
    for (std::uint64_t power = 1;; power *= 10) {
        for (const std::uint64_t m : {1, 2, 5}) {
            const std::uint64_t step = m * power;
            if (step * 6 >= want) {
                return Scale{(want + step - 1) / step * step, step};
            }
        }
    }
}

// The segments' colours, in structure order (the root first); from a palette a colour-blind
// reader can tell apart (Okabe and Ito), repeated if there are more segments.
constexpr std::array<const char*, 8> segment_colours{"#999999", "#E69F00", "#56B4E9", "#009E73",
                                                     "#F0E442", "#0072B2", "#D55E00", "#CC79A7"};

// The chart's frame: the panels share the x axis, a slot a row.
constexpr int width = 960;
constexpr int height = 684;
constexpr int left = 100;
constexpr int right = 860;
constexpr int top_a = 118;
constexpr int bottom_a = 328;
constexpr int top_b = 424;
constexpr int bottom_b = 612;

// Elements as text, attributes in a fixed order.
class Svg {
public:
    void line(int x1, int y1, int x2, int y2, const std::string& style) {
        m_out += "<line x1=\"" + n(x1) + "\" y1=\"" + n(y1) + "\" x2=\"" + n(x2) + "\" y2=\"" +
                 n(y2) + "\" " + style + "/>\n";
    }
    void rect(int x, int y, int w, int h, const std::string& style) {
        m_out += "<rect x=\"" + n(x) + "\" y=\"" + n(y) + "\" width=\"" + n(w) + "\" height=\"" +
                 n(h) + "\" " + style + "/>\n";
    }
    void circle(int x, int y, int r, const std::string& style) {
        m_out +=
            "<circle cx=\"" + n(x) + "\" cy=\"" + n(y) + "\" r=\"" + n(r) + "\" " + style + "/>\n";
    }
    // anchor: start, middle or end; extra: more attributes, each after a blank.
    void text(int x, int y, const std::string& anchor, int size, const std::string& body,
              const std::string& extra = "") {
        m_out += "<text x=\"" + n(x) + "\" y=\"" + n(y) + "\" text-anchor=\"" + anchor +
                 "\" font-size=\"" + n(size) + "\"" + extra + ">" + xml_text(body) + "</text>\n";
    }
    void polyline(const std::vector<std::pair<int, int>>& points, const std::string& style) {
        std::string p;
        for (const auto& [x, y] : points) {
            p += (p.empty() ? "" : " ") + n(x) + "," + n(y);
        }
        m_out += "<polyline points=\"" + p + "\" fill=\"none\" " + style + "/>\n";
    }
    std::string m_out;

private:
    static std::string n(int value) { return std::to_string(value); }
};

// A value on an axis from 0 (at bottom) to scale.top (at top).
int y_of(std::uint64_t value, const Scale& scale, int top, int bottom) {
    return bottom - static_cast<int>(value * static_cast<std::uint64_t>(bottom - top) / scale.top);
}

void y_axis(Svg& svg, const Scale& scale, int top, int bottom, int x, bool on_right,
            std::uint64_t unit, const std::string& suffix, bool grid) {
    for (std::uint64_t v = 0; v <= scale.top; v += scale.step) {
        const int y = y_of(v, scale, top, bottom);
        if (grid) {
            svg.line(left, y, right, y, "stroke=\"#dddddd\" stroke-width=\"1\"");
        }
        svg.line(x, y, on_right ? x + 5 : x - 5, y, "stroke=\"#000000\" stroke-width=\"1\"");
        svg.text(on_right ? x + 8 : x - 8, y + 4, on_right ? "start" : "end", 11,
                 grouped(v / unit) + suffix);
    }
    svg.line(x, top, x, bottom, "stroke=\"#000000\" stroke-width=\"1\"");
}

} // namespace

std::string study_table_header(const StudySetup& setup) {
    std::string out = pad_left("OVERLAY", 8);
    for (const std::string& name : setup.segments) {
        out += pad_left(name, segment_width(name));
    }
    return out + pad_left("LOADS", 7) + pad_left("LOAD MS", 11) + pad_left("JOB MS", 12) +
           pad_left("ARRAY AREA", 12) + pad_left("ARRAYS AT MOST", 16) + "\n";
}

std::string study_table_line(const StudySetup& setup, const StudyRow& row) {
    std::string out = pad_left(std::to_string(row.overlay_bytes), 8);
    if (!row.refused.empty()) {
        return out + "  refused: " + row.refused + "\n";
    }
    if (!row.failed.empty()) {
        return out + "  failed: " + row.failed + "\n";
    }
    for (std::size_t i = 0; i < setup.segments.size(); ++i) {
        out += pad_left(std::to_string(row.loads.at(i)), segment_width(setup.segments[i]));
    }
    return out + pad_left(std::to_string(row.total_loads), 7) +
           pad_left(emu::ms_text(row.load_ns), 11) + pad_left(emu::ms_text(row.elapsed_ns), 12) +
           pad_left(std::to_string(row.array_bytes), 12) +
           pad_left(std::to_string(row.array_high_water), 16) + "\n";
}

std::string study_markdown(const StudySetup& setup, const std::vector<StudyRow>& rows) {
    std::string out = "# The main job at every overlay area\n\n";
    out += "`" + setup.command + "`: the main job (`m44 run` on its embedded deck" +
           std::string(setup.film ? "" : ", without the FILM pass") + ") on " +
           std::to_string(setup.storage) + " bytes of core, the resident region " +
           std::to_string(setup.resident) + " bytes, at overlay areas from the longest path (" +
           setup.longest_path + ", " + std::to_string(setup.smallest) + " bytes) upward in " +
           std::to_string(setup.step) +
           "-byte steps, to one step past room for every segment apart (" +
           std::to_string(setup.apart) + " bytes). Segment sizes:";
    for (std::size_t i = 0; i < setup.segments.size(); ++i) {
        out += std::string(i == 0 ? " " : ", ") + setup.segments[i] + " " +
               std::to_string(setup.segment_bytes[i]) + (i == 0 ? " (the resident root)" : "");
    }
    out += ". Loads are counted per segment during the job; times are emulated.\n\n";
    out += "| overlay area (bytes) |";
    for (const std::string& name : setup.segments) {
        out += " " + name + " |";
    }
    out += " loads | load time (ms) | whole job (ms) | core for arrays (bytes) | arrays at most "
           "(bytes) |\n|---:|";
    for (std::size_t i = 0; i < setup.segments.size() + 5; ++i) {
        out += "---:|";
    }
    out += "\n";
    for (const StudyRow& row : rows) {
        out += "| " + std::to_string(row.overlay_bytes) + " |";
        if (!row.ran()) {
            out += " " +
                   (row.refused.empty() ? "failed: " + row.failed : "refused: " + row.refused) +
                   " |";
            for (std::size_t i = 1; i < setup.segments.size() + 5; ++i) {
                out += " |";
            }
            out += "\n";
            continue;
        }
        for (const std::uint64_t n : row.loads) {
            out += " " + std::to_string(n) + " |";
        }
        out += " " + std::to_string(row.total_loads) + " | " + emu::ms_text(row.load_ns) + " | " +
               emu::ms_text(row.elapsed_ns) + " | " + std::to_string(row.array_bytes) + " | " +
               std::to_string(row.array_high_water) + " |\n";
    }
    return out;
}

std::string study_svg(const StudySetup& setup, const std::vector<StudyRow>& rows) {
    Svg svg;
    const int n = static_cast<int>(rows.size());
    const int plot = right - left;
    auto x_of = [&](int i) { return left + (2 * i + 1) * plot / (2 * std::max(n, 1)); };
    const int bar = std::max(plot / std::max(n, 1) * 3 / 5, 4);

    std::uint64_t most_loads = 0;
    emu::Ticks most_load_ns = 0;
    std::uint32_t most_bytes = 0;
    for (const StudyRow& row : rows) {
        most_loads = std::max(most_loads, row.total_loads);
        most_load_ns = std::max(most_load_ns, row.load_ns);
        most_bytes = std::max(most_bytes, row.array_bytes);
    }
    // The loads' axis has half as much again above the tallest bar, so that the time line
    // (whose own axis leaves a tenth) runs above the bars and their labels.
    const Scale loads_scale = nice_scale(most_loads + most_loads / 2);
    // Load time on the right axis, in whole milliseconds' steps.
    const Scale ms_scale = [&] {
        Scale s = nice_scale((static_cast<std::uint64_t>(most_load_ns) + 999'999) / 1'000'000);
        return Scale{s.top * 1'000'000, s.step * 1'000'000};
    }();
    const Scale bytes_scale = [&] {
        Scale s = nice_scale((most_bytes + 1023) / 1024);
        return Scale{s.top * 1024, s.step * 1024};
    }();

    svg.m_out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
                 "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
                 std::to_string(width) + " " + std::to_string(height) +
                 "\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\">\n";
    svg.rect(0, 0, width, height, "fill=\"#ffffff\"");
    svg.text(width / 2, 26, "middle", 17,
             "The main job (m44 run) at every overlay area: segment loads and core left for arrays",
             " font-weight=\"bold\"");
    svg.text(width / 2, 46, "middle", 12,
             std::to_string(setup.storage / 1024) + "K of core, resident region " +
                 grouped(setup.resident) + " bytes, " +
                 (setup.film ? "FILM pass on" : "FILM pass off") +
                 "; the embedded MAN and WOMAN deck; emulated time (" + setup.command + ")");

    // Panel A: loads by segment, stacked, and their time.
    svg.text(left, top_a - 40, "start", 13,
             "Overlay loads during the job, by segment (bars, left axis), and the emulated time "
             "they took (line, right axis)",
             " font-weight=\"bold\"");
    int lx = left;
    for (std::size_t s = 0; s < setup.segments.size(); ++s) {
        svg.rect(lx, top_a - 26, 10, 10,
                 std::string("fill=\"") + segment_colours[s % segment_colours.size()] + "\"");
        svg.text(lx + 14, top_a - 17, "start", 11, setup.segments[s]);
        lx += 26 + static_cast<int>(setup.segments[s].size()) * 8;
    }
    svg.line(lx + 4, top_a - 15, lx + 28, top_a - 15, "stroke=\"#000000\" stroke-width=\"2\"");
    svg.circle(lx + 16, top_a - 15, 3, "fill=\"#000000\"");
    svg.text(lx + 34, top_a - 11, "start", 11, "load time");
    y_axis(svg, loads_scale, top_a, bottom_a, left, false, 1, "", true);
    y_axis(svg, ms_scale, top_a, bottom_a, right, true, 1'000'000, "", false);
    svg.text(24, (top_a + bottom_a) / 2, "middle", 12, "segment loads (count)",
             " transform=\"rotate(-90 24 " + std::to_string((top_a + bottom_a) / 2) + ")\"");
    svg.text(width - 20, (top_a + bottom_a) / 2, "middle", 12, "load time (ms, emulated)",
             " transform=\"rotate(90 " + std::to_string(width - 20) + " " +
                 std::to_string((top_a + bottom_a) / 2) + ")\"");
    std::vector<std::pair<int, int>> time_line;
    for (int i = 0; i < n; ++i) {
        const StudyRow& row = rows[static_cast<std::size_t>(i)];
        const int x = x_of(i);
        if (!row.ran()) {
            // Refused (or failed): a cross where the bars would stand.
            for (const auto& [t, b] : {std::pair{top_a, bottom_a}, std::pair{top_b, bottom_b}}) {
                const int mid = (t + b) / 2;
                svg.line(x - 9, mid - 9, x + 9, mid + 9, "stroke=\"#CC0000\" stroke-width=\"3\"");
                svg.line(x - 9, mid + 9, x + 9, mid - 9, "stroke=\"#CC0000\" stroke-width=\"3\"");
                svg.text(x, mid + 26, "middle", 10, row.refused.empty() ? "failed" : "refused",
                         " fill=\"#CC0000\"");
            }
            continue;
        }
        std::uint64_t below = 0;
        for (std::size_t s = 0; s < row.loads.size(); ++s) {
            if (row.loads[s] == 0) {
                continue;
            }
            const int y0 = y_of(below, loads_scale, top_a, bottom_a);
            const int y1 = y_of(below + row.loads[s], loads_scale, top_a, bottom_a);
            svg.rect(x - bar / 2, y1, bar, y0 - y1,
                     std::string("fill=\"") + segment_colours[s % segment_colours.size()] +
                         "\" stroke=\"#ffffff\" stroke-width=\"1\"");
            below += row.loads[s];
        }
        svg.text(x, y_of(below, loads_scale, top_a, bottom_a) - 4, "middle", 10,
                 std::to_string(row.total_loads));
        time_line.emplace_back(
            x, y_of(static_cast<std::uint64_t>(row.load_ns), ms_scale, top_a, bottom_a));
    }
    svg.polyline(time_line, "stroke=\"#000000\" stroke-width=\"2\"");
    if (!time_line.empty()) {
        const auto first =
            std::find_if(rows.begin(), rows.end(), [](const StudyRow& r) { return r.ran(); });
        svg.text(time_line.front().first, time_line.front().second - 8, "start", 10,
                 emu::ms_text(first->load_ns) + " ms");
    }
    for (const auto& [x, y] : time_line) {
        svg.circle(x, y, 3, "fill=\"#000000\"");
    }
    svg.line(left, bottom_a, right, bottom_a, "stroke=\"#000000\" stroke-width=\"1\"");

    // Panel B: the array area and the most of it in use.
    svg.text(left, top_b - 36, "start", 13,
             "Core left for arrays (the array area) and the most of it the job had in use",
             " font-weight=\"bold\"");
    svg.line(left, top_b - 18, left + 24, top_b - 18, "stroke=\"#0072B2\" stroke-width=\"2\"");
    svg.text(left + 30, top_b - 14, "start", 11, "core for arrays (the array area's length)");
    svg.line(left + 300, top_b - 18, left + 324, top_b - 18,
             "stroke=\"#D55E00\" stroke-width=\"2\" stroke-dasharray=\"6,3\"");
    svg.text(left + 330, top_b - 14, "start", 11, "arrays at most (its high-water mark)");
    y_axis(svg, bytes_scale, top_b, bottom_b, left, false, 1024, "K", true);
    svg.text(24, (top_b + bottom_b) / 2, "middle", 12, "bytes (K = 1,024)",
             " transform=\"rotate(-90 24 " + std::to_string((top_b + bottom_b) / 2) + ")\"");
    std::vector<std::pair<int, int>> area_line;
    std::vector<std::pair<int, int>> used_line;
    for (int i = 0; i < n; ++i) {
        const StudyRow& row = rows[static_cast<std::size_t>(i)];
        if (row.ran()) {
            area_line.emplace_back(x_of(i), y_of(row.array_bytes, bytes_scale, top_b, bottom_b));
            used_line.emplace_back(x_of(i),
                                   y_of(row.array_high_water, bytes_scale, top_b, bottom_b));
        }
    }
    svg.polyline(area_line, "stroke=\"#0072B2\" stroke-width=\"2\"");
    svg.polyline(used_line, "stroke=\"#D55E00\" stroke-width=\"2\" stroke-dasharray=\"6,3\"");
    for (std::size_t k = 0; k < area_line.size(); ++k) {
        svg.circle(area_line[k].first, area_line[k].second, 3, "fill=\"#0072B2\"");
        svg.circle(used_line[k].first, used_line[k].second, 3, "fill=\"#D55E00\"");
    }
    // The first and last figures written out, so the slope can be read without the table.
    const auto ran_rows = [&] {
        std::vector<std::size_t> ids;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (rows[i].ran()) {
                ids.push_back(i);
            }
        }
        return ids;
    }();
    if (!ran_rows.empty()) {
        for (const std::size_t i : {ran_rows.front(), ran_rows.back()}) {
            const StudyRow& row = rows[i];
            const int x = x_of(static_cast<int>(i));
            svg.text(x, y_of(row.array_bytes, bytes_scale, top_b, bottom_b) - 8, "middle", 10,
                     grouped(row.array_bytes), " fill=\"#0072B2\"");
            svg.text(x, y_of(row.array_high_water, bytes_scale, top_b, bottom_b) - 8, "middle", 10,
                     grouped(row.array_high_water), " fill=\"#D55E00\"");
        }
    }
    // Why the job did not run, once, naming the first area where it did not.
    const auto first_failed =
        std::find_if(rows.begin(), rows.end(), [](const StudyRow& r) { return !r.failed.empty(); });
    if (first_failed != rows.end()) {
        const bool no_room = first_failed->failed.find("no room") != std::string::npos;
        // At the top of the panel, right-aligned, clear of the lines below it.
        svg.text(right - 4, top_b + 14, "end", 10,
                 no_room ? "from " + grouped(first_failed->overlay_bytes) +
                               " bytes the job fails: no room left in the resident region"
                         : "from " + grouped(first_failed->overlay_bytes) +
                               " bytes the job fails (the table says why)",
                 " fill=\"#CC0000\"");
    }
    svg.line(left, bottom_b, right, bottom_b, "stroke=\"#000000\" stroke-width=\"1\"");

    // The shared x axis: every size ticked and labelled, and the sizes that mean something.
    for (int i = 0; i < n; ++i) {
        const int x = x_of(i);
        svg.line(x, bottom_a, x, bottom_a + 4, "stroke=\"#000000\" stroke-width=\"1\"");
        svg.line(x, bottom_b, x, bottom_b + 4, "stroke=\"#000000\" stroke-width=\"1\"");
        svg.text(x, bottom_b + 17, "middle", 10,
                 grouped(rows[static_cast<std::size_t>(i)].overlay_bytes));
    }
    svg.text((left + right) / 2, bottom_b + 40, "middle", 12,
             "overlay area (bytes), in " + grouped(setup.step) + "-byte steps" +
                 (setup.step == 2048 ? " (the storage-key block)" : ""));
    // The area the program is link-edited for, and the least with room for every segment apart,
    // where they fall between the sizes run.
    const auto x_at = [&](std::uint32_t bytes) -> std::optional<int> {
        for (int i = 0; i + 1 < n; ++i) {
            const std::uint32_t b0 = rows[static_cast<std::size_t>(i)].overlay_bytes;
            const std::uint32_t b1 = rows[static_cast<std::size_t>(i) + 1].overlay_bytes;
            if (b0 <= bytes && bytes <= b1 && b0 < b1) {
                return x_of(i) + static_cast<int>(static_cast<std::int64_t>(x_of(i + 1) - x_of(i)) *
                                                  (bytes - b0) / (b1 - b0));
            }
        }
        return std::nullopt;
    };
    const std::array<std::pair<std::uint32_t, std::string>, 2> marks{{
        {setup.link_edited, "link-edited area, " + grouped(setup.link_edited) + " bytes"},
        {setup.apart, "room for every segment apart, " + grouped(setup.apart) + " bytes"},
    }};
    for (const auto& [bytes, label] : marks) {
        const auto x = x_at(bytes);
        if (!x) {
            continue;
        }
        for (const auto& [t, b] : {std::pair{top_a, bottom_a}, std::pair{top_b, bottom_b}}) {
            svg.line(*x, t, *x, b,
                     "stroke=\"#555555\" stroke-width=\"1\" stroke-dasharray=\"4,3\"");
        }
        // A row of its own for each label, running away from the middle, so that they neither
        // meet nor leave the chart.
        const bool leftward = *x > (left + right) / 2;
        const int y = bottom_a + (bytes == setup.link_edited ? 22 : 38);
        svg.text(leftward ? *x - 4 : *x + 4, y, leftward ? "end" : "start", 10, label,
                 " fill=\"#444444\"");
    }
    svg.m_out += "</svg>\n";
    return svg.m_out;
}

} // namespace front::cli
