// The structural secondaries as the interpreter reads them: thesis chapter 3 section C
// (5.1)-(5.2), l. 3140-3338 and figs 3.14-3.17, and docs/sequences.md "The secondaries": SSDP
// (delete a branch), SSAP (add a picture), SSRP (replace a node or branch by a picture), SSRS
// (replace a branch by SEQ-Y's) and SSAS (add SEQ-Y's branch). Each plans the edit of one frame;
// the tree is rebuilt by sequence_frames_structural.cpp. docs/layouts.md section 5 gives their
// slots.
#include "animsys/sequence/sequence_frames_internal.h"
#include "animsys/sequence/sequence_kinds.h"
#include "emulator/core/error.h"

#include <array>

namespace anim::seq {

namespace {

std::string no_spic(const SequenceEntry&) {
    return "";
}

// SSAP, SSRP: the picture of S3-S4, a UPIC or a SPIC (at rest), read in.
void resolve_with_picture(State& s, std::size_t n, const SequenceEntry& e,
                          std::vector<std::string>& chain) {
    resolve_structural_base(s, n, e, chain, 5);
    Node& node = *s.nodes[n];
    node.pic = e.pic_at(3);
    if (node.pic.b.empty()) {
        node.pic_spic = s.spic_with_upics(node.pic.a, node.where()).handle();
    } else {
        node.upic_x = s.upic(node.pic, node.where()).handle();
    }
}

// SSRS, SSAS: SEQ-Y (S3), whose frames must be structured.
void resolve_with_sequence(State& s, std::size_t n, const SequenceEntry& e,
                           std::vector<std::string>& chain) {
    resolve_structural_base(s, n, e, chain, 5);
    Node& node = *s.nodes[n];
    const std::size_t y = s.resolve(e.name_at(3), chain, &node);
    node.subs.push_back(y);
    s.inherit_roots(node, *s.nodes[y]);
    if (s.nodes[y]->unstructured_roots) {
        throw emu::InputError(node.where() + ": SEQ-Y " + s.nodes[y]->name +
                              " HAS UNSTRUCTURED FRAMES; ITS BRANCH CANNOT BE TAKEN");
    }
}

void resolve_ssdp(State& s, std::size_t n, const SequenceEntry& e,
                  std::vector<std::string>& chain) {
    resolve_structural_base(s, n, e, chain, 3);
}

StructuralEdit plan_ssdp(State&, const Node&, const SequenceEntry&, int, Built&,
                         const std::string&) {
    return {.what = Edit::delete_branch, .grafts = false, .graft = {}};
}

Built frame_ssdp(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                 std::uint16_t frame) {
    return structural_frame(s, n, e, k, name, frame, plan_ssdp);
}

StructuralEdit plan_ssap(State& s, const Node& node, const SequenceEntry& e, int, Built& source,
                         const std::string&) {
    StructuralEdit edit{.what = Edit::add_son, .grafts = true, .graft = {}};
    picture_source(s, node, source, edit.graft);
    edit.graft.hinge = e.hinge_at(6);
    return edit;
}

Built frame_ssap(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                 std::uint16_t frame) {
    return structural_frame(s, n, e, k, name, frame, plan_ssap);
}

// SSRP's bits: X'01' replaces X's branch (else the node alone), X'02' takes Y's branch; node Y
// (S6) of the picture, blank for its root.
StructuralEdit plan_ssrp(State& s, const Node& node, const SequenceEntry& e, int, Built& source,
                         const std::string& who) {
    StructuralEdit edit{.what = (e.p & ssrp_replace_branch_x) != 0 ? Edit::replace_branch
                                                                   : Edit::replace_node,
                        .grafts = true,
                        .graft = {}};
    Graft& g = edit.graft;
    picture_source(s, node, source, g);
    g.whole_branch = (e.p & ssrp_take_branch_y) != 0;
    g.hinge = e.hinge_at(7);
    const std::string y = e.name_at(6);
    if (y.empty()) {
        return edit;
    }
    if (g.root == 0) {
        if (y != node.pic.b) {
            throw emu::InputError(who + ": NODE " + y + " IS NOT IN UPIC " + node.pic.a + "." +
                                  node.pic.b);
        }
        return edit;
    }
    const auto yn = SpicArray(s.area, *source.tree).find(y);
    if (!yn) {
        throw emu::InputError(who + ": NODE " + y + " IS NOT IN SPIC " + node.pic.a);
    }
    g.root = yn->row;
    return edit;
}

Built frame_ssrp(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                 std::uint16_t frame) {
    return structural_frame(s, n, e, k, name, frame, plan_ssrp);
}

// SSRS and SSAS graft frame k of the sequence in slot 4 at the hinge in slot 6; they differ only
// in whether the graft replaces the branch or is added as a son.
StructuralEdit plan_sequence_graft(Edit what, State& s, const Node& node, const SequenceEntry& e,
                                   int k, Built& source, const std::string& who) {
    StructuralEdit edit{.what = what, .grafts = true, .graft = {}};
    sequence_source(s, node, k, e.name_at(4), source, edit.graft, who);
    edit.graft.hinge = e.hinge_at(6);
    return edit;
}

StructuralEdit plan_ssrs(State& s, const Node& node, const SequenceEntry& e, int k, Built& source,
                         const std::string& who) {
    return plan_sequence_graft(Edit::replace_branch, s, node, e, k, source, who);
}

Built frame_ssrs(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                 std::uint16_t frame) {
    return structural_frame(s, n, e, k, name, frame, plan_ssrs);
}

StructuralEdit plan_ssas(State& s, const Node& node, const SequenceEntry& e, int k, Built& source,
                         const std::string& who) {
    return plan_sequence_graft(Edit::add_son, s, node, e, k, source, who);
}

Built frame_ssas(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                 std::uint16_t frame) {
    return structural_frame(s, n, e, k, name, frame, plan_ssas);
}

void items_in_s1(SlotItems& items) {
    items.sequence(1);
}

void items_with_picture(SlotItems& items) {
    items.sequence(1);
    items.picture(3);
}

void items_with_sequence(SlotItems& items) {
    items.sequence(1);
    items.sequence(3);
}

using C = SequenceCode;
constexpr ConvertAs fs = ConvertAs::frame_set;
constexpr std::array<SequenceKind, 5> kinds{{
    {C::SSDP, resolve_ssdp, frame_ssdp, fs, no_spic, items_in_s1},
    {C::SSAP, resolve_with_picture, frame_ssap, fs, no_spic, items_with_picture},
    {C::SSRP, resolve_with_picture, frame_ssrp, fs, no_spic, items_with_picture},
    {C::SSRS, resolve_with_sequence, frame_ssrs, fs, no_spic, items_with_sequence},
    {C::SSAS, resolve_with_sequence, frame_ssas, fs, no_spic, items_with_sequence},
}};

} // namespace

std::span<const SequenceKind> structural_kinds() {
    return kinds;
}

} // namespace anim::seq
