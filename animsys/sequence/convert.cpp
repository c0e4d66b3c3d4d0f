// R-Q4, converting a secondary sequence into a primary one: thesis chapter 3 section C ("any
// secondary sequence can be converted, on user request, into a primary sequence"; SPSB, "the
// sequence exists as a frame-set and as an angle-table-plus-SPIC", l. 3005-3041) and
// docs/layouts.md sections 5 (the entry), 6 (the frame-set item), 11 (the index rows and their
// references) and 16 (Replace). The frames are computed by the interpreter's own State
// (sequence_frames_internal.h), so that each frame's tree is at hand, and all of them are kept
// in core until the item is assembled: the thesis's frame set is "a set of completed pictures".
// Everything is checked before the first library write.
#include "animsys/sequence/convert.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/frame_set.h"
#include "animsys/core/routines.h"
#include "animsys/core/work_array.h"
#include "animsys/sequence/sequence_frames_internal.h"
#include "animsys/sequence/sequence_kinds.h"
#include "emulator/core/error.h"
#include "emulator/supervisor/charged_core.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <span>

namespace anim {

namespace {

std::string trimmed(const std::string& s) {
    const std::size_t end = s.find_last_not_of(' ');
    return end == std::string::npos ? std::string() : s.substr(0, end + 1);
}

// What the kept frames hold in core; freed whatever happens (core as it was).
struct Kept {
    explicit Kept(ArrayArea& a) : area(a) {}
    ~Kept() {
        for (const CompletedPicture& p : frames) {
            free_picture(area, p);
        }
        for (const ArrayHandle h : trees) {
            if (area.live(h)) {
                SpicArray(area, h).free_arrays();
            }
        }
    }
    Kept(const Kept&) = delete;
    Kept& operator=(const Kept&) = delete;
    ArrayArea& area;
    std::vector<CompletedPicture> frames;
    std::vector<int> tree_of;       // per frame: its tree in `trees`; -1 unstructured
    std::vector<ArrayHandle> trees; // the distinct trees, KIND X'03' nodes, NA = NU
    std::vector<int> uses;          // frames using each
    int temps = 0;
};

// The frame-set item assembled in the array area (a work array, *FSET): the directory, the
// shared tree and each frame moved into it at the offsets the item has them, then checked and
// filed from it. It outlives the frames it was assembled from (they are freed before filing).
class ItemInCore {
public:
    explicit ItemInCore(ArrayArea& area) : m_area(area) {}

