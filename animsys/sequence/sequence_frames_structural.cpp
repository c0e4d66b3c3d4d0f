// The structural secondaries: thesis chapter 3 section C (5.1)-(5.2), l. 3140-3338 and figs
// 3.14-3.17: SSDP (delete a branch, fig 3.14), SSAP (add sub-pictures, fig 3.15), SSRP (replace
// a node or branch by a node or branch of another picture, fig 3.16), SSRS (replace branch X of
// SEQ-SV's frames by branch Y of SEQ-Y's frames, the replacement's hinge pointer adjusted so
// that its pivot mates with the hinge, fig 3.17) and SSAS (add branch Y of SEQ-Y to node X),
// each over the frame range (n0, NC, nf) of its base; docs/layouts.md section 5. Each modified
// frame gets a tree of its own: a SPIC array in core rebuilt from the base frame's tree with
// "new pointers in the tree structure" (l. 3206-3210); its parts are the base frame's arrays
// and copies of the added ones, translated so that each added pivot lies on its hinge. What each
// code grafts where is its descriptor's (sequence_kinds_structural.cpp).
#include "animsys/core/core_charges.h"
#include "animsys/picture/short_math.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"
#include "animsys/sequence/sequence_frames_internal.h"
#include "emulator/core/error.h"

#include <algorithm>
#include <array>
#include <set>

namespace anim::seq {

namespace {

int emit(SpicArray& to, int father, const std::string& b, const std::string& a, SpicRowKind kind,
         int hinge) {
    if (father == 0) {
        to.set_principal(b, a);
        return SpicArray::principal_row;
    }
    if (kind == SpicRowKind::label) {
        return to.add_label(father, b);
    }
    return a.empty() ? to.add_standalone_son(father, b, hinge) : to.add_son(father, b, a, hinge);
}

// The search a FORTRAN routine makes of a list of names up to the one found at `found_at`, or
// over all of it when the name is not there (-1).
std::uint64_t searched(std::size_t size, std::ptrdiff_t found_at) {
    return found_at < 0 ? size : static_cast<std::uint64_t>(found_at) + 1;
}

// A base row renumbered into the new tree: the skip test (CLI, BC not taken), the father's
// new row through the renumbering table (LH, AR, LH), the row's own entry stored (STH), BXLE.
constexpr std::array<emu::OpCount, 6> renumber_profile{{{emu::Op::CLI, 1},
                                                        {emu::Op::BC_not_taken, 1},
                                                        {emu::Op::LH, 2},
                                                        {emu::Op::AR, 1},
                                                        {emu::Op::STH, 1},
                                                        {emu::Op::BXLE, 1}}};

} // namespace

void resolve_structural_base(State& s, std::size_t n, const SequenceEntry& e,
                             std::vector<std::string>& chain, int frames_slot) {
    Node& node = *s.nodes[n];
    const std::string who = node.where();
    const std::size_t base = s.resolve(e.name_at(1), chain, &node);
    node.subs = {base};
    s.inherit_roots(node, *s.nodes[base]);
    const Node& b = *s.nodes[base];
    if (b.unstructured_roots) {
        throw emu::InputError(who + ": " + std::string(sequence_mnemonic(e.code)) +
                              " MODIFIES THE SPIC OF A STRUCTURED SEQUENCE, " + "BUT " + b.name +
                              " HAS UNSTRUCTURED FRAMES");
    }
    const SequenceRange f = e.frames_at(frames_slot);
    const int n0 = f.n0 == 0 ? 1 : f.n0;
    const int nf = f.nf == 0 ? b.count : f.nf;
    const int nc = f.nc == 0 ? 1 : f.nc;
    node.first = n0;
    node.last = n0 + nc * (nf - n0 + 1) - 1;
    if (n0 > nf || node.last > b.count) {
        throw emu::InputError(who + ", FRAMES: N0 " + std::to_string(n0) + ", NF " +
                              std::to_string(nf) + ", NC " + std::to_string(nc) + " REACH FRAME " +
                              std::to_string(node.last) + "; SEQUENCE " + b.name + " HAS " +
                              std::to_string(b.count) + " FRAMES");
    }
    node.count = b.count;
}

namespace {

// The edit of one frame, in steps: the new tree (base rows and graft rows), its B names
// checked, the base's arrays kept or freed, the parts of the result, the grafts placed.
class FrameEdit {
public:
    FrameEdit(State& s, const Built& base, const std::string& x, Edit what, const Graft* graft,
              const std::string& who);
    // `base` is consumed (its arrays become the result's or are freed).
    Built run(Built& base);

private:
    int put_graft(int father);
    void emit_tree();
    void check_names() const;
    void keep_base_parts(Built& base) const;
    void make_parts(const Built& base, Built& out);
    void place(const Built& out, int row) const;

