// The core-budget study's figures (`m44 study overlays`, frontend/cmd_study.cpp) and the ways
// they are shown: a table of fixed columns for the terminal, the same table in Markdown, and a
// chart written as SVG text by hand (no plotting library), so that the same figures give the
// same bytes.
#pragma once

#include "emulator/core/ticks.h"

#include <cstdint>
#include <string>
#include <vector>

namespace front::cli {

// One overlay area the main job was run at.
struct StudyRow {
    std::uint32_t overlay_bytes = 0;
    // The installation refused the area at configuration (the message m44 run prints), or the
    // job ran and failed: then the figures below are not filled in.
    std::string refused;
    std::string failed;
    std::vector<std::uint64_t> loads; // per segment, in StudySetup::segments order, this job's
    std::uint64_t total_loads = 0;
    emu::Ticks load_ns = 0;             // the job report's segment_load_ns
    emu::Ticks elapsed_ns = 0;          // the job report's elapsed_ns
    std::uint32_t array_bytes = 0;      // the core map's array area length
    std::uint32_t array_high_water = 0; // the most of it the job had in use
    bool ran() const { return refused.empty() && failed.empty(); }
};

// What every row shares: the structure, the machine and the command that was run.
struct StudySetup {
    std::string command;               // "m44 study overlays --no-film"
    std::vector<std::string> segments; // the root first, then the segments
    std::vector<std::uint32_t> segment_bytes;
    std::string longest_path;      // "SEQ > PLAY"
    std::uint32_t smallest = 0;    // the longest path, rounded up to 8
    std::uint32_t apart = 0;       // every segment (the root apart) side by side
    std::uint32_t link_edited = 0; // the area the program is link-edited for
    std::uint32_t step = 0;        // between the sizes
    std::uint32_t storage = 0;     // bytes of core
    std::uint32_t resident = 0;    // the resident region
    bool film = true;
};

// The table as the terminal shows it: a header line, then a line a row.
std::string study_table_header(const StudySetup& setup);
std::string study_table_line(const StudySetup& setup, const StudyRow& row);
// The same in Markdown, with a title and what was run.
std::string study_markdown(const StudySetup& setup, const std::vector<StudyRow>& rows);
// The chart: overlay area across; loads by segment (bars) and their emulated time (a line)
// above; the core left for arrays and the arrays' high-water mark below.
std::string study_svg(const StudySetup& setup, const std::vector<StudyRow>& rows);

} // namespace front::cli
