// The plot records of the CalComp 835 microfilm plotter as this emulation reconstructs them (no
// 835 manual is at hand; docs/plotter-835.md gives every choice and its reasoning). The format
// follows the Stromberg-Carlson SC-4020's order code in spirit (one fixed-length instruction
// word per order, an opcode and packed coordinate fields; docs/plotter-835.md, "Record
// format"), cut to the Model 44's 32-bit word:
//
//   bits 0-3   record type (PlotRecordType)
//   bits 4-17  X, 14-bit two's complement, in plot units
//   bits 18-31 Y, 14-bit two's complement, in plot units
//
// big-endian, four bytes a record, any whole number of records a block (a tape block or the
// bytes of one Write CCW). Plot units: 4,096 across the square raster, origin at the lower left,
// X to the right and Y up (CalComp's convention); the device quantises them to its own raster
// (1,024 by default). For an intensity record the low two bits of Y carry the level; for an
// advance-film record Y carries the number of frames (0 is taken as 1, like the SC-4020's
// ADVANCE FILM repeat count).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace dev {

inline constexpr std::int32_t plot_units = 4'096;      // across the raster, each axis
inline constexpr std::int32_t plot_field_min = -8'192; // 14-bit two's complement
inline constexpr std::int32_t plot_field_max = 8'191;
inline constexpr std::size_t plot_record_bytes = 4;
inline constexpr std::uint8_t intensity_levels = 4; // 0 (faintest) to 3 (full)

enum class PlotRecordType : std::uint8_t {
    no_operation = 0, // filler; the controller passes over it
    move = 1,         // beam off to (X, Y)
    draw = 2,         // beam on from the beam's position to (X, Y)
    intensity = 3,    // level for later draws: Y bits 0-1
    advance_film = 4, // expose the frame and pull down Y frames (0 = 1)
    end_of_plot = 5,  // the run is over: the exposed frame is advanced out of the gate
};

struct PlotRecord {
    PlotRecordType type = PlotRecordType::no_operation;
    std::int16_t x = 0;
    std::int16_t y = 0;

    static PlotRecord move(std::int32_t x, std::int32_t y);
    static PlotRecord draw(std::int32_t x, std::int32_t y);
    static PlotRecord intensity(std::uint8_t level);
    static PlotRecord advance_film(std::uint16_t frames = 1);
    static PlotRecord end_of_plot();

    std::uint8_t level() const { return static_cast<std::uint8_t>(y & 0x03); }
    std::uint16_t frames() const { return y <= 0 ? 1 : static_cast<std::uint16_t>(y); }
    bool operator==(const PlotRecord&) const = default;
};

// The four bytes of a record. Coordinates outside the 14-bit fields are a logic error of the
// caller (std::out_of_range); the plotting library clips before it encodes.
std::uint32_t encode_record(const PlotRecord& record);
void append_record(std::vector<std::uint8_t>& out, const PlotRecord& record);
std::vector<std::uint8_t> encode_records(std::span<const PlotRecord> records);

// Why a block could not be decoded to the end.
enum class RecordFault : std::uint8_t {
    unknown_type, // type code 6-15
    truncated,    // the block ends inside a record
};

struct DecodedRecord {
    std::optional<PlotRecord> record; // set when the word decoded
    RecordFault fault = RecordFault::unknown_type;
    std::uint8_t type_code = 0;      // the raw type field (for messages)
    std::uint32_t bytes_present = 0; // for a truncated record: how many of its 4 bytes came
};

// The record at byte offset in block (offset < block.size()).
DecodedRecord decode_record(std::span<const std::uint8_t> block, std::size_t offset);

std::string record_type_name(PlotRecordType type);
// "DRAW 120,3000" style text for listings and messages.
std::string describe(const PlotRecord& record);

} // namespace dev