    State& m_s;
    ArrayArea& m_area;
    SpicArray m_t; // the base frame's tree
    SpicNode m_x;
    Edit m_what;
    const Graft* m_graft;
    const std::string& m_who;
    std::set<int> m_skip;          // base rows that go
    std::vector<int> m_graft_rows; // the graft's rows, its root first
    std::optional<SpicArray> m_src_tree;
    int m_hinge = 0;
    std::optional<SpicArray> m_n;    // the new tree
    std::map<int, int> m_from_base;  // new row -> base row
    std::map<int, int> m_from_graft; // new row -> source row (0: the single UPIC)
    std::vector<UpicArray> m_copies;
    int m_graft_root = 0;
};

SpicNode node_x(const SpicArray& t, const std::string& x, Edit what, const std::string& who) {
    std::optional<SpicNode> xn = t.find(x);
    if (!xn) {
        throw emu::InputError(who + ": NODE " + x + " IS NOT IN THE FRAME'S SPIC");
    }
    if (what == Edit::delete_branch && xn->row == SpicArray::principal_row) {
        throw emu::InputError(who + ": NODE " + x +
                              " IS THE PRINCIPAL NODE; DELETING ITS BRANCH LEAVES NO PICTURE");
    }
    return *xn;
}

FrameEdit::FrameEdit(State& s, const Built& base, const std::string& x, Edit what,
                     const Graft* graft, const std::string& who)
    : m_s(s), m_area(s.area), m_t(s.area, *base.tree), m_x(node_x(m_t, x, what, who)), m_what(what),
      m_graft(graft), m_who(who) {
    if (what == Edit::delete_branch || what == Edit::replace_branch) {
        const std::vector<int> rows = spic_ops::branch_rows(m_t, m_x.row);
        m_skip.insert(rows.begin(), rows.end());
    }
    if (graft && graft->root != 0) {
        m_src_tree.emplace(m_area, *graft->source->tree);
        m_graft_rows = graft->whole_branch ? spic_ops::branch_rows(*m_src_tree, graft->root)
                                           : std::vector<int>{graft->root};
    }
    m_hinge = graft && graft->hinge != 0 ? graft->hinge : m_x.hinge;
}

int FrameEdit::put_graft(int father) {
    SpicArray& n = *m_n;
    if (!m_src_tree) {
        m_graft_root =
            emit(n, father, m_graft->upic.b, m_graft->upic.a, SpicRowKind::upic, m_hinge);
        m_from_graft[m_graft_root] = 0;
        return m_graft_root;
    }
    std::map<int, int> gm;
    for (const int r : m_graft_rows) {
        const SpicNode g = m_src_tree->node(r);
        const bool root = r == m_graft->root;
        const int row = emit(n, root ? father : gm.at(g.father), g.name, g.a_name, g.kind,
                             root ? m_hinge : g.hinge);
        gm[r] = row;
        m_from_graft[row] = r;
    }
    m_graft_root = gm.at(m_graft->root);
    return m_graft_root;
}

// The base's rows in order, X replaced or its branch skipped, the graft put in.
void FrameEdit::emit_tree() {
    std::map<int, int> m; // base row -> new row
    for (const SpicNode& b : m_t.nodes()) {
        m_area.supervisor().charge(renumber_profile);
        const bool replaced =
            b.row == m_x.row && (m_what == Edit::replace_node || m_what == Edit::replace_branch);
        if (m_skip.count(b.row) != 0 && !replaced) {
            continue;
        }
        const int father = b.father == 0 ? 0 : m.at(b.father);
        if (replaced) {
            m[b.row] = put_graft(father);
            continue;
        }
        const int row = emit(*m_n, father, b.name, b.a_name, b.kind, b.hinge);
        m[b.row] = row;
        m_from_base[row] = b.row;
    }
    if (m_what == Edit::add_son) {
        (void)put_graft(m.at(m_x.row)); // the youngest son of X
    }
}

// The arrays of a frame are named by B: B names must differ.
void FrameEdit::check_names() const {
    std::set<std::string> names;
    const std::vector<SpicNode> nodes = m_n->nodes();
    // Each UPIC node's name compared with those of the ones before it: n(n - 1)/2 names.
    const auto upics = static_cast<std::uint64_t>(std::count_if(
        nodes.begin(), nodes.end(), [](const SpicNode& v) { return upic_node(v.kind); }));
    charges::rows_listed(m_area.supervisor(), nodes.size(), upics);
    charges::names_compared(m_area.supervisor(),
                            upics * (upics - std::min<std::uint64_t>(upics, 1)) / 2);
    for (const SpicNode& v : nodes) {
        if (upic_node(v.kind) && !names.insert(v.name).second) {
            throw emu::InputError(m_who + ": SUB-PICTURE " + v.name +
                                  " WOULD BE IN THE FRAME TWICE");
        }
    }
}

// The base frame's arrays that stay; the others go before the copies are made.
void FrameEdit::keep_base_parts(Built& base) const {
    CompletedPicture kept{.name = base.picture.name, .frame = base.picture.frame, .parts = {}};
    for (const PicturePart& p : base.picture.parts) {
        const auto stays = std::find_if(m_from_base.begin(), m_from_base.end(), [&](const auto& r) {
            return m_t.node(r.second).name == p.b;
        });
        charges::names_compared(
            m_area.supervisor(),
            searched(m_from_base.size(),
                     stays == m_from_base.end() ? -1 : std::distance(m_from_base.begin(), stays)));
        if (stays != m_from_base.end()) {
            kept.parts.push_back(p);
        } else {
            m_area.free(p.handle);
        }
    }
    base.picture.parts = kept.parts;
}

// The result's parts in the new tree's order: the base's own arrays, copies of the graft's.
void FrameEdit::make_parts(const Built& base, Built& out) {
    const std::vector<SpicNode> nodes = m_n->nodes();
    charges::rows_listed(m_area.supervisor(), nodes.size(), 0);
    // The part of a node searched for by name in the frame's parts.
    const auto search = [&](const CompletedPicture& picture, const PicturePart* found) {
        charges::names_compared(
            m_area.supervisor(),
            searched(picture.parts.size(), found == nullptr ? -1 : found - picture.parts.data()));
    };
    for (const SpicNode& v : nodes) {
        if (!upic_node(v.kind)) {
            continue;
        }
        if (const auto g = m_from_graft.find(v.row); g != m_from_graft.end()) {
            const PicturePart* src = g->second == 0 ? &m_graft->source->picture.parts.at(0)
                                                    : part_of(m_graft->source->picture, v.name);
            if (g->second != 0) {
                search(m_graft->source->picture, src);
            }
            if (!src) {
                throw emu::InputError(m_who + ": SUB-PICTURE " + v.name +
                                      " HAS NO ARRAY IN THE FRAME IT IS TAKEN FROM");
            }
            m_copies.push_back(
                UpicArray::copy(m_area, UpicArray(m_area, src->handle),
                                {.a = out.picture.name, .b = v.name, .frame = out.picture.frame}));
            out.picture.parts.push_back({v.row, v.name, m_copies.back().handle()});
        } else {
            const PicturePart* p = part_of(base.picture, v.name);
            search(base.picture, p);
            out.picture.parts.push_back({v.row, v.name, p->handle});
        }
    }
}

// Fig 3.17: the branch of `row` moved so that its pivot lies on its hinge.
void FrameEdit::place(const Built& out, int row) const {
    const SpicArray& n = *m_n;
    const int owner = spic_ops::hinge_owner(n, row);
    const SpicNode v = n.node(row);
    const PicturePart* vp = part_of(out.picture, v.name);
    if (!vp) {
        return; // a label: its sons are placed on their own hinges
    }
    const PicturePart* op = part_of(out.picture, n.node(owner).name);
    const UpicArray o(m_area, op->handle);
    if (v.hinge < 2 || v.hinge > o.hinges_used() + 1) {
        throw emu::InputError(m_who + ": HINGE " + std::to_string(v.hinge) + " OF " + v.name +
                              " IS NOT A HINGE OF " + op->b + " (ROWS 2-" +
                              std::to_string(o.hinges_used() + 1) + ")");
    }
    const UpicArray::PointE h = o.point_e(v.hinge);
    const UpicArray::PointE p = UpicArray(m_area, vp->handle).point_e(UpicArray::pivot_row);
    // DX = HX - PX, DY = HY - PY, then the branch moved by them.
    geometry::ShortMath math(m_area.supervisor());
    const emu::Real4 dx = math.difference(h.x, p.x);
    const emu::Real4 dy = math.difference(h.y, p.y);
    for (const int r : spic_ops::branch_rows(n, row)) {
        if (const PicturePart* q = part_of(out.picture, n.node(r).name)) {
            UpicArray u(m_area, q->handle);
            upic_ops::translate(u, dx, dy);
        }
    }
}

Built FrameEdit::run(Built& base) {
    m_n = SpicArray::create(
        m_area, m_s.temp_name(),
        static_cast<std::uint16_t>(m_t.last_row() + static_cast<int>(m_graft_rows.size()) + 8));
    try {
        emit_tree();
        check_names();
        keep_base_parts(base);
        Built out;
        out.picture = {.name = base.picture.name, .frame = base.picture.frame, .parts = {}};
        make_parts(base, out);
        // The graft's root pivot onto its hinge; for a node replaced alone, X's sons onto the
        // replacement's hinges (their HFN kept).
        if (m_graft_root != 0 && m_graft_root != SpicArray::principal_row) {
            place(out, m_graft_root);
        }
        if (m_what == Edit::replace_node) {
            for (const SpicNode& son : m_n->sons(m_graft_root)) {
                place(out, son.row);
            }
        }
        out.tree = m_n->handle();
        out.own_tree = true;
        out.ignored = base.ignored;
        out.points = base.points;
        if (base.own_tree) {
            SpicArray(m_area, *base.tree).free_arrays();
        }
        base.tree.reset();
        base.own_tree = false;
        base.picture.parts.clear(); // now the result's
        return out;
    } catch (...) {
        for (const UpicArray& c : m_copies) {
            m_area.free(c.handle());
        }
        m_n->free_arrays();
        throw;
    }
}

Built edit_frame(State& s, Built& base, const std::string& x, Edit what, const Graft* graft,
                 const std::string& who) {
    return FrameEdit(s, base, x, what, graft, who).run(base);
}

} // namespace

void picture_source(State& s, const Node& node, Built& source, Graft& g) {
    if (node.pic_spic) {
        source = s.spic_picture(SpicArray(s.area, *node.pic_spic), s.temp_name(), 1);
        g.root = SpicArray::principal_row;
    } else {
        source = s.upic_picture(UpicArray(s.area, *node.upic_x), s.temp_name(), 1);
        g.upic = node.pic;
    }
    g.source = &source;
}

void sequence_source(State& s, const Node& node, int k, const std::string& y, Built& source,
                     Graft& g, const std::string& who) {
    const Node& ys = *s.nodes[node.subs[1]];
    const int j = (k - node.first) % ys.count + 1; // SEQ-Y's frames, cycled
    source = s.build(node.subs[1], j, s.temp_name(), 1);
    g.source = &source;
    if (!source.tree) {
        throw emu::InputError(who + ": FRAME " + std::to_string(j) + " OF SEQ-Y " + ys.name +
                              " IS UNSTRUCTURED");
    }
    if (y.empty()) {
        g.root = SpicArray::principal_row; // "which may in fact be the entire SPIC"
        return;
    }
    const auto yn = SpicArray(s.area, *source.tree).find(y);
    if (!yn) {
        throw emu::InputError(who + ": BRANCH " + y + " IS NOT IN FRAME " + std::to_string(j) +
                              " OF SEQ-Y " + ys.name);
    }
    g.root = yn->row;
}

Built structural_frame(State& s, std::size_t n, const SequenceEntry& e, int k,
                       const std::string& name, std::uint16_t frame, PlanEdit plan) {
    const Node& node = *s.nodes[n];
    const std::string base_name = s.nodes[node.subs[0]]->name;
    Built base = s.build(node.subs[0], k, name, frame);
    if (k < node.first || k > node.last) {
        base.how = "UNCHANGED " + base_name + " FRAME " + std::to_string(k) + ": " + base.how;
        return base;
    }
    const std::string who = node.where() + ", FRAME " + std::to_string(k);
    Built source;
    try {
        if (!base.tree) {
            throw emu::InputError(who + ": THE FRAME OF " + base_name + " IS UNSTRUCTURED");
        }
        const StructuralEdit edit = plan(s, node, e, k, source, who);
        Built out =
            edit_frame(s, base, e.name_at(2), edit.what, edit.grafts ? &edit.graft : nullptr, who);
        out.how = std::string(sequence_mnemonic(e.code)) + " OF " + base_name + " FRAME " +
                  std::to_string(k) + ": " + base.how;
        s.release(source);
        return out;
    } catch (...) {
        s.release(source);
        s.release(base);
        throw;
    }
}

} // namespace anim::seq
