// The sequence interpreter's shared internals (thesis chapter 3 section C, l. 2560-3340;
// docs/layouts.md sections 5 and 6): the chain of sequences a SequenceFrames object resolved,
// and a frame while it is being built. Only names and handles are kept here: every point, every
// tree row and every table value is in emulated core.
#pragma once

#include "animsys/core/frame_set.h"
#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "animsys/sequence/sequence_frames.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace anim::seq {

// A frame in core while it is built: the completed picture, and for a structured frame the
// SPIC array that gives its tree (parts are matched to nodes by B name).
struct Built {
    CompletedPicture picture;
    std::optional<ArrayHandle> tree; // none: an unstructured frame (one part, B blank)
    bool own_tree = false;           // a tree made for this frame alone; freed with it
    std::vector<IgnoredRow> ignored;
    int points = 0;
    std::string how;
};

// A frame set read for a sequence: its directory (and, structured, its shared tree) in core.
struct FrameSetInfo {
    std::string name;
    bool structured = false;
    std::string base_spic;
    ArrayHandle directory;
    std::optional<ArrayHandle> tree;
    int frames = 0;
};

// One sequence of the chain.
struct Node {
    std::string name;
    std::uint32_t row = 0; // its first row in SEQ.LIB; its rows are in State::table, in core
    bool cyclic = false;   // declared cyclic in its SEQ.INDEX row (R-Q1)
    std::vector<std::size_t> subs; // the sequences it names (State::nodes)
    int count = 0;                 // frames
    int sources = 0;               // frames before the interpolation factor (SA ... SSS)
    int first = 1, last = 0;       // structural secondaries: the frames modified
    int n0 = 1, nf = 1, nc = 1;    // SSS
    bool structured_roots = false; // some root primary is structured
    bool unstructured_roots = false;
    std::vector<std::size_t> roots; // the root primaries (State::nodes)
    // What the primaries and the additions use, in core.
    std::optional<ArrayHandle> spic, table;
    std::optional<std::size_t> frame_set;      // State::frame_sets
    std::optional<ArrayHandle> upic_x, upic_y; // SL, SM, SSAP, SSRP (a UPIC)
    std::optional<ArrayHandle> pic_spic;       // SM, SSAP, SSRP (a SPIC)
    PicName pic;                               // SM, SSAP, SSRP: the picture named
    std::optional<ArrayHandle> basis;          // a structured root's tree (CSC)
    std::string where() const;                 // "SEQUENCE X (SEQ.LIB ROW r)"
};

struct State {
    State(ArrayArea& a, Libraries& l, InbetweenMethod m) : area(a), libraries(l), method(m) {}
    ~State(); // frees what was read into core for this object
    State(const State&) = delete;
    State& operator=(const State&) = delete;
    ArrayArea& area;
    Libraries& libraries;
    InbetweenMethod method;
    std::vector<std::unique_ptr<Node>> nodes; // nodes[0] is the sequence asked for
    std::vector<FrameSetInfo> frame_sets;
    std::vector<ArrayHandle> owned; // read into core for this object; freed with it
    // The in-core sequence table holding the rows read for the chain (R-Q2: "the row (and
    // possibly some continuation rows) in the sequence table is read into core").
    std::optional<ArrayHandle> table;
    // A sequence's entry, decoded from its rows in the in-core table.
    SequenceEntry entry(const Node& node) const;
    std::map<std::string, ArrayHandle> spics, upics, tables;
    int temps = 0;
    // R-A5's completed pictures of the key frames (or source frames) an in-between is made
    // from, kept in core while in-betweens between them are asked for, so that each is computed
    // once (the thesis's reason for interpolating pictures: "quicker than interpolating angle
    // columns and rebuilding"). At most two, the older given up first.
    struct Cached {
        std::size_t node = 0;
        int source = 0;
        Built built;
    };
    std::vector<Cached> sources_kept;
    // The source picture `source` of node n: kept, or made by `make` and kept (giving up a kept
    // picture other than source `partner`, the other picture of the pair).
    template <typename MakeFn>
    void keep_source(std::size_t n, int source, int partner, MakeFn&& make);
    const Built* kept(std::size_t n, int source) const;
    void drop_kept(std::size_t n, int source);
    // A copy of a kept picture under the name and frame asked for (the tree is shared).
    Built copy_of(const Built& from, const std::string& name, std::uint16_t frame);

    // Resolution (sequence_frames.cpp): the sequence of this name, its node resolved by its
    // kind (sequence_kinds.h); nodes already resolved are shared.
    std::size_t resolve(const std::string& name, std::vector<std::string>& chain,
                        const Node* referrer);
    std::size_t read_node(const std::string& name, const std::string& by,
                          const std::vector<std::string>& chain, bool referred);
    SpicArray spic_with_upics(const std::string& name, const std::string& who);
    UpicArray upic(const PicName& pic, const std::string& who);
    std::size_t frame_set(const std::string& name, const std::string& who);
    std::string temp_name();
    // Steps the kinds resolve with: node n is its own root primary; the frame set of slot
    // `slot` (of that kind) and its frame count; the SPIC and angle table of the slots and the
    // table's key-frame count (R-A6 checked).
    void root_of(std::size_t n, bool structured, std::optional<ArrayHandle> basis);
    int need_frame_set(Node& node, const SequenceEntry& e, int slot, bool structured);
    int need_table(Node& node, const SequenceEntry& e, int spic_slot, int table_slot);
    ArrayHandle angle_table(const std::string& name, const std::string& who);
    void inherit_roots(Node& node, const Node& sub);

