// The batch LOAD job of R-I6: "any data entity that can be created interactively can be created
// off line and input as batch data (cards)" (thesis chapter 1; "UPICS and SPICS are prepared
// off-line for batch input", l. 4687-4688). A card deck (docs/batch-input.md, parsed by
// animsys/batch/deck.h) becomes arrays in emulated core through the views of animsys/core
// (docs/layouts.md sections 2-10, 13) and then items in the libraries on a 2314 pack
// (animsys/library/libraries.h; layouts.md sections 11 and 12), with every reference counted
// (R-S7, R-F4). The cards come through the 2540 by channel program and the listing goes to the
// 1403 through the supervisor, as emulator/jobs/list_job.cpp does it.
//
// Three phases, so that a bad deck stores nothing: (1) the whole deck is checked against the
// libraries and itself (reads only); (2) every item is built in core and its library form taken;
// a CORE FULL there frees what this load allocated and stores nothing; (3) the items are filed
// in deck order, each followed by its references, and their arrays freed unless kept.
#pragma once

#include "animsys/batch/deck.h"
#include "animsys/core/array_area.h"
#include "emulator/services/system_services.h"
#include "emulator/text/card_image.h"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace anim {
class Libraries; // animsys/library/libraries.h (kept out of this header: see deck_loader.cpp)
} // namespace anim

