// The CalComp 835's off-line controller: it reads a plot tape (an AWSTAPE image written on a
// 2401 by the plotting library) block by block on its own tape transport and feeds each block
// to the same PlotEngine the on-line device runs, so the film is the same either way. Off-line
// operation is how the III FR-80 "normally operates" and what CalComp's software offered
// (docs/plotter-835.md, its opening); the transport's timing is the 2401-6's at
// 1,600 bpi (devices/tape_2400/tape_2400.h), reconstructed for the 835's own drive.
#pragma once

#include "devices/plotter_835/calcomp_835.h"
#include "devices/tape_2400/aws_tape.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dev {

class PlotController {
public:
    // Opens the plot tape read-only (emu::InputError for a bad image) at its load point.
    explicit PlotController(const std::filesystem::path& tape, Plotter835Config config = {});

    // Reads and plots the next block. False when the run is over: an END record was plotted,
    // a record was bad, or the tape ended (tape mark or end of data) without an END. In the last
    // two cases error() names the frame and the record, and the open frame is exposed as partial.
    bool step();
    // Steps to the end of the run.
    void run();

    bool finished() const { return m_finished; }
    bool ended_cleanly() const { return m_finished && !m_error; }
    const std::optional<std::string>& error() const { return m_error; }
    const std::optional<PlotFault>& fault() const { return m_fault; }

    std::vector<FilmFrame> take_frames() { return m_engine.take_frames(); }
    const PlotEngine& engine() const { return m_engine; }
    std::uint64_t blocks_read() const { return m_blocks; }
    // Emulated time of the run: the tape transport's and the plotting, one after the other
    // (the controller reads a block into its buffer, then plots it).
    emu::Ticks tape_ns() const { return m_tape_ns; }
    emu::Ticks elapsed_ns() const { return m_tape_ns + m_engine.plotting_ns(); }

    // Frames the rest of the tape will expose, counted without plotting (advance-film records,
    // and a final frame when an END follows drawing), for a progress estimate. The position is
    // kept.
    std::uint32_t count_frames();

    void serialize(emu::StateArchive& archive);

private:
    AwsTape m_tape;
    PlotEngine m_engine;
    std::vector<std::uint8_t> m_block;
    std::uint64_t m_blocks = 0;
    emu::Ticks m_tape_ns = 0;
    bool m_finished = false;
    std::optional<std::string> m_error;
    std::optional<PlotFault> m_fault;
};

} // namespace dev
