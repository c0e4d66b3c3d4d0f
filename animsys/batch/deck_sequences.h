// One descriptor per sequence code as the batch deck knows it (docs/batch-input.md, "SEQ";
// docs/layouts.md section 5; thesis chapter 3 section C, l. 2870-3338): how its SEQ statement
// is parsed, how the LOAD job checks what it names (phase 1, deck_loader.cpp) and how its entry
// is made for the sequence table (phase 2, deck_loader_build.cpp). One file a group of codes:
// deck_sequences_primary.cpp (SA, SL, SM, SPSS, SPST, SPSB) and deck_sequences_secondary.cpp
// (SSS, CSN, CSC, CSV, SSDP, SSAP, SSRP, SSRS, SSAS). The interpreter's side of each code is
// animsys/sequence/sequence_kinds.h. Internal to animsys/batch.
#pragma once

#include "animsys/batch/deck.h"
#include "animsys/batch/deck_cards.h"
#include "animsys/core/sequence_table.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace anim::batch::detail {

inline constexpr int max_halfword = 32767;

// A SEQ statement being read into its item; the operand forms several codes share.
struct SequenceCard {
    const Statement& st;
    SequenceItem& item;
    std::string what;                             // the mnemonic, for messages
    std::string name(std::string_view key) const; // a required name
    std::string optional_name(std::string_view key) const;
    PicRef picture(std::string_view key) const; // a required PIC
    void interpolation() const;                 // IF=, -128 to 127
    void frames() const;                        // N0=, NF=, NC=
    void hinge(bool needed) const;              // HINGE=, 2 or more
};

// What a sequence's checks ask of the loader: each referee must exist with the kind named and
// is counted once among the item's references (R-S7).
class SequenceReferees {
public:
    virtual int sequence(const char* field, const std::string& name) = 0; // its frames
    virtual void spic(const char* field, const std::string& name) = 0;
    virtual int frame_set(std::uint8_t kind) = 0; // SET=: its frames
    virtual int angle_table() = 0;                // ANGT=: its key frames
    // A picture slot: a UPIC, or (spic_ok) a SPIC, or a frame set; a frame set's frames.
    virtual int picture(const char* field, const PicRef& pic, bool spic_ok) = 0;
    virtual void angle_names() = 0; // R-A6: the table's rows that name nothing in the SPIC

protected:
    ~SequenceReferees() = default;
};

struct SequenceCardKind {
    SequenceCode code;
    void (*parse)(SequenceCard& card);
    // Phase 1: the referees checked; returns the sequence's frame count.
    int (*check)(SequenceReferees& referees, const SequenceItem& item);
    // Phase 2: the entry for the sequence table.
    SequenceEntry (*entry)(const SequenceItem& item);
};

std::span<const SequenceCardKind> primary_sequence_cards();
std::span<const SequenceCardKind> secondary_sequence_cards();
// The descriptor of a code (every code of SequenceCode has one).
const SequenceCardKind& sequence_card(SequenceCode code);
// "SA SL ... SSAS": every code a SEQ statement takes, in table order.
std::string sequence_mnemonics();

// R-Q3's interpolation factor (SEED-DIGEST): IF > 0 inserts IF frames between each adjacent
// pair; 0 or -1 none; -n takes every nth frame.
int with_interpolation(int frames, int factor);
// A picture slot's name (layouts.md section 5 "PIC"): A.B for a UPIC, A for a SPIC or set.
PicName pic_name(const PicRef& pic);
SequenceRange frames_of(const FrameRange& f);

} // namespace anim::batch::detail
