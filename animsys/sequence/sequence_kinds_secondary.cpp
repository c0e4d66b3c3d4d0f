// The secondaries that take other sequences' frames whole: thesis chapter 3 section C
// (l. 3060-3138) and docs/sequences.md "The secondaries": SSS (frames n0..nf of a sequence, NC
// times, with its own IF, l. 3066-3084) and the concatenations CSN (of unstructured pictures),
// CSC (of structured pictures of one tree) and CSV (of any), l. 3096-3138. docs/layouts.md
// section 5 gives their slots.
#include "animsys/sequence/sequence_frames_internal.h"
#include "animsys/sequence/sequence_kinds.h"
#include "emulator/core/error.h"

#include <array>

namespace anim::seq {

namespace {

std::string no_spic(const SequenceEntry&) {
    return "";
}

void resolve_sss(State& s, std::size_t n, const SequenceEntry& e, std::vector<std::string>& chain) {
    Node& node = *s.nodes[n];
    const std::size_t sub = s.resolve(e.name_at(1), chain, &node);
    node.subs = {sub};
    const Node& b = *s.nodes[sub];
    const SequenceRange f = e.frames_at(2);
    node.n0 = f.n0 == 0 ? 1 : f.n0;
    node.nf = f.nf == 0 ? b.count : f.nf;
    node.nc = f.nc == 0 ? 1 : f.nc;
    if (node.n0 > node.nf || node.nf > b.count) {
        throw emu::InputError(node.where() + ", FRAMES: N0 " + std::to_string(node.n0) + ", NF " +
                              std::to_string(node.nf) + ": SEQUENCE " + b.name + " HAS " +
                              std::to_string(b.count) + " FRAMES");
    }
    node.sources = node.nc * (node.nf - node.n0 + 1);
    node.count = frames_with(node.sources, e.p);
    s.inherit_roots(node, b);
}

Built frame_sss(State& s, std::size_t n, const SequenceEntry& e, int k, const std::string& name,
                std::uint16_t frame) {
    const Node& node = *s.nodes[n];
    const int span = node.nf - node.n0 + 1;
    const State::Make sub = [&s, &node, span](int i, const std::string& nm, std::uint16_t f) {
        const int base = node.n0 + (i - 1) % span;
        Built b = s.build(node.subs[0], base, nm, f);
        b.how = s.nodes[node.subs[0]]->name + " FRAME " + std::to_string(base) + ": " + b.how;
        return b;
    };
    return s.with_if(n, k, e.p, sub, "SELECTED FRAME", name, frame);
}

void items_in_s1(SlotItems& items) {
    items.sequence(1);
}

// CSC (l. 3112-3130): the same basic tree and node names; the extremities may differ. Every
// node the two trees share has the same father; a node in one tree only is an end node.
std::string tree_difference(const SpicArray& a, const SpicArray& b) {
    auto father_of = [](const SpicArray& s) {
        std::map<std::string, std::pair<std::string, bool>> out; // B -> (father's B, has sons)
        for (const SpicNode& n : s.nodes()) {
            out[n.name] = {n.father == 0 ? "" : s.node(n.father).name, n.son != 0};
        }
        return out;
    };
    const auto fa = father_of(a);
    const auto fb = father_of(b);
    if (a.node(SpicArray::principal_row).name != b.node(SpicArray::principal_row).name) {
        return "THE PRINCIPAL NODES DIFFER";
    }
    for (const auto& [name, f] : fa) {
        const auto other = fb.find(name);
        if (other == fb.end()) {
            if (f.second) {
                return "NODE " + name + " (NOT AN END NODE) IS MISSING FROM " + b.name();
            }
        } else if (other->second.first != f.first) {
            return "NODE " + name + " HAS FATHER " + f.first + " IN " + a.name() + " BUT " +
                   other->second.first + " IN " + b.name();
        }
    }
    for (const auto& [name, f] : fb) {
        if (fa.find(name) == fa.end() && f.second) {
            return "NODE " + name + " (NOT AN END NODE) IS MISSING FROM " + a.name();
        }
    }
    return "";
}

// l. 3096-3138: CSN's roots are all unstructured; CSC's all structured on one tree.
void check_roots(const State& s, const Node& node, SequenceCode code) {
    const std::string who = node.where();
    for (const std::size_t r : node.roots) {
        const Node& root = *s.nodes[r];
        const bool structured = root.structured_roots;
        if (code == SequenceCode::CSN && structured) {
            throw emu::InputError(who + ": CSN, BUT ITS ROOT PRIMARY SEQUENCE " + root.name +
                                  " IS STRUCTURED (USE CSC OR CSV)");
        }
        if (code == SequenceCode::CSC && !structured) {
            throw emu::InputError(who + ": CSC, BUT ITS ROOT PRIMARY SEQUENCE " + root.name +
                                  " IS UNSTRUCTURED (USE CSV)");
        }
        const Node& first = *s.nodes[node.roots[0]];
        if (code == SequenceCode::CSC && root.basis && first.basis) {
            const std::string d =
                tree_difference(SpicArray(s.area, *first.basis), SpicArray(s.area, *root.basis));
            if (!d.empty()) {
                throw emu::InputError(who + ": CSC, BUT THE ROOT PRIMARY SEQUENCES " + first.name +
                                      " AND " + root.name + " DO NOT SHARE ONE SPIC TREE: " + d +
                                      " (USE CSV)");
            }
        }
    }
}

void resolve_concatenation(State& s, std::size_t n, const SequenceEntry& e,
                           std::vector<std::string>& chain) {
    Node& node = *s.nodes[n];
    for (int i = 1; i <= e.p; ++i) {
        const std::size_t sub = s.resolve(e.name_at(i), chain, &node);
        node.subs.push_back(sub);
        node.count += s.nodes[sub]->count;
        s.inherit_roots(node, *s.nodes[sub]);
    }
    check_roots(s, node, e.code);
}

Built frame_concatenation(State& s, std::size_t n, const SequenceEntry&, int k,
                          const std::string& name, std::uint16_t frame) {
    const Node& node = *s.nodes[n];
    int at = k;
    for (const std::size_t sub : node.subs) {
        if (at <= s.nodes[sub]->count) {
            Built b = s.build(sub, at, name, frame);
            b.how = s.nodes[sub]->name + " FRAME " + std::to_string(at) + ": " + b.how;
            return b;
        }
        at -= s.nodes[sub]->count;
    }
    throw ArrayError(node.where() + ": frame " + std::to_string(k) + " is past the last");
}

void items_named(SlotItems& items) {
    for (int i = 1; i <= items.entry.p; ++i) {
        items.sequence(i);
    }
}

using C = SequenceCode;
constexpr std::array<SequenceKind, 4> kinds{{
    {C::SSS, resolve_sss, frame_sss, ConvertAs::frame_set, no_spic, items_in_s1},
    {C::CSN, resolve_concatenation, frame_concatenation, ConvertAs::frame_set, no_spic,
     items_named},
    {C::CSC, resolve_concatenation, frame_concatenation, ConvertAs::frame_set, no_spic,
     items_named},
    {C::CSV, resolve_concatenation, frame_concatenation, ConvertAs::frame_set, no_spic,
     items_named},
}};

} // namespace

std::span<const SequenceKind> secondary_kinds() {
    return kinds;
}

} // namespace anim::seq
