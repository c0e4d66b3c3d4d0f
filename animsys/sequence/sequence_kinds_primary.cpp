// The primary sequences as the interpreter reads them: thesis chapter 3 section C (l. 2870-3041,
// figs 3.11-3.13; R-Q3, R-A5) and docs/sequences.md "The primaries": SA (a frame set of
// unstructured pictures), SL (UPICX, j interpolations, UPICY or a frame set), SM (one picture),
// SPSS (a structured frame set), SPST (a SPIC posed by an angle table) and SPSB (both, the frame
// set kept as the key frames). docs/layouts.md section 5 gives their slots.
#include "animsys/sequence/sequence_frames_internal.h"
#include "animsys/sequence/sequence_kinds.h"
#include "emulator/core/error.h"

#include <array>

namespace anim::seq {

namespace {

std::string no_spic(const SequenceEntry&) {
    return "";
}

void no_items(SlotItems&) {}

// SA, SPSS: the frames of the set, with IF.
Built frame_from_set(State& s, std::size_t n, const SequenceEntry& e, int k,
                     const std::string& name, std::uint16_t frame) {
    const Node& node = *s.nodes[n];
    const State::Make from_set = [&s, &node](int i, const std::string& nm, std::uint16_t f) {
        return s.frame_set_frame(node, i, nm, f);
    };
    return s.with_if(n, k, e.p, from_set, "FRAME", name, frame);
}

void resolve_sa(State& s, std::size_t n, const SequenceEntry& e, std::vector<std::string>&) {
    Node& node = *s.nodes[n];
    node.sources = s.need_frame_set(node, e, 1, false);
    node.count = frames_with(node.sources, e.p);
    s.root_of(n, false, std::nullopt);
}

// SL (l. 2900-2942, fig 3.13): UPICX; j interpolations to UPICY; UPICY, or when UPICY names a
// frame set, UPICY[1], then UPICY[2..].
void resolve_sl(State& s, std::size_t n, const SequenceEntry& e, std::vector<std::string>&) {
    Node& node = *s.nodes[n];
    const std::string who = node.where();
    const PicName x = e.pic_at(1);
    const PicName y = e.pic_at(3);
    node.upic_x = s.upic(x, who + ", UPICX").handle();
    int tail = 1;
    bool y_set = false;
    if (y.b.empty()) {
        for (const IndexRow& r : s.libraries.list(IndexId::seqfs)) {
            y_set = y_set || r.name == y.a;
        }
    }
    if (y_set) {
        tail = s.need_frame_set(node, e, 3, false);
    } else {
        node.upic_y = s.upic(y, who + ", UPICY").handle();
    }
    node.sources = tail;
    node.count = 1 + (e.p & 0xFF) + tail;
    s.root_of(n, false, std::nullopt);
}

Built frame_sl(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
               std::uint16_t frame) {
    const Node& node = *s.nodes[n];
    const int j = e.p & 0xFF;
    const State::Make pic = [&s, &node](int i, const std::string& nm, std::uint16_t f) {
        if (i == 1) {
            Built b = s.upic_picture(UpicArray(s.area, *node.upic_x), nm, f);
            b.how = "UPICX";
            return b;
        }
        if (node.upic_y) {
            Built b = s.upic_picture(UpicArray(s.area, *node.upic_y), nm, f);
            b.how = "UPICY";
            return b;
        }
        Built b = s.frame_set_frame(node, i - 1, nm, f);
        b.how = "UPICY[" + std::to_string(i - 1) + "]";
        return b;
    };
    if (k == 1) {
        return pic(1, name, frame);
    }
    if (k <= j + 1) {
        return s.between(n, pic, 1, 2, k - 1, j,
                         "INTERPOLATION " + std::to_string(k - 1) + " OF " + std::to_string(j),
                         name, frame);
    }
    return pic(k - j, name, frame);
}

void resolve_sm(State& s, std::size_t n, const SequenceEntry& e, std::vector<std::string>&) {
    Node& node = *s.nodes[n];
    node.pic = e.pic_at(1);
    node.count = 1;
    if (node.pic.b.empty()) {
        node.pic_spic = s.spic_with_upics(node.pic.a, node.where()).handle();
        s.root_of(n, true, node.pic_spic);
    } else {
        node.upic_x = s.upic(node.pic, node.where()).handle();
        s.root_of(n, false, std::nullopt);
    }
}

Built frame_sm(State& s, std::size_t n, const SequenceEntry&, int, const std::string& name,
               std::uint16_t frame) {
    const Node& node = *s.nodes[n];
    if (node.pic_spic) {
        return s.spic_picture(SpicArray(s.area, *node.pic_spic), name, frame);
    }
    return s.upic_picture(UpicArray(s.area, *node.upic_x), name, frame);
}

std::string spic_of_sm(const SequenceEntry& e) {
    return e.pic_at(1).b.empty() ? e.pic_at(1).a : "";
}

void resolve_spss(State& s, std::size_t n, const SequenceEntry& e, std::vector<std::string>&) {
    Node& node = *s.nodes[n];
    node.sources = s.need_frame_set(node, e, 1, true);
    node.count = frames_with(node.sources, e.p);
    s.root_of(n, true, s.frame_sets[*node.frame_set].tree);
}

std::string spic_in_s2(const SequenceEntry& e) {
    return e.name_at(2);
}

void resolve_spst(State& s, std::size_t n, const SequenceEntry& e, std::vector<std::string>&) {
    Node& node = *s.nodes[n];
    node.sources = s.need_table(node, e, 1, 2);
    node.count = frames_with(node.sources, e.p);
    s.root_of(n, true, node.spic);
}

Built frame_spst(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                 std::uint16_t frame) {
    return s.keyed(n, k, e.p, name, frame);
}

std::string spic_in_s1(const SequenceEntry& e) {
    return e.name_at(1);
}

void items_of_spst(SlotItems& items) {
    items.item({IndexId::spic, items.entry.name_at(1), ""});
    items.item({IndexId::angt, items.entry.name_at(2), ""});
}

void resolve_spsb(State& s, std::size_t n, const SequenceEntry& e, std::vector<std::string>&) {
    Node& node = *s.nodes[n];
    const int nf = s.need_frame_set(node, e, 1, true);
    node.sources = s.need_table(node, e, 2, 3);
    if (nf != node.sources) {
        // l. 3035-3041: the two forms are not meant to differ.
        throw emu::InputError(node.where() + ": FRAME SET " + e.name_at(1) + " HAS " +
                              std::to_string(nf) + " FRAMES BUT ANGLE TABLE " + e.name_at(3) + " " +
                              std::to_string(node.sources) +
                              " KEY FRAMES; AN SPSB'S TWO FORMS MUST AGREE");
    }
    node.count = frames_with(node.sources, e.p);
    s.root_of(n, true, node.spic);
}

// The frame set is kept "to avoid continual recalculation" (l. 3035-3041): its frames are the
// key frames; in-betweens by angles need the table.
Built frame_spsb(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                 std::uint16_t frame) {
    if (s.method != InbetweenMethod::points) {
        return s.keyed(n, k, e.p, name, frame);
    }
    const Node& node = *s.nodes[n];
    const State::Make from_set = [&s, &node](int i, const std::string& nm, std::uint16_t f) {
        return s.frame_set_frame(node, i, nm, f);
    };
    return s.with_if(n, k, e.p, from_set, "KEY FRAME", name, frame);
}

using C = SequenceCode;
constexpr std::array<SequenceKind, 6> kinds{{
    {C::SA, resolve_sa, frame_from_set, ConvertAs::refused, no_spic, no_items},
    {C::SL, resolve_sl, frame_sl, ConvertAs::refused, no_spic, no_items},
    {C::SM, resolve_sm, frame_sm, ConvertAs::refused, spic_of_sm, no_items},
    {C::SPSS, resolve_spss, frame_from_set, ConvertAs::refused, spic_in_s2, no_items},
    {C::SPST, resolve_spst, frame_spst, ConvertAs::key_frames, spic_in_s1, items_of_spst},
    {C::SPSB, resolve_spsb, frame_spsb, ConvertAs::refused, spic_in_s2, no_items},
}};

} // namespace

std::span<const SequenceKind> primary_kinds() {
    return kinds;
}

} // namespace anim::seq
