// The sequence codes of the batch deck (deck_sequences.h): the SEQ operands several codes share
// (docs/batch-input.md "SEQ") and the lookup of a code's descriptor.
#include "animsys/batch/deck_sequences.h"

#include "emulator/core/error.h"

#include <utility>

namespace anim::batch::detail {

std::string SequenceCard::name(std::string_view key) const {
    return name_value(st.required(key, what));
}

std::string SequenceCard::optional_name(std::string_view key) const {
    const Operand* op = st.find(key);
    return op == nullptr ? std::string{} : name_value(*op);
}

PicRef SequenceCard::picture(std::string_view key) const {
    return pic_value(st.required(key, what));
}

void SequenceCard::interpolation() const {
    if (const Operand* op = st.find("IF")) {
        item.p = int_value(*op, -128, 127);
    }
}

void SequenceCard::frames() const {
    for (auto [key, field] : {std::pair{"N0", &item.frames.n0}, std::pair{"NF", &item.frames.nf},
                              std::pair{"NC", &item.frames.nc}}) {
        if (const Operand* op = st.find(key)) {
            *field = int_value(*op, 1, max_halfword);
        }
    }
    if (item.frames.n0 != 0 && item.frames.nf != 0 && item.frames.n0 > item.frames.nf) {
        const Operand& nf = *st.find("NF");
        fail(*nf.card, nf.from, nf.to, "NF",
             "N0=" + std::to_string(item.frames.n0) +
                 " IS AFTER NF=" + std::to_string(item.frames.nf));
    }
}

void SequenceCard::hinge(bool needed) const {
    const Operand* op = needed ? &st.required("HINGE", what) : st.find("HINGE");
    if (op != nullptr) {
        item.hinge = int_value(*op, 2, max_halfword);
    }
}

const SequenceCardKind& sequence_card(SequenceCode code) {
    for (const auto group : {primary_sequence_cards(), secondary_sequence_cards()}) {
        for (const SequenceCardKind& kind : group) {
            if (kind.code == code) {
                return kind;
            }
        }
    }
    throw emu::InputError("sequence code X'" + std::to_string(static_cast<int>(code)) +
                          "' has no SEQ statement");
}

std::string sequence_mnemonics() {
    std::string text;
    for (const auto group : {primary_sequence_cards(), secondary_sequence_cards()}) {
        for (const SequenceCardKind& kind : group) {
            text += (text.empty() ? "" : " ") + std::string(sequence_mnemonic(kind.code));
        }
    }
    return text;
}

int with_interpolation(int frames, int factor) {
    if (frames <= 0) {
        return 0;
    }
    if (factor > 0) {
        return frames + factor * (frames - 1);
    }
    if (factor < -1) {
        return (frames - factor - 1) / -factor;
    }
    return frames;
}

PicName pic_name(const PicRef& pic) {
    return pic.is_upic ? PicName{pic.a, pic.b} : PicName{pic.a, ""};
}

SequenceRange frames_of(const FrameRange& f) {
    return {static_cast<std::uint16_t>(f.n0), static_cast<std::uint16_t>(f.nf),
            static_cast<std::uint16_t>(f.nc)};
}

} // namespace anim::batch::detail