    // Frames (sequence_frames.cpp): frame k of node n, named name(frame), made by its kind.
    Built build(std::size_t n, int k, const std::string& name, std::uint16_t frame);
    Built frame_set_frame(const Node& node, int i, const std::string& name, std::uint16_t frame);
    Built upic_picture(const UpicArray& upic, const std::string& name, std::uint16_t frame);
    Built spic_picture(const SpicArray& spic, const std::string& name, std::uint16_t frame);
    Built inbetween(const Built& from, const Built& to, emu::Real4 t, const std::string& name,
                    std::uint16_t frame);
    void release(Built& b);
    // Steps the kinds make frames with. `make` makes source picture i of node n.
    using Make = std::function<Built(int, const std::string&, std::uint16_t)>;
    // In-between r of `of` between sources a and b (kept in core for the next one).
    Built between(std::size_t n, const Make& make, int a, int b, int r, int of,
                  const std::string& how, const std::string& name, std::uint16_t frame);
    // Frame k of node n's sources under its interpolation factor (l. 2880-2896).
    Built with_if(std::size_t n, int k, int interpolation, const Make& make, const char* word,
                  const std::string& name, std::uint16_t frame);
    // The SPIC posed by key-frame column `column` of the node's angle table.
    Built key_frame(const Node& node, int column, const std::string& name, std::uint16_t frame);
    // SPST (and SPSB by angles): key frames, in-betweens by `method` (R-A5).
    Built keyed(std::size_t n, int k, int interpolation, const std::string& name,
                std::uint16_t frame);
};

// The structural secondaries' edit of one frame (sequence_frames_structural.cpp).
enum class Edit { delete_branch, add_son, replace_node, replace_branch };

// What goes into the tree: a branch (or a node) of a source frame's tree, or a single UPIC.
struct Graft {
    const Built* source = nullptr;
    int root = 0;   // the source tree's row; 0 for an unstructured source (one UPIC)
    PicName upic{}; // that UPIC's name (unstructured source)
    bool whole_branch = true;
    int hinge = 0; // HFN of the graft's root; 0 = X's own (SSRP)
};

// What a structural secondary does to frame k (X is the entry's S2): the edit and, but for
// SSDP, the graft, whose source picture the planner makes in `source`.
struct StructuralEdit {
    Edit what = Edit::delete_branch;
    bool grafts = false;
    Graft graft{};
};
using PlanEdit = StructuralEdit (*)(State& s, const Node& node, const SequenceEntry& e, int k,
                                    Built& source, const std::string& who);
// Frame k of a structural secondary: its base's frame, edited inside the range (n0, NC, nf).
Built structural_frame(State& s, std::size_t n, const SequenceEntry& e, int k,
                       const std::string& name, std::uint16_t frame, PlanEdit plan);
// The resolution all five share: the base (S1), its frame range (slot frames_slot).
void resolve_structural_base(State& s, std::size_t n, const SequenceEntry& e,
                             std::vector<std::string>& chain, int frames_slot);
// The planners' sources: the node's picture (SSAP, SSRP) or SEQ-Y's frame (SSRS, SSAS) with
// branch y of it (blank: its whole tree).
void picture_source(State& s, const Node& node, Built& source, Graft& g);
void sequence_source(State& s, const Node& node, int k, const std::string& y, Built& source,
                     Graft& g, const std::string& who);

template <typename MakeFn>
void State::keep_source(std::size_t n, int source, int partner, MakeFn&& make) {
    if (kept(n, source) != nullptr) {
        return;
    }
    Built made = make(source, temp_name(), std::uint16_t{1});
    if (sources_kept.size() == 2) {
        const bool first_is_partner =
            sources_kept.front().node == n && sources_kept.front().source == partner;
        const auto gone = sources_kept.begin() + (first_is_partner ? 1 : 0);
        release(gone->built);
        sources_kept.erase(gone);
    }
    sources_kept.push_back(Cached{.node = n, .source = source, .built = std::move(made)});
}

// The IF rule of SA, SPSS, SPST, SPSB and SSS (l. 2880-2896): frames from m sources.
int frames_with(int m, int interpolation);
struct Pick {
    int a = 1; // the source frame, or the first of the pair
    int b = 1; // the second of the pair (r > 0)
    int r = 0; // in-between r of n (0: source a itself)
    int n = 0;
};
Pick pick(int m, int interpolation, int k);

// A UPIC array of a library form (rows 1..NU) made in core under `name`; checked first.
UpicArray upic_from_bytes(ArrayArea& area, const ArrayName& name,
                          std::span<const std::uint8_t> bytes, const std::string& what);
// An array of this kind and name already in core (read by the caller or another sequence).
std::optional<ArrayHandle> in_core(ArrayArea& area, ArrayKind kind, const std::string& name);
// A SPIC row that holds a UPIC (KIND X'01' or X'03').
bool upic_node(SpicRowKind kind);
// The part of a picture of B name b; nullptr when none.
const PicturePart* part_of(const CompletedPicture& picture, const std::string& b);

} // namespace anim::seq
