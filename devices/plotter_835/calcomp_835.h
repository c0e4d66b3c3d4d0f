// The CalComp 835 microfilm plotter as a device of the Model 44 installation: a CRT film
// recorder whose controller takes plot records (plot_records.h) and exposes strokes onto film
// frames (film.h). No 835 manual is at hand (docs/plotter-835.md, whose opening says what is
// known): the device follows the microfilm recorders of its time (the SC-4020's 1,024-point
// raster, beam intensities, ADVANCE FILM; the FR-80's on-line and off-line use)
// and every number here is reconstructed in docs/plotter-835.md. PlotEngine is the logic the
// controller runs on each block of records; CalComp835 drives it on line through a channel and
// PlotController (plot_controller.h) drives the same engine off line from a plot tape.
#pragma once

#include "devices/common/device_timer.h"
#include "devices/plotter_835/film.h"
#include "devices/plotter_835/plot_records.h"
#include "emulator/channel/io_device.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dev {

// The 835's plotting time (docs/plotter-835.md, "Timing"; all reconstructed).
namespace plot835 {
inline constexpr emu::Ticks move_ns = 8'000;            // beam off: deflect and settle
inline constexpr emu::Ticks draw_setup_ns = 16'000;     // a draw: settle, unblank, blank
inline constexpr emu::Ticks draw_ns_per_plot_unit = 12; // writing speed: 49 us a raster width
inline constexpr emu::Ticks intensity_ns = 4'000;       // the beam current changes
inline constexpr emu::Ticks advance_film_ns = 250 * emu::ns_per_ms; // pull-down and settle
inline constexpr emu::Ticks record_decode_ns = 1'000; // the controller fetches a record
// What the controller's buffer accepts from a high-speed multiplexor channel.
inline constexpr std::uint32_t data_rate_bytes_per_s = 250'000;

// Plotting time of one draw whose visible part is length_plot_units long.
constexpr emu::Ticks draw_time_ns(double length_plot_units) {
    return draw_setup_ns + static_cast<emu::Ticks>(length_plot_units * draw_ns_per_plot_unit + 0.5);
}
} // namespace plot835

struct Plotter835Config {
    // Addressable points per axis: 1,024 (the SC-4020's raster, the default) or the fine
    // 4,096-point option.
    std::uint16_t raster = 1'024;
    Lens lens = Lens::mm16;

    // Every problem, as sentences naming the field; empty when good.
    std::vector<std::string> validate() const;
};

// A record the controller could not execute: the run stops there.
struct PlotFault {
    RecordFault kind = RecordFault::unknown_type;
    std::uint32_t frame = 0;       // the frame that was open
    std::uint64_t block = 0;       // block (tape) or Write (on line), from 1
    std::uint32_t record = 0;      // record within the block, from 1
    std::uint64_t byte_offset = 0; // of the record within the block
    std::uint64_t run_record = 0;  // record within the whole run, from 1
    std::string message;           // names the frame and the record
};

struct BlockResult {
    emu::Ticks plot_ns = 0;    // time the controller spends on the block
    std::uint32_t records = 0; // records executed
    bool end_of_plot = false;  // an END record was executed
    std::optional<PlotFault> fault;
};

// The controller's logic: beam, intensity, clipping, timing, and the film.
class PlotEngine {
public:
    explicit PlotEngine(Plotter835Config config = {});

    const Plotter835Config& config() const { return m_config; }
    const LensMask& mask() const { return m_mask; }

    // Executes a block of records. where names the block in messages ("block 5", "write 3").
    BlockResult execute_block(std::span<const std::uint8_t> bytes, std::uint64_t block,
                              std::string_view where);
    // The run stopped without an END: expose the open frame (if it holds anything) as partial.
    void expose_partial();

    // Frames exposed and not yet taken by the host.
    std::vector<FilmFrame> take_frames();
    const std::vector<FilmFrame>& exposed() const { return m_exposed; }
    const FilmFrame& open_frame() const { return m_frame; }
    bool ended() const { return m_ended; }
    std::uint32_t frames_exposed() const { return m_next_number - 1; }
    std::uint64_t records_executed() const { return m_run_records; }
    emu::Ticks plotting_ns() const { return m_clock_ns; }
    std::int32_t beam_x() const { return m_beam_x; }
    std::int32_t beam_y() const { return m_beam_y; }
    std::uint8_t level() const { return m_level; }

    void reset();
    void serialize(emu::StateArchive& archive);

private:
    emu::Ticks execute(const PlotRecord& record);
    emu::Ticks draw_to(std::int32_t x, std::int32_t y);
    void advance(std::uint16_t frames);
    void open_new_frame();
    std::uint16_t to_raster(double plot_units) const;

    Plotter835Config m_config;
    LensMask m_mask;
    std::int32_t m_beam_x = 0;
    std::int32_t m_beam_y = 0;
    std::uint8_t m_level = intensity_levels - 1;
    bool m_ended = false;
    std::uint32_t m_next_number = 1;
    FilmFrame m_frame;
    std::vector<FilmFrame> m_exposed;
    std::uint64_t m_run_records = 0;
    emu::Ticks m_clock_ns = 0;
    emu::Ticks m_frame_start_ns = 0;
};

class CalComp835 final : public emu::IoDevice {
public:
    enum class Command : std::uint8_t {
        write = 0x01, // plot records: the bytes of the CCW, a whole number of records
        no_operation = 0x03,
        sense = 0x04,
    };
    struct SenseBit {
        static constexpr std::uint8_t command_reject = 0x80;
        static constexpr std::uint8_t data_check = 0x08; // a bad plot record
    };
    enum class Event : std::uint16_t {
        transfer = 1, // initial selection is over: take the records
        channel_end,  // the records are in the controller's buffer
        device_end,   // the records are plotted
    };

    explicit CalComp835(Plotter835Config config = {});

    // Host side: the camera.
    PlotEngine& engine() { return m_engine; }
    const PlotEngine& engine() const { return m_engine; }
    std::vector<FilmFrame> take_frames() { return m_engine.take_frames(); }
    const std::optional<PlotFault>& last_fault() const { return m_last_fault; }
    std::uint64_t writes() const { return m_writes; }

    // emu::IoDevice
    std::string_view model() const override { return "835"; }
    std::uint32_t data_rate_bytes_per_s() const override { return plot835::data_rate_bytes_per_s; }
    emu::UnitStatus start(std::uint8_t command, emu::Subchannel& subchannel) override;
    bool busy() const override { return m_state != State::idle; }
    void on_event(std::uint16_t kind, std::uint32_t arg, emu::Subchannel& subchannel) override;
    void halt(emu::Subchannel& subchannel) override;
    void system_reset() override;
    void serialize(emu::StateArchive& archive) override;

private:
    enum class State : std::uint8_t { idle, transferring, buffered, plotting };

    PlotEngine m_engine;
    State m_state = State::idle;
    std::uint8_t m_sense = 0;
    emu::UnitStatus m_device_end_status{};
    emu::Ticks m_plot_ns = 0;
    std::uint64_t m_writes = 0;
    std::optional<PlotFault> m_last_fault;
    DeviceTimer m_timer;
};

} // namespace dev
