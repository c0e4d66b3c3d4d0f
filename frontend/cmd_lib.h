// `m44 lib`: the librarian's view of the animation system's libraries on a 2314 pack (thesis
// fig 3.1, R-F3; the library lists of the 2250 screens FMT3, FMT7, FMT11, FMT15 and FMT20,
// docs/layouts.md section 12), for people. Every pack access goes through an emulated
// installation: the image is mounted on drive 0 of the 2314, the supervisor's dataset
// services run the channel programs and anim::Libraries reads the indexes and items
// (docs/layouts.md sections 11 and 12). `dump` decodes an item row by row (layouts.md sections
// 2-10) by loading it into the array area of a scratch installation through its view's load(),
// so that a bad item is refused with the same InputError the animation system would give.
#pragma once

#include "frontend/commands.h"

#include <cstdint>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace front::cli {

// `m44 lib ARGS` through dispatch(), returning the exit code; lib_command_line() is its
// Command, the usage `m44 lib --help` prints.
int lib_command(Args args);
const Command& lib_command_line();
// The load verb (cmd_lib_load.cpp): the batch load job of R-I6 on the pack, run by lib_command
// (a wrong command line is a UsageError for its dispatch).
int lib_load(Args args);

// The item decoders of `m44 lib dump` (cmd_lib_dump.cpp, cmd_lib_tables.cpp; their shared
// pieces in cmd_lib_decode.h), apart from the library access of cmd_lib.cpp.
namespace lib {

// The eight libraries as `m44 lib` names them; the values are anim::IndexId's.
enum class LibraryName : std::uint8_t {
    upic = 1,
    spic = 2,
    seq = 3,
    angt = 4,
    scn = 5,
    cc = 6,
    flm = 7,
    seqfs = 8,
};

// One item as read from its library. `kind` is the index row's KIND (for SEQFS the frame-set
// row's: 1 unstructured, 2 structured). `bytes` is the item; for SEQ the entry's 1-3 rows of
// 20 bytes; for SCN the activity table, with the camera table in `second`.
struct RawItem {
    LibraryName library = LibraryName::upic;
    std::uint8_t kind = 0;
    std::string name{};
    std::string name2{};
    std::vector<std::uint8_t> bytes{};
    std::vector<std::uint8_t> second{};
};

// The array area of a scratch installation of its own (default configuration, printer and
// console output discarded): where dump loads items to decode them.
class ScratchCore {
public:
    ScratchCore();
    ~ScratchCore();
    ScratchCore(const ScratchCore&) = delete;
    ScratchCore& operator=(const ScratchCore&) = delete;

    // The fields of the item, row by row, as lines of text. Throws emu::InputError (or
    // anim::ArrayError) naming the item, the row and the field when the view's load() refuses
    // it; `out` may then hold the part decoded before (dump decodes into a string first, so
    // that it prints all or nothing). Every array loaded is freed again.
    void decode(const RawItem& item, std::ostream& out);
    // A film table's scene names in film order (FMT20's SCENES CONTAINED), through
    // FilmTable::load; throws as decode does.
    std::vector<std::string> film_scenes(const std::string& film,
                                         std::span<const std::uint8_t> bytes);

private:
    struct Machine;
    std::unique_ptr<Machine> m_machine;
};

// Offset (decimal, as docs/layouts.md counts), 16 bytes a line in groups of four in hex, and
// the bytes as EBCDIC text beside them ('.' where a byte is no printable character).
void hex_dump(std::span<const std::uint8_t> bytes, std::ostream& out);

// Columns sized to their contents, two blanks apart; `align` has 'L' (text) or 'R' (numbers)
// for each column. A row may carry a note, printed indented on the line below it.
class Columns {
public:
    Columns(std::vector<std::string> headers, std::string align);
    void add(std::vector<std::string> cells, std::string note = {});
    void print(std::ostream& out) const;

private:
    std::vector<std::string> m_headers;
    std::string m_align;
    std::vector<std::vector<std::string>> m_rows;
    std::vector<std::string> m_notes;
};

// A short HFP value for people: up to six significant digits ("0.1", "-2.5", "1.5e+07").
std::string e_text(double value);

} // namespace lib

} // namespace front::cli