namespace anim::batch {

struct LoadOptions {
    // An item whose name is already in its library is refused unless replace is set; then
    // Replace::if_unused: an item with REFS > 0 is DON'T MODIFY (R-S7), an unused one is
    // removed (its own references dropped) and filed anew.
    bool replace = false;
    // The arrays stay in core after filing (for the core map); otherwise each is freed once its
    // library form is on the pack. The in-core sequence table always keeps the rows read (R-Q2)
    // when it was already in core before the load.
    bool keep_in_core = false;
};

// An array this load built, while it is in core.
struct CoreArray {
    ArrayKind kind = ArrayKind::free;
    ArrayHandle handle{};
};

// One line of the listing: an item filed.
struct StoredItem {
    ItemKind item = ItemKind::upic;
    std::string kind{};              // UPIC SPIC ANGT SEQ SCENE TCC ACC RCC SCC FILM
    std::string name{};              // MAN.HEAD, .TITLE, RUN ...
    int card = 0;                    // the item's statement
    std::uint32_t bytes = 0;         // library form (a scene: both tables)
    std::string library{};           // ANIM.UPIC.LIB ...
    std::string where{};             // "BLOCK 0 OFFSET 120", "ROW 3", "ACT 0/0 CIT 0/0"
    std::uint32_t index_row = 0;     // its row in its index
    std::vector<std::string> refs{}; // what it refers to: "UPIC MAN.HEAD", ...
    bool replaced = false;           // an unused item of the same name was replaced
    std::vector<CoreArray> arrays{}; // with keep_in_core: its arrays (a scene: ACT, CAMERA)
    int sequence_row = 0;            // a sequence: its primary row in the in-core table
    std::string line() const;        // the listing line
};

struct LoadReport {
    std::vector<StoredItem> items{};
    std::vector<std::string> notes{}; // R-A6: angle-table rows naming nothing in the SPIC
    std::optional<ArrayHandle> sequence_table{}; // the in-core table, while it is in core
    emu::Ticks checking_ns = 0;                  // phase 1: index searches, items read
    emu::Ticks building_ns = 0;                  // phase 2: arrays built in core
    emu::Ticks filing_ns = 0;                    // phase 3: library and index writes
    emu::Ticks cpu_ns = 0;                       // CPU time charged (cost model), all phases
    std::uint64_t index_blocks_read = 0, index_blocks_written = 0;
    std::uint64_t library_blocks_read = 0, library_blocks_written = 0;
    std::string listing() const; // a heading and one line an item
    std::string text() const;    // listing, notes and the figures
};

// The pack failed while the deck was being filed (phase 3): the items before are stored.
class FilingStopped : public emu::InputError {
public:
    FilingStopped(const std::string& what, std::size_t stored)
        : emu::InputError(what), m_stored(stored) {}
    std::size_t stored() const { return m_stored; }

private:
    std::size_t m_stored;
};

// Checks, builds and files the whole deck (see the top of this file). Throws emu::InputError
// "card N (KEYWORD NAME[, FIELD]): WHAT" for a bad reference, a taken name, a hinge row that is
// no hinge, CORE FULL ...; nothing is stored then and core is as it was.
LoadReport load_deck(emu::SystemServices& installation, ArrayArea& area, Libraries& libraries,
                     const Deck& deck, LoadOptions options = {});

// The cards in the 2540's hopper, read one Read CCW (X'02', 80 bytes) a card into the 80 bytes
// at `buffer`, the CCW at `ccw` (8 bytes), until the reader answers unit exception at the end
// of the deck. Each image becomes a Card (card_from_image), numbered from 1.
std::vector<Card> read_cards(emu::SystemServices& installation, std::uint32_t buffer,
                             std::uint32_t ccw);

// What the FORTRAN scan of the deck executes (docs/cost-model.md, "The rest of the animation
// system's work"): the card read with an A1 FORMAT into 80 words, columns 1-72 examined (L, C,
// BC not taken, BXLE each); each number converted by the library's loop (per field LA, LA, SR,
// ST and 2 BC not taken; per digit L, S, MH, AR, BXLE); a statement's word searched for in the
// keyword table (per keyword compared C, C, BC not taken, BXLE).
std::array<emu::OpCount, 10> deck_scan_profile(std::span<const Card> cards);

struct LoadJobReport {
    std::uint64_t cards = 0;
    std::uint64_t lines = 0; // printed on the 1403
    emu::Ticks segment_load_ns = 0;
    emu::Ticks reading_ns = 0;        // the 2540, first read to the end of the deck
    emu::Ticks printing_ns = 0;       // the listing on the 1403
    emu::Ticks elapsed_ns = 0;        // the whole job
    emu::Ticks cpu_ns = 0;            // CPU time charged, the whole job
    std::optional<LoadReport> load{}; // absent when the deck was refused
    std::string error{};              // the refusal, as printed
    std::string text() const;
};

// The whole job: the deck is put in the 2540's hopper, read by channel program, parsed, loaded
// (load_deck) and listed on the 1403 (one line an item: kind, name, bytes, library, block and
// offset, references). Its buffers and CCWs are in the LOAD overlay segment. A refused deck
// is printed with its message and nothing is stored; I/O errors throw std::runtime_error.
LoadJobReport run_load_job(emu::SystemServices& installation, ArrayArea& area, Libraries& libraries,
                           const std::vector<emu::CardImage>& deck, const std::string& deck_name,
                           LoadOptions options = {});

// A library form read back into core through its view's load() (UpicArray, SpicArray,
// AngleTable, ActivityTable, CameraTable, RotationScaleCurve, FilmTable; a TCC or ACC as a
// UPIC-form array of that kind; a sequence table from its header and rows). For round trips.
ArrayHandle load_library_form(ArrayArea& area, ArrayKind kind, const ArrayName& name,
                              std::span<const std::uint8_t> bytes);

namespace detail {

// What phase 2 hands to phase 3 for one item: its arrays, which stay in core until it is filed.
// Phase 3 takes the library form from them then (LibraryForm), so that what is filed is what
// core holds; nothing of the item is kept on the host in between. A sequence has no array of
// its own: its rows are in the in-core sequence table, found there by name when it is filed.
// The builder (deck_loader_build.cpp) sees only the views of animsys/core; the filer
// (deck_loader.cpp) only the libraries.
struct Built {
    std::vector<CoreArray> arrays{};
};

// An item's library form as phase 3 takes it from core, just before it is written.
struct LibraryForm {
    std::vector<std::uint8_t> bytes{};             // library form; a scene: its activity table
    std::vector<std::uint8_t> bytes2{};            // a scene: its camera table
    std::vector<std::vector<std::uint8_t>> rows{}; // a sequence: its 1-3 rows of 20 bytes
    std::array<std::uint8_t, 8> specific{};        // index bytes 24-31 (layouts.md section 11)
    int sequence_row = 0;                          // a sequence: its primary row in the table
};

// A scene of a film: its last frame and SCN.INDEX addresses (packed block, offset).
struct FilmRow {
    std::string scene{};
    std::uint16_t last_frame = 0;
    std::uint32_t act = 0;
    std::uint32_t cit = 0;
};

// Builds items in core and undoes all of it on request.
class Builder {
public:
    explicit Builder(ArrayArea& area) : m_area(area) {}
    Built upic(const UpicItem& item);
    Built spic(const SpicItem& item);
    Built angle_table(const AngleTableItem& item);
    Built curve(const CurveItem& item);
    // Into the in-core sequence table (found in core, or created as SEQTAB).
    Built sequence(const SequenceItem& item);
    // A scene's two tables: its ACT and CAMERA items (either may be absent: an empty table).
    Built scene(const std::string& name, const ActivityTableItem* act, const CameraTableItem* cam);
    // The film table with the rows given; addresses still 0 are set by film_addresses.
    Built film(const FilmItem& item, const std::vector<FilmRow>& rows);
    // The film's rows given their scenes' SCN.INDEX addresses, once these are known.
    void film_addresses(const Built& film, const std::vector<FilmRow>& rows);
    // The library form of a built item (not a sequence), read from its arrays in core now, and
    // the index-specific bytes from their headers and rows.
    LibraryForm library_form(const Built& built);
    // A sequence's rows as they sit in the in-core sequence table now.
    LibraryForm sequence_form(const SequenceItem& item);
    // Frees one built item's arrays (a sequence's rows stay in the in-core table).
    void release(const Built& built);
    // After an error: frees every array this builder allocated and takes the rows it put into
    // an existing sequence table out again (putting back any it displaced).
    void undo();
    // The end of the load: the in-core sequence table is freed when this load created it and
    // nothing is kept; returns it while it is in core.
    std::optional<ArrayHandle> finish(bool keep_in_core);

private:
    ArrayHandle track(ArrayHandle handle);
    ArrayHandle sequence_table();

    ArrayArea& m_area;
    std::vector<ArrayHandle> m_allocated{};
    std::optional<ArrayHandle> m_table{};
    bool m_table_created = false;
    std::vector<std::string> m_inserted{};
    std::vector<std::vector<std::uint8_t>> m_displaced{}; // encoded entries removed for new ones
};

} // namespace detail

} // namespace anim::batch