    void make(std::uint32_t bytes) { m_work.emplace(m_area, "*FSET", bytes); }
    std::uint32_t address(std::uint32_t offset) const { return m_work->address(offset); }
    std::span<const std::uint8_t> view() const { return m_work->view(); }
    std::uint32_t size() const { return m_work ? m_work->size() : 0; }

private:
    ArrayArea& m_area;
    std::optional<WorkArray> m_work;
};

// A frame's tree as the item carries it (layouts.md section 6): the tree in pre-order from the
// principal node, rows renumbered 2.. (prefix and free rows dropped), UPIC nodes KIND X'03'
// with AREF 0 (their arrays are in the item, named A = the frame set), labels X'01', HFN kept,
// NA = NU, CP = 0. Two frames have the same structure exactly when these bytes are equal.
// What a FORTRAN routine building that image executes per node: the name (L, LH, ST, STH),
// the old row's number kept in a renumbering table (STH, BXLE), father, son and brother mapped
// through it (LH, AR, LH, STH each), HFN (LH, STH), KIND (IC, STC) and the loop's BXLE.
Bytes canonical_tree(emu::Supervisor& supervisor, const SpicArray& t) {
    const std::vector<SpicNode> nodes = t.nodes();
    const std::uint64_t n = nodes.size();
    const std::array<emu::OpCount, 8> per_node{{{emu::Op::L, n},
                                                {emu::Op::LH, 8 * n},
                                                {emu::Op::ST, n},
                                                {emu::Op::STH, 6 * n},
                                                {emu::Op::AR, 3 * n},
                                                {emu::Op::IC, n},
                                                {emu::Op::STC, n},
                                                {emu::Op::BXLE, 2 * n}}};
    supervisor.charge(per_node);
    std::map<int, int> row_of;
    int next = SpicArray::principal_row;
    for (const SpicNode& n : nodes) {
        row_of[n.row] = next++;
    }
    auto mapped = [&](int r) { return static_cast<std::uint16_t>(r == 0 ? 0 : row_of.at(r)); };
    const auto nu = static_cast<std::uint16_t>(nodes.size() + 1);
    Bytes b(std::size_t{nu} * spic_row_bytes, 0);
    put_u16(b, 0, nu);
    put_u16(b, 2, nu);
    for (const SpicNode& n : nodes) {
        const std::size_t at = static_cast<std::size_t>(row_of.at(n.row) - 1) * spic_row_bytes;
        const auto name = c6_name(n.name);
        std::copy(name.begin(), name.end(), b.begin() + static_cast<std::ptrdiff_t>(at));
        put_u16(b, at + 6, mapped(n.father));
        put_u16(b, at + 8, mapped(n.son));
        put_u16(b, at + 10, static_cast<std::uint16_t>(n.hinge));
        put_u16(b, at + 12, mapped(n.brother));
        b[at + 14] = static_cast<std::uint8_t>(
            n.kind == SpicRowKind::label ? SpicRowKind::label : SpicRowKind::frame_set);
    }
    return b;
}

Bytes tree_bytes(ArrayArea& area, ArrayHandle h) {
    const auto v = area.storage().view(
        area.address(h), std::uint32_t{SpicArray(area, h).rows_used()} * spic_row_bytes);
    return {v.begin(), v.end()};
}

std::string temp_tree_name(ArrayArea& area, int& temps) {
    const std::vector<BlockInfo> blocks = area.blocks();
    for (;;) {
        std::string c = std::to_string(++temps);
        c = "ZT" + std::string(4 - std::min<std::size_t>(4, c.size()), '0') + c;
        if (std::none_of(blocks.begin(), blocks.end(),
                         [&](const BlockInfo& b) { return b.name.rfind(c, 0) == 0; })) {
            return c;
        }
    }
}

// The tree of a frame: one of the distinct trees kept, or a new one (loaded, so checked).
// Each kept tree is compared with it as a FORTRAN loop would: the lengths (LH, CH, BC), then,
// when they agree, a word at a time (L, C, BC not taken, BXLE) up to the first that differs.
int tree_index(Kept& kept, const SpicArray& tree) {
    emu::Supervisor& supervisor = kept.area.supervisor();
    const Bytes b = canonical_tree(supervisor, tree);
    for (std::size_t i = 0; i < kept.trees.size(); ++i) {
        const Bytes kept_tree = tree_bytes(kept.area, kept.trees[i]);
        std::uint64_t words = 0;
        if (kept_tree.size() == b.size()) {
            const auto at = std::mismatch(b.begin(), b.end(), kept_tree.begin()).first;
            words = std::min<std::uint64_t>(static_cast<std::uint64_t>(at - b.begin()) / 4 + 1,
                                            b.size() / 4);
        }
        const std::array<emu::OpCount, 7> compare{{{emu::Op::LH, 1},
                                                   {emu::Op::CH, 1},
                                                   {emu::Op::BC_taken, 1},
                                                   {emu::Op::L, words},
                                                   {emu::Op::C, words},
                                                   {emu::Op::BC_not_taken, words},
                                                   {emu::Op::BXLE, words}}};
        supervisor.charge(compare);
        if (kept_tree == b) {
            ++kept.uses[i];
            return static_cast<int>(i);
        }
    }
    const SpicArray made = SpicArray::load(kept.area, temp_tree_name(kept.area, kept.temps), b);
    kept.trees.push_back(made.handle());
    kept.uses.push_back(1);
    return static_cast<int>(kept.trees.size() - 1);
}

[[noreturn]] void refuse(const std::string& who, const std::string& where, const std::string& why) {
    throw emu::InputError(who + (where.empty() ? "" : ", " + where) + ": " + why);
}

// The item of section 6 from the kept frames, assembled in core. The shared tree is the one most
// frames use (the earliest on a tie); the others' frames carry their own. First every frame's
// length (its UPIC arrays found by name), then the item made, the directory stored into it, and
// the trees and arrays moved in: each array by the array I/O routine's move (charged as
// item_bytes is), the trees by the move loop, each frame's header word by an ST.
void assemble(Kept& kept, bool structured, int& own_trees, ItemInCore& out) {
    ArrayArea& area = kept.area;
    std::size_t shared_at = 0;
    std::uint32_t shared_bytes = 0;
    if (structured) {
        shared_at = static_cast<std::size_t>(std::max_element(kept.uses.begin(), kept.uses.end()) -
                                             kept.uses.begin());
        shared_bytes = static_cast<std::uint32_t>(tree_bytes(area, kept.trees[shared_at]).size());
    }
    struct Frame {
        std::vector<ArrayHandle> arrays; // in the item's order
        std::size_t tree = 0;
        bool own_tree = false;
        std::uint32_t tree_bytes = 0;
        std::uint32_t length = 0;
    };
    const auto upic_bytes = [&](ArrayHandle h) {
        return std::uint32_t{UpicArray(area, h).rows_used()} * upic_row_bytes;
    };
    std::vector<Frame> frames;
    std::vector<std::uint32_t> lengths;
    own_trees = 0;
    for (std::size_t k = 0; k < kept.frames.size(); ++k) {
        const CompletedPicture& p = kept.frames[k];
        Frame f;
        if (!structured) {
            f.arrays.push_back(p.parts.at(0).handle);
            f.length = upic_bytes(f.arrays[0]);
        } else {
            f.tree = static_cast<std::size_t>(kept.tree_of[k]);
            const Bytes tree = tree_bytes(area, kept.trees[f.tree]);
            std::vector<std::string> order; // the X'03' nodes in ascending row order
            for (std::size_t at = spic_row_bytes; at < tree.size(); at += spic_row_bytes) {
                if (tree[at + 14] == static_cast<std::uint8_t>(SpicRowKind::frame_set)) {
                    order.push_back(trimmed(c6_text(std::span(tree).subspan(at, 6))));
                }
            }
            charges::rows_listed(area.supervisor(), tree.size() / spic_row_bytes - 1, order.size());
            if (order.size() != p.parts.size()) {
                throw ArrayError("frame " + std::to_string(k + 1) + " has " +
                                 std::to_string(p.parts.size()) + " UPIC arrays but its tree " +
                                 std::to_string(order.size()) + " UPIC nodes");
            }
            f.own_tree = f.tree != shared_at;
            f.tree_bytes = f.own_tree ? static_cast<std::uint32_t>(tree.size()) : 0;
            own_trees += f.own_tree ? 1 : 0;
            f.length = 4 + f.tree_bytes;
            for (const std::string& b : order) {
                const PicturePart* part = seq::part_of(p, b);
                charges::names_compared(
                    area.supervisor(), part == nullptr
                                           ? p.parts.size()
                                           : static_cast<std::uint64_t>(part - p.parts.data()) + 1);
                if (part == nullptr) {
                    throw ArrayError("frame " + std::to_string(k + 1) + " has no array for node " +
                                     b);
                }
                f.arrays.push_back(part->handle);
                f.length += upic_bytes(part->handle);
            }
        }
        lengths.push_back(f.length);
        frames.push_back(std::move(f));
    }
    const Bytes directory = FrameSetDirectory::directory_bytes(
        structured ? FrameSetKind::structured : FrameSetKind::unstructured, shared_bytes, lengths);
    std::uint32_t total = static_cast<std::uint32_t>(directory.size()) + shared_bytes;
    for (const std::uint32_t l : lengths) {
        total += l;
    }
    out.make(total);
    emu::CoreStorage& core = area.storage();
    emu::ChargedCore charged(area.supervisor());
    core.store_bytes(out.address(0), directory);
    std::uint32_t at = static_cast<std::uint32_t>(directory.size());
    const auto move_tree = [&](ArrayHandle h, std::uint32_t bytes) {
        core.store_bytes(out.address(at), core.view(area.address(h), bytes));
        charged.charge_move(bytes, true);
        at += bytes;
    };
    if (structured) {
        move_tree(kept.trees[shared_at], shared_bytes);
    }
    for (const Frame& f : frames) {
        if (structured) {
            const std::array<std::uint8_t, 4> word{
                0, static_cast<std::uint8_t>(f.own_tree ? 1 : 0),
                static_cast<std::uint8_t>(f.arrays.size() >> 8),
                static_cast<std::uint8_t>(f.arrays.size() & 0xFFU)};
            core.store_bytes(out.address(at), word);
            area.supervisor().charge(emu::Op::ST);
            at += 4;
            if (f.own_tree) {
                move_tree(kept.trees[f.tree], f.tree_bytes);
            }
        }
        for (const ArrayHandle h : f.arrays) {
            const UpicArray u(area, h);
            u.move_item_to(out.address(at));
            at += upic_bytes(h);
        }
    }
}

// The SPIC the chain's root primaries were made from, when they all name the same one.
std::string base_spic_of(const seq::State& s, Libraries& libraries) {
    std::string base;
    for (const std::size_t r : s.nodes[0]->roots) {
        const SequenceEntry e = s.entry(*s.nodes[r]);
        const std::string spic = seq::kind_of(e.code).root_spic(e);
        if (spic.empty() || (!base.empty() && spic != base)) {
            return "";
        }
        base = spic;
    }
    const auto row = base.empty() ? std::nullopt : libraries.find(IndexId::spic, base);
    return row && row->kind == 0x01 ? base : "";
}

// The references the old entry holds (layouts.md section 11): what its slots may name, kept
// where ANIM.XREF shows the entry among the dependants.
std::vector<ItemRef> held_references(Libraries& libraries, const SequenceEntry& e,
                                     const ItemRef& self) {
    seq::SlotItems candidates{.libraries = libraries, .entry = e};
    seq::kind_of(e.code).slot_items(candidates);
    std::vector<ItemRef> held;
    for (const ItemRef& c : candidates.items) {
        const std::vector<ItemRef> d = libraries.dependants(c);
        if (std::find(d.begin(), d.end(), self) != d.end() &&
            std::find(held.begin(), held.end(), c) == held.end()) {
            held.push_back(c);
        }
    }
    return held;
}

} // namespace

void seq::SlotItems::picture(int slot) {
    const PicName p = entry.pic_at(slot);
    if (!p.b.empty()) {
        item({IndexId::upic, p.a, p.b});
        return;
    }
    item({IndexId::spic, p.a, ""});
    for (const IndexRow& r : libraries.list(IndexId::seqfs)) {
        if (r.name == p.a) {
            item({IndexId::seqfs, r.name, r.name2});
        }
    }
}

std::string Conversion::text() const {
    const std::string library = structured ? "ANIM.SPIC.LIB" : "ANIM.UPIC.LIB";
    std::string t = "SEQUENCE " + sequence + " (" + std::string(sequence_mnemonic(from)) +
                    ") CONVERTED TO " + std::string(sequence_mnemonic(to)) + ", " +
                    std::to_string(sequence_frames) + " FRAMES\n";
    t += "  FRAME SET " + frame_set + " (" + (structured ? "STRUCTURED" : "UNSTRUCTURED") +
         (base_spic.empty() ? "" : ", BASE SPIC " + base_spic) + "): " + std::to_string(frames) +
         " FRAMES, " + std::to_string(own_trees) + " WITH A TREE OF THEIR OWN, " +
         std::to_string(item_bytes) + " BYTES IN " + library + "\n";
    t += "  CORE FOR THE FRAMES " + std::to_string(core_peak) + " BYTES; CPU " +
         std::to_string(compute_cpu_ns / 1'000'000) + " MS COMPUTING, " +
         std::to_string(cpu_ns / 1'000'000) + " MS IN ALL; ELAPSED " +
         std::to_string(elapsed_ns / 1'000'000) + " MS\n";
    auto list = [](const std::vector<ItemRef>& refs) {
        std::string s;
        for (const ItemRef& r : refs) {
            s += (s.empty() ? "" : ", ") + item_text(r);
        }
        return s.empty() ? std::string("NONE") : s;
    };
    t += "  REFERENCES DROPPED: " + list(dropped) + "\n  REFERENCES ADDED: " + list(added) + "\n";
    return t;
}

namespace {

// Checks first: the names, the entry and its code, the frame set's name. Returns the entry.
SequenceEntry checked_entry(emu::Supervisor& supervisor, Libraries& libraries, Conversion& c,
                            const std::string& who) {
    try {
        (void)c6_name(c.sequence);
        (void)c6_name(c.frame_set);
    } catch (const ArrayError& e) {
        refuse(who, "", e.what());
    }
    if (!libraries.find(IndexId::seq, c.sequence)) {
        refuse(who, "", "SEQUENCE " + c.sequence + " IS NOT IN THE LIBRARY");
    }
    std::vector<std::uint8_t> bytes;
    for (const Bytes& r : libraries.fetch_sequence(c.sequence)) {
        bytes.insert(bytes.end(), r.begin(), r.end());
    }
    charges::sequence_decode(supervisor, bytes.size() / sequence_row_bytes);
    const SequenceEntry old = decode(bytes);
    c.from = old.code;
    if (seq::kind_of(c.from).convert == seq::ConvertAs::refused) {
        refuse(who, "",
               "SEQUENCE " + c.sequence + " IS " + std::string(sequence_mnemonic(c.from)) +
                   ", ALREADY A PRIMARY SEQUENCE");
    }
    const std::string taken = "THE FRAME-SET NAME " + c.frame_set + " IS TAKEN: ";
    if (const auto r = libraries.find(IndexId::spic, c.frame_set)) {
        refuse(who, "",
               taken + "ANIM.SPIC.INDEX ROW " + std::to_string(r->row) +
                   (r->kind == 0x02 ? " (A FRAME SET)" : " (A SPIC)"));
    }
    if (const auto r = libraries.find(IndexId::upic, c.frame_set, "")) {
        refuse(who, "", taken + "ANIM.UPIC.INDEX ROW " + std::to_string(r->row));
    }
    for (const IndexRow& r : libraries.list(IndexId::seqfs)) {
        if (r.name == c.frame_set) {
            refuse(who, "", taken + "ANIM.SEQFS.INDX ROW " + std::to_string(r.row));
        }
    }
    return old;
}

// SPSB: the key frames, from which its in-betweens are made (R-A5), because the interpreter
// requires an SPSB's frame set and table to agree (l. 3035-3041).
void keep_key_frames(ArrayArea& area, const seq::Node& top, const std::string& name, Kept& kept,
                     std::string& where) {
    const SpicArray spic(area, *top.spic);
    const AngleTable table(area, *top.table);
    for (int key = 1; key <= table.key_frames_used(); ++key) {
        where = "KEY FRAME " + std::to_string(key);
        FrameResult r =
            compute_pose(area, spic, table, column_values(area, table, key), name,
                         static_cast<std::uint16_t>(key), "column " + std::to_string(key));
        kept.frames.push_back(std::move(r.picture));
        kept.tree_of.push_back(tree_index(kept, spic));
    }
}

// Every frame, as the interpreter makes it; all structured or all unstructured.
void keep_frames(seq::State& state, const std::string& name, Kept& kept, std::string& where) {
    ArrayArea& area = state.area;
    for (int k = 1; k <= state.nodes[0]->count; ++k) {
        where = "FRAME " + std::to_string(k);
        seq::Built b = state.build(0, k, name, static_cast<std::uint16_t>(k));
        kept.frames.push_back(std::move(b.picture));
        b.picture.parts.clear(); // kept's now
        int t = -1;
        try {
            if (b.tree) {
                t = tree_index(kept, SpicArray(area, *b.tree));
            }
        } catch (...) {
            state.release(b);
            throw;
        }
        state.release(b); // its own tree, if it has one
        kept.tree_of.push_back(t);
        if ((t >= 0) != (kept.tree_of.front() >= 0)) {
            throw emu::InputError(
                "ITS FRAMES MIX STRUCTURED AND UNSTRUCTURED PICTURES (FRAME 1 IS " +
                std::string(kept.tree_of.front() >= 0 ? "" : "UN") +
                "STRUCTURED); A FRAME SET HOLDS ONE KIND");
        }
    }
}

// The item of the frames, every frame computed and kept in core (in `kept`, which the caller
// frees after the CPU time is taken) until it is assembled.
void frames_item(seq::State& state, Conversion& c, Kept& kept, const std::string& who,
                 ItemInCore& item) {
    ArrayArea& area = state.area;
    const std::string& name = c.frame_set;
    const std::uint32_t in_use = area.usage().in_use;
    std::string where;
    try {
        if (seq::kind_of(c.from).convert == seq::ConvertAs::key_frames) {
            keep_key_frames(area, *state.nodes[0], name, kept, where);
        } else {
            keep_frames(state, name, kept, where);
        }
        where.clear();
        c.core_peak = area.usage().in_use - in_use;
        c.structured = kept.tree_of.front() >= 0;
        c.frames = static_cast<int>(kept.frames.size());
        assemble(kept, c.structured, c.own_trees, item);
        charges::item_check(area.supervisor(), FrameSetDirectory::check_item(name, item.view()));
    } catch (const CoreFullError& e) {
        refuse(who, where, std::string("CORE FULL (") + e.what() + ")");
    } catch (const ArrayError& e) {
        refuse(who, where, e.what());
    } catch (const emu::InputError& e) {
        refuse(who, where, e.what());
    }
}

// The rewritten entry: SPSB of an SPST's key frames, else SPSS or SA of the frame set, IF 0.
SequenceEntry rewritten(Conversion& c, const SequenceEntry& old, const seq::Node& top) {
    const std::string& name = c.frame_set;
    if (seq::kind_of(c.from).convert == seq::ConvertAs::key_frames) {
        c.to = SequenceCode::SPSB;
        c.base_spic = old.name_at(1);
        c.sequence_frames = top.count;
        return SequenceEntry::spsb(c.sequence, name, old.name_at(1), old.name_at(2), old.p);
    }
    c.sequence_frames = c.frames;
    if (c.structured) {
        c.to = SequenceCode::SPSS;
        return SequenceEntry::spss(c.sequence, name, c.base_spic, 0);
    }
    c.to = SequenceCode::SA;
    c.base_spic.clear();
    return SequenceEntry::sa(c.sequence, name, 0);
}

// The library: the item, its SEQFS row, then the entry; a failure takes the item back.
void file_conversion(Libraries& libraries, Conversion& c, const Bytes& item,
                     const std::vector<Bytes>& rows) {
    const IndexId picture = c.structured ? IndexId::spic : IndexId::upic;
    const ItemRef fs{IndexId::seqfs, c.frame_set, c.base_spic};
    std::array<std::uint8_t, 8> specific{};
    put_h(specific, static_cast<std::uint16_t>(c.frames));
    bool stored = false;
    bool filed = false;
    try {
        c.picture_row = libraries.store(
            {.index = picture, .kind = 0x02, .name = c.frame_set, .specific = specific}, item);
        stored = true;
        c.seqfs_row = libraries.add_frame_set(c.frame_set, c.base_spic, c.structured);
        filed = true;
        if (!c.base_spic.empty()) {
            // layouts.md section 11: SPIC.INDEX's REFS counts the SEQFS rows of its frame sets.
            libraries.add_reference({IndexId::spic, c.base_spic, ""}, fs);
            c.added.push_back({IndexId::spic, c.base_spic, ""});
        }
        // Replace::shared_change: the user asked for the conversion, and every dependant keeps
        // seeing the same frames (R-S10); DON'T MODIFY would forbid converting any sequence an
        // activity already uses, the very case where recomputation costs most.
        c.sequence_row = libraries.store_sequence(c.sequence, static_cast<std::uint8_t>(c.to), rows,
                                                  static_cast<std::uint16_t>(c.sequence_frames),
                                                  Replace::shared_change);
    } catch (...) {
        // Best effort: the frame set goes again, so the old entry stays the whole truth.
        try {
            if (filed) {
                libraries.remove(fs);
            }
            if (stored) {
                libraries.remove({picture, c.frame_set, ""});
            }
        } catch (const emu::InputError&) {
        }
        throw;
    }
}

// The new entry's references raised, the old one's it no longer has let go.
void move_references(Libraries& libraries, Conversion& c, const SequenceEntry& made,
                     const std::vector<ItemRef>& held) {
    const ItemRef self{IndexId::seq, c.sequence, ""};
    std::vector<ItemRef> wanted{{IndexId::seqfs, c.frame_set, c.base_spic}};
    if (c.to == SequenceCode::SPSB) {
        wanted.push_back({IndexId::spic, made.name_at(2), ""});
        wanted.push_back({IndexId::angt, made.name_at(3), ""});
    } else if (!c.base_spic.empty()) {
        wanted.push_back({IndexId::spic, c.base_spic, ""}); // SPSS S2, as the deck counts it
    }
    for (const ItemRef& r : wanted) {
        if (std::find(held.begin(), held.end(), r) == held.end()) {
            libraries.add_reference(r, self);
            c.added.push_back(r);
        }
    }
    for (const ItemRef& r : held) {
        if (std::find(wanted.begin(), wanted.end(), r) == wanted.end()) {
            libraries.drop_reference(r, self);
            c.dropped.push_back(r);
        }
    }
}

} // namespace

Conversion convert_to_primary(ArrayArea& area, Libraries& libraries, std::string_view sequence,
                              std::string_view frame_set, InbetweenMethod method) {
    const Entry called(area, Group::measure);
    emu::Supervisor& sup = area.supervisor();
    const emu::Ticks t0 = sup.now();
    const emu::Ticks cpu0 = sup.cpu().total_ns();
    Conversion c;
    c.sequence = std::string(sequence);
    c.frame_set = frame_set.empty() ? c.sequence : std::string(frame_set);
    const std::string who = "CONVERT SEQUENCE " + c.sequence;
    const SequenceEntry old = checked_entry(sup, libraries, c, who);

    // Every frame into core (R-Q1's "potential pictures" made actual), the interpreter's way.
    ItemInCore item(area);
    SequenceEntry made;
    {
        seq::State state(area, libraries, method);
        std::vector<std::string> chain;
        try {
            (void)state.resolve(c.sequence, chain, nullptr);
        } catch (const ArrayError& e) {
            refuse(who, "", e.what());
        } catch (const emu::InputError& e) {
            refuse(who, "", e.what());
        }
        Kept kept(area);
        frames_item(state, c, kept, who, item);
        c.compute_cpu_ns = sup.cpu().total_ns() - cpu0;
        c.base_spic = base_spic_of(state, libraries);
        made = rewritten(c, old, *state.nodes[0]);
        c.item_bytes = item.size();
    } // the kept frames and what the interpreter read are freed here; the item stays
    // The converted entry made in core (a sequence table's rows) and filed from there.
    const std::vector<Bytes> rows = rows_made_in_core(area, made);
    const std::vector<ItemRef> held =
        held_references(libraries, old, ItemRef{IndexId::seq, c.sequence, ""});
    // Filed from the item in core (the library's output buffer takes it from there).
    file_conversion(libraries, c, Bytes(item.view().begin(), item.view().end()), rows);
    move_references(libraries, c, made, held);
    c.cpu_ns = sup.cpu().total_ns() - cpu0;
    c.elapsed_ns = sup.now() - t0;
    return c;
}

} // namespace anim
