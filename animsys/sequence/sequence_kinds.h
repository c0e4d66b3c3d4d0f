// One descriptor per sequence code as the interpreter reads it (thesis chapter 3 section C,
// l. 2870-3338; docs/sequences.md; docs/layouts.md section 5 for the rows): how an entry of the
// code is resolved (what it reads into core, its frame count, its roots), how its frame k is
// made, and how it converts to a primary sequence (R-Q4). One file a group of codes:
// sequence_kinds_primary.cpp (SA, SL, SM, SPSS, SPST, SPSB), sequence_kinds_secondary.cpp (SSS,
// CSN, CSC, CSV) and sequence_kinds_structural.cpp (SSDP, SSAP, SSRP, SSRS, SSAS). The rows'
// layout (slot forms, P) is core's, in animsys/core/sequence_table.cpp; the deck's card for
// each code is animsys/batch/deck_sequences.h.
#pragma once

#include "animsys/core/sequence_table.h"
#include "animsys/library/libraries.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace anim::seq {

struct State;
struct Built;

// R-Q4: what converting a sequence of this code makes.
enum class ConvertAs : std::uint8_t {
    refused,    // already primary (SA, SL, SM, SPSS, SPSB)
    frame_set,  // every frame computed and filed as one frame set: SPSS or SA
    key_frames, // SPST: its key frames filed beside its SPIC and table, SPSB
};

// The items an entry's slots may name (layouts.md section 11), gathered for a conversion.
struct SlotItems {
    Libraries& libraries;
    const SequenceEntry& entry;
    std::vector<ItemRef> items{};
    void item(const ItemRef& ref) { items.push_back(ref); }
    void sequence(int slot) { item({IndexId::seq, entry.name_at(slot), ""}); }
    void picture(int slot); // a UPIC, or a SPIC and any frame set of that name
};

struct SequenceKind {
    SequenceCode code;
    // Node n's entry e resolved: the sequences it names (through `chain`, which catches a
    // loop), what its frames need read into core, its frame count and its root primaries.
    void (*resolve)(State& s, std::size_t n, const SequenceEntry& e,
                    std::vector<std::string>& chain);
    // Frame k (1..count) of node n, named name(frame).
    Built (*frame)(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                   std::uint16_t frame);
    ConvertAs convert;
    // The SPIC a root primary of this code was made from; blank for none (or not primary).
    std::string (*root_spic)(const SequenceEntry& e);
    // What its slots may name, for the references a conversion lets go (not for primaries
    // but SPST, which are never converted).
    void (*slot_items)(SlotItems& items);
};

std::span<const SequenceKind> primary_kinds();
std::span<const SequenceKind> secondary_kinds();
std::span<const SequenceKind> structural_kinds();
// The descriptor of a code (every code of SequenceCode has one).
const SequenceKind& kind_of(SequenceCode code);

} // namespace anim::seq
