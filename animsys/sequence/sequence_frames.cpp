// The sequence interpreter: thesis chapter 3 section C (l. 2560-3340; R-Q1-R-Q3, R-A5) and
// docs/layouts.md sections 5 and 6. A sequence's entry is read (one index search, one SEQ.LIB
// block, R-Q2), the chain it names is resolved and checked, and frame k is computed only when
// asked for (R-Q1, "potential pictures"). This file: the chain, what it reads into core, the
// source pictures kept for in-betweens and the steps the codes share; each code's own part is
// its descriptor (sequence_kinds.h), the structural edit sequence_frames_structural.cpp.
#include "animsys/sequence/sequence_frames.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/picture/inbetween.h"
#include "animsys/picture/spic_ops.h"
#include "animsys/picture/upic_ops.h"
#include "animsys/sequence/sequence_frames_internal.h"
#include "animsys/sequence/sequence_kinds.h"
#include "emulator/core/error.h"

#include <algorithm>
#include <set>

namespace anim {

struct SequenceFrames::State : seq::State {
    using seq::State::State;
};

namespace seq {

namespace {

std::uint16_t u16_at(std::span<const std::uint8_t> bytes, std::size_t at) {
    return static_cast<std::uint16_t>(bytes[at] << 8 | bytes[at + 1]);
}

std::string joined(const std::vector<std::string>& chain, const std::string& last) {
    std::string text;
    for (const std::string& c : chain) {
        text += c + " -> ";
    }
    return text + last;
}

} // namespace

std::optional<ArrayHandle> in_core(ArrayArea& area, ArrayKind kind, const std::string& name) {
    for (const BlockInfo& b : area.blocks()) {
        if (b.kind == kind && b.name == name) {
            return area.handle_at(b.origin + block_header_bytes);
        }
    }
    return std::nullopt;
}

bool upic_node(SpicRowKind kind) {
    return kind == SpicRowKind::upic || kind == SpicRowKind::frame_set;
}

State::~State() {
    for (Cached& c : sources_kept) {
        release(c.built);
    }
    for (auto it = owned.rbegin(); it != owned.rend(); ++it) {
        if (!area.live(*it)) {
            continue;
        }
        if (area.kind(*it) == ArrayKind::spic) {
            SpicArray(area, *it).free_arrays();
        } else {
            area.free(*it);
        }
    }
}

SequenceEntry State::entry(const Node& node) const {
    const std::optional<SequenceEntry> e = SequenceTable(area, *table).find(node.name);
    if (!e) {
        throw emu::InputError(node.where() + ": its rows are not in the in-core sequence table");
    }
    return *e;
}

std::string Node::where() const {
    return "SEQUENCE " + name + " (SEQ.LIB ROW " + std::to_string(row) + ")";
}

int frames_with(int m, int interpolation) {
    if (m <= 0) {
        return 0;
    }
    if (interpolation > 0) {
        return m + (m - 1) * interpolation;
    }
    const int n = std::max(1, -interpolation);
    return (m + n - 1) / n;
}

Pick pick(int m, int interpolation, int k) {
    Pick p;
    if (interpolation > 0) {
        const int q = (k - 1) / (interpolation + 1);
        p.r = (k - 1) % (interpolation + 1);
        p.a = q + 1;
        p.b = std::min(q + 2, m);
        p.n = interpolation;
        return p;
    }
    p.a = 1 + (k - 1) * std::max(1, -interpolation);
    return p;
}

UpicArray upic_from_bytes(ArrayArea& area, const ArrayName& name,
                          std::span<const std::uint8_t> bytes, const std::string& what) {
    try {
        UpicArray::check_item(bytes, ArrayKind::upic, what);
        charges::item_check(area.supervisor(),
                            {.arrays = 1, .upic_rows = bytes.size() / upic_row_bytes - 1});
    } catch (const ArrayError& e) {
        throw emu::InputError(e.what());
    }
    const std::uint16_t na = u16_at(bytes, 0);
    const ArrayHandle h = area.allocate(ArrayKind::upic, name, na * upic_row_bytes, upic_row_bytes);
    const std::uint32_t at = area.address(h);
    area.supervisor().charge(
        ArrayArea::copy_profile(at, at, static_cast<std::uint32_t>(bytes.size())));
    area.storage().store_bytes(at, bytes);
    return UpicArray(area, h);
}

const PicturePart* part_of(const CompletedPicture& picture, const std::string& b) {
    for (const PicturePart& p : picture.parts) {
        if (p.b == b) {
            return &p;
        }
    }
    return nullptr;
}

std::string State::temp_name() {
    const std::vector<BlockInfo> blocks = area.blocks();
    for (;;) {
        // ZQ0000-ZQ9999, round again after the last: names stay six characters however long
        // the sequence (a name in use is skipped).
        temps = temps % 10'000 + 1;
        std::string c = std::to_string(temps - 1);
        c = "ZQ" + std::string(4 - c.size(), '0') + c;
        const bool used = std::any_of(blocks.begin(), blocks.end(),
                                      [&](const BlockInfo& b) { return b.name.rfind(c, 0) == 0; });
        if (!used) {
            return c;
        }
    }
}

UpicArray State::upic(const PicName& pic, const std::string& who) {
    const std::string key = pic.a + "." + pic.b;
    if (const auto it = upics.find(key); it != upics.end()) {
        return UpicArray(area, it->second);
    }
    if (const auto h = spic_ops::find_upic(area, {.a = pic.a, .b = pic.b, .frame = 0})) {
        upics[key] = *h;
        return UpicArray(area, *h);
    }
    const auto row = libraries.find(IndexId::upic, pic.a, pic.b);
    if (!row || row->kind != 0x01) {
        throw emu::InputError(who + ": UPIC " + key + " IS NOT IN THE LIBRARY");
    }
    UpicArray u = UpicArray::load(area, pic.a, pic.b, libraries.fetch(IndexId::upic, pic.a, pic.b));
    owned.push_back(u.handle());
    upics[key] = u.handle();
    return u;
}

SpicArray State::spic_with_upics(const std::string& name, const std::string& who) {
    std::optional<ArrayHandle> h;
    if (const auto it = spics.find(name); it != spics.end()) {
        h = it->second;
    } else if ((h = in_core(area, ArrayKind::spic, name))) {
        spics[name] = *h;
    } else {
        const auto row = libraries.find(IndexId::spic, name);
        if (!row || row->kind != 0x01) {
            throw emu::InputError(who + ": SPIC " + name + " IS NOT IN THE LIBRARY");
        }
        SpicArray s = SpicArray::load(area, name, libraries.fetch(IndexId::spic, name));
        owned.push_back(s.handle());
        spics[name] = s.handle();
        h = s.handle();
    }
    SpicArray spic(area, *h);
    for (const SpicNode& n : spic.nodes()) {
        if (n.kind == SpicRowKind::upic) {
            const ArrayName u = spic.upic_name(n.row);
            (void)upic(PicName{u.a, u.b}, who + ", SPIC " + name + " ROW " + std::to_string(n.row));
        }
    }
    return spic;
}

std::size_t State::frame_set(const std::string& name, const std::string& who) {
    for (std::size_t i = 0; i < frame_sets.size(); ++i) {
        if (frame_sets[i].name == name) {
            return i;
        }
    }
    std::optional<IndexRow> row;
    for (const IndexRow& r : libraries.list(IndexId::seqfs)) {
        if (r.name == name) {
            row = r;
        }
    }
    if (!row) {
        throw emu::InputError(who + ": FRAME SET " + name + " IS NOT IN THE FRAME-SET INDEX");
    }
    FrameSetInfo fs{.name = name,
                    .structured = row->kind == 0x02,
                    .base_spic = row->name2,
                    .directory = {},
                    .tree = {},
                    .frames = 0};
    const Bytes item = libraries.fetch(fs.structured ? IndexId::spic : IndexId::upic, name);
    charges::item_check(area.supervisor(), FrameSetDirectory::check_item(name, item));
    if (const auto d = in_core(area, ArrayKind::frame_set_directory, name)) {
        fs.directory = *d;
    } else {
        const std::size_t nf = u16_at(item, 0);
        fs.directory =
            FrameSetDirectory::load(area, name, std::span(item).first(8 + 4 * nf)).handle();
        owned.push_back(fs.directory);
    }
    const FrameSetDirectory dir(area, fs.directory);
    fs.frames = dir.frame_count();
    if (fs.structured) {
        if (const auto t = in_core(area, ArrayKind::spic, name)) {
            fs.tree = *t;
        } else {
            fs.tree = SpicArray::load(area, name,
                                      std::span(item).subspan(dir.tree_offset(), dir.tree_length()))
                          .handle();
            owned.push_back(*fs.tree);
        }
    }
    frame_sets.push_back(fs);
    return frame_sets.size() - 1;
}

void State::inherit_roots(Node& node, const Node& sub) {
    for (const std::size_t r : sub.roots) {
        if (std::find(node.roots.begin(), node.roots.end(), r) == node.roots.end()) {
            node.roots.push_back(r);
        }
    }
    node.structured_roots = node.structured_roots || sub.structured_roots;
    node.unstructured_roots = node.unstructured_roots || sub.unstructured_roots;
}

// The entry read from SEQ.LIB into the in-core table (R-Q2) and its node made.
std::size_t State::read_node(const std::string& name, const std::string& by,
                             const std::vector<std::string>& chain, bool referred) {
    const auto row = libraries.find(IndexId::seq, name);
    if (!row) {
        throw emu::InputError(
            by + "SEQUENCE " + name + " IS NOT IN THE LIBRARY" +
            (referred ? "; THE CHAIN " + joined(chain, name) + " DOES NOT END IN A PRIMARY SEQUENCE"
                      : ""));
    }
    std::vector<std::uint8_t> bytes;
    for (const Bytes& r : libraries.fetch_sequence(name)) {
        bytes.insert(bytes.end(), r.begin(), r.end());
    }
    charges::sequence_decode(area.supervisor(), bytes.size() / sequence_row_bytes);
    const SequenceEntry read = decode(bytes);
    if (!table) {
        table = SequenceTable::create(area, temp_name(), 4).handle();
        owned.push_back(*table);
    }
    SequenceTable(area, *table).insert(read);
    auto made = std::make_unique<Node>();
    made->name = name;
    made->row = row->addr;
    made->cyclic = sequence_cyclic(*row);
    nodes.push_back(std::move(made));
    return nodes.size() - 1;
}

std::size_t State::resolve(const std::string& name, std::vector<std::string>& chain,
                           const Node* referrer) {
    const std::string by = referrer ? referrer->where() + ": " : "";
    // The name compared with the chain so far (a loop) and then with the nodes already made,
    // each search stopping at the first equal name.
    const auto looped = std::find(chain.begin(), chain.end(), name);
    if (looped != chain.end()) {
        charges::names_compared(area.supervisor(),
                                static_cast<std::uint64_t>(looped - chain.begin()) + 1);
        throw emu::InputError(by + "THE CHAIN " + joined(chain, name) + " LOOPS");
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i]->name == name) {
            charges::names_compared(area.supervisor(), chain.size() + i + 1);
            return i;
        }
    }
    charges::names_compared(area.supervisor(), chain.size() + nodes.size());
    const std::size_t at = read_node(name, by, chain, referrer != nullptr);
    const SequenceEntry e = entry(*nodes[at]);
    chain.push_back(name);
    kind_of(e.code).resolve(*this, at, e, chain);
    const Node& node = *nodes[at];
    if (node.count < 1 || node.count > 32'767) {
        throw emu::InputError(node.where() + ": " + std::to_string(node.count) +
                              " FRAMES; A SEQUENCE HAS 1 TO 32767");
    }
    chain.pop_back();
    return at;
}

void State::root_of(std::size_t n, bool structured, std::optional<ArrayHandle> basis) {
    Node& node = *nodes[n];
    node.roots = {n};
    node.structured_roots = structured;
    node.unstructured_roots = !structured;
    node.basis = basis;
}

int State::need_frame_set(Node& node, const SequenceEntry& e, int slot, bool structured) {
    const std::string who = node.where();
    const std::size_t f = frame_set(e.name_at(slot), who + ", SLOT S" + std::to_string(slot));
    if (frame_sets[f].structured != structured) {
        throw emu::InputError(who + ": FRAME SET " + e.name_at(slot) + " IS " +
                              (structured ? "UNSTRUCTURED" : "STRUCTURED") + "; A" +
                              (e.code == SequenceCode::SA ? "N " : " ") +
                              std::string(sequence_mnemonic(e.code)) + " NAMES A SET OF " +
                              (structured ? "STRUCTURED" : "UNSTRUCTURED") + " PICTURES");
    }
    node.frame_set = f;
    return frame_sets[f].frames;
}

ArrayHandle State::angle_table(const std::string& t, const std::string& who) {
    if (const auto it = tables.find(t); it != tables.end()) {
        return it->second;
    }
    if (const auto h = in_core(area, ArrayKind::angle_table, t)) {
        tables[t] = *h;
        return *h;
    }
    if (!libraries.find(IndexId::angt, t)) {
        throw emu::InputError(who + ": ANGLE TABLE " + t + " IS NOT IN THE LIBRARY");
    }
    const ArrayHandle h = AngleTable::load(area, t, libraries.fetch(IndexId::angt, t)).handle();
    owned.push_back(h);
    tables[t] = h;
    return h;
}

int State::need_table(Node& node, const SequenceEntry& e, int spic_slot, int table_slot) {
    const std::string who = node.where();
    SpicArray spic = spic_with_upics(e.name_at(spic_slot), who);
    const std::string t = e.name_at(table_slot);
    const ArrayHandle h = angle_table(t, who);
    const AngleTable table(area, h);
    if (table.key_frames_used() == 0) {
        throw emu::InputError(who + ": ANGLE TABLE " + t + " HAS NO KEY FRAMES");
    }
    // R-A6: rows naming nothing are ignored (and reported with each frame); a table whose
    // segment rows all name nothing in the SPIC is refused.
    int segments = 0;
    int matched = 0;
    for (int r = 1; r <= table.rows_used(); ++r) {
        if (table.row_kind(r) == AngleRowKind::segment) {
            ++segments;
            const auto n = spic.find(table.name(r));
            matched += n && upic_node(n->kind) ? 1 : 0;
        }
    }
    if (segments > 0 && matched == 0) {
        throw emu::InputError(who + ": NO ROW OF ANGLE TABLE " + t +
                              " NAMES A SUB-PICTURE OF SPIC " + spic.name());
    }
    node.spic = spic.handle();
    node.table = h;
    return static_cast<int>(table.key_frames_used());
}

void State::release(Built& b) {
    free_picture(area, b.picture);
    b.picture.parts.clear();
    if (b.own_tree && b.tree && area.live(*b.tree)) {
        SpicArray(area, *b.tree).free_arrays();
    }
    b.tree.reset();
    b.own_tree = false;
}

Built State::upic_picture(const UpicArray& u, const std::string& name, std::uint16_t frame) {
    Built b;
    b.picture = {.name = name, .frame = frame, .parts = {}};
    const UpicArray c = UpicArray::copy(area, u, {.a = name, .b = "", .frame = frame});
    b.picture.parts.push_back({0, "", c.handle()});
    b.points = c.point_count();
    return b;
}

Built State::spic_picture(const SpicArray& spic, const std::string& name, std::uint16_t frame) {
    Built b;
    b.picture = {.name = name, .frame = frame, .parts = {}};
    b.tree = spic.handle();
    try {
        for (const SpicNode& n : spic.nodes()) {
            if (upic_node(n.kind)) {
                const UpicArray u = spic_ops::node_upic(area, spic, n.row);
                const UpicArray c =
                    UpicArray::copy(area, u, {.a = name, .b = n.name, .frame = frame});
                b.picture.parts.push_back({n.row, n.name, c.handle()});
                b.points += c.point_count();
            }
        }
    } catch (...) {
        release(b);
        throw;
    }
    return b;
}

Built State::frame_set_frame(const Node& node, int i, const std::string& name,
                             std::uint16_t frame) {
    const FrameSetInfo& fs = frame_sets[*node.frame_set];
    const FrameSetDirectory dir(area, fs.directory);
    // R-Q2: only the library blocks that hold frame i are read.
    const Bytes item = libraries.fetch_part(fs.structured ? IndexId::spic : IndexId::upic, fs.name,
                                            dir.frame_offset(i), dir.frame_length(i));
    const auto bytes = std::span(item);
    const std::string what = "FRAME SET " + fs.name + " FRAME " + std::to_string(i);
    Built b;
    b.picture = {.name = name, .frame = frame, .parts = {}};
    b.how = what;
    if (!fs.structured) {
        const UpicArray u =
            upic_from_bytes(area, {.a = name, .b = "", .frame = frame}, bytes, what);
        b.picture.parts.push_back({0, "", u.handle()});
        b.points = u.point_count();
        return b;
    }
    try {
        std::size_t pos = 4;
        if (u16_at(bytes, 0) == 1) {
            const std::size_t len = std::size_t{u16_at(bytes, pos)} * spic_row_bytes;
            b.tree = SpicArray::load(area, temp_name(), bytes.subspan(pos, len)).handle();
            b.own_tree = true;
            pos += len;
        } else {
            b.tree = fs.tree;
        }
        const SpicArray tree(area, *b.tree);
        for (int r = SpicArray::principal_row; r <= tree.last_row(); ++r) {
            const SpicNode n = tree.node(r);
            if (n.kind != SpicRowKind::frame_set) {
                continue;
            }
            const std::size_t len = std::size_t{u16_at(bytes, pos + 2)} * upic_row_bytes;
            const UpicArray u = upic_from_bytes(area, {.a = name, .b = n.name, .frame = frame},
                                                bytes.subspan(pos, len), what + " " + n.name);
            b.picture.parts.push_back({n.row, n.name, u.handle()});
            b.points += u.point_count();
            pos += len;
        }
    } catch (...) {
        release(b);
        throw;
    }
    return b;
}

const Built* State::kept(std::size_t n, int source) const {
    for (const Cached& c : sources_kept) {
        if (c.node == n && c.source == source) {
            return &c.built;
        }
    }
    return nullptr;
}

Built State::copy_of(const Built& from, const std::string& name, std::uint16_t frame) {
    Built b;
    b.picture = {.name = name, .frame = frame, .parts = {}};
    b.tree = from.tree;
    b.ignored = from.ignored;
    b.points = from.points;
    try {
        for (const PicturePart& part : from.picture.parts) {
            const UpicArray copy = UpicArray::copy(area, UpicArray(area, part.handle),
                                                   {.a = name, .b = part.b, .frame = frame});
            b.picture.parts.push_back({part.node_row, part.b, copy.handle()});
        }
    } catch (...) {
        b.tree.reset();
        release(b);
        throw;
    }
    return b;
}

void State::drop_kept(std::size_t n, int source) {
    for (auto it = sources_kept.begin(); it != sources_kept.end(); ++it) {
        if (it->node == n && it->source == source) {
            release(it->built);
            sources_kept.erase(it);
            return;
        }
    }
}

Built State::inbetween(const Built& from, const Built& to, emu::Real4 t, const std::string& name,
                       std::uint16_t frame) {
    // The thesis's way (R-A5): every point on the line between the two completed pictures, as
    // inbetween_points makes it (same structure required; checked there on a probe of 0).
    (void)inbetween_points(area, from.picture, to.picture, 0, name, frame);
    InbetweenPicture made = inbetween_at(area, from.picture, to.picture, t, name, frame);
    Built b;
    b.picture = std::move(made.picture);
    b.tree = from.tree;
    b.points = made.points;
    return b;
}

namespace {

// A tree owned by `from` passes to the in-between made from it.
void hand_tree(Built& from, Built& made) {
    if (from.own_tree) {
        made.own_tree = true;
        from.own_tree = false;
    }
}

} // namespace

Built State::build(std::size_t n, int k, const std::string& name, std::uint16_t frame) {
    const SequenceEntry e = entry(*nodes[n]);
    return kind_of(e.code).frame(*this, n, e, k, name, frame);
}

// Two frames under temporary names, the in-between of them under the name asked for. A pair
// whose frames carry trees of their own is made afresh (the in-between takes the tree);
// otherwise the two source pictures are kept for the next in-between between them.
Built State::between(std::size_t n, const Make& make, int a, int b, int r, int of,
                     const std::string& how, const std::string& name, std::uint16_t frame) {
    keep_source(n, a, b, make);
    keep_source(n, b, a, make);
    const Built* ka = kept(n, a);
    const Built* kb = kept(n, b);
    if (ka != nullptr && kb != nullptr && !ka->own_tree && !kb->own_tree) {
        Built made = inbetween(*ka, *kb, inbetween_fraction(area.supervisor(), r, of), name, frame);
        made.ignored = ka->ignored;
        made.how = how;
        return made;
    }
    drop_kept(n, a);
    drop_kept(n, b);
    Built fa = make(a, temp_name(), std::uint16_t{1});
    Built fb;
    try {
        fb = make(b, temp_name(), std::uint16_t{1});
        Built made = inbetween(fa, fb, inbetween_fraction(area.supervisor(), r, of), name, frame);
        hand_tree(fa, made);
        made.ignored = fa.ignored;
        made.how = how;
        release(fa);
        release(fb);
        return made;
    } catch (...) {
        release(fa);
        release(fb);
        throw;
    }
}

Built State::with_if(std::size_t n, int k, int interpolation, const Make& make, const char* word,
                     const std::string& name, std::uint16_t frame) {
    const Pick p = pick(nodes[n]->sources, interpolation, k);
    if (p.r != 0) {
        return between(n, make, p.a, p.b, p.r, p.n,
                       "IN-BETWEEN " + std::to_string(p.r) + " OF " + std::to_string(p.n) + ", " +
                           word + "S " + std::to_string(p.a) + "-" + std::to_string(p.b),
                       name, frame);
    }
    const std::string how = std::string(word) + " " + std::to_string(p.a);
    if (interpolation > 0) {
        // In-betweens will be made from this picture: it is kept in core and the frame shown
        // is a copy of it (a copy costs less than computing it again).
        keep_source(n, p.a, std::min(p.a + 1, nodes[n]->sources), make);
        if (const Built* kp = kept(n, p.a); kp != nullptr && !kp->own_tree) {
            Built b = copy_of(*kp, name, frame);
            b.how = how + (kp->how.empty() ? "" : ": ") + kp->how;
            return b;
        }
        drop_kept(n, p.a);
    }
    Built b = make(p.a, name, frame);
    b.how = how + (b.how.empty() ? "" : ": ") + b.how;
    return b;
}

Built State::key_frame(const Node& node, int column, const std::string& name, std::uint16_t frame) {
    const SpicArray spic(area, *node.spic);
    const AngleTable table(area, *node.table);
    FrameResult r = compute_pose(area, spic, table, column_values(area, table, column), name, frame,
                                 "column " + std::to_string(column));
    return Built{.picture = std::move(r.picture),
                 .tree = spic.handle(),
                 .own_tree = false,
                 .ignored = std::move(r.ignored),
                 .points = r.points,
                 .how = {}};
}

Built State::keyed(std::size_t n, int k, int interpolation, const std::string& name,
                   std::uint16_t frame) {
    const Node& node = *nodes[n];
    const Pick p = pick(node.sources, interpolation, k);
    if (p.r == 0 || method == InbetweenMethod::points) {
        const Make key = [this, &node](int kf, const std::string& nm, std::uint16_t f) {
            return key_frame(node, kf, nm, f);
        };
        return with_if(n, k, interpolation, key, "KEY FRAME", name, frame);
    }
    // The other way of R-A5: the angle columns interpolated, the picture computed again.
    const SpicArray spic(area, *node.spic);
    const AngleTable table(area, *node.table);
    const PoseValues v = interpolate(area.supervisor(), column_values(area, table, p.a),
                                     column_values(area, table, p.b),
                                     inbetween_fraction(area.supervisor(), p.r, p.n));
    FrameResult r = compute_pose(area, spic, table, v, name, frame,
                                 "columns " + std::to_string(p.a) + "-" + std::to_string(p.b));
    return Built{.picture = std::move(r.picture),
                 .tree = spic.handle(),
                 .own_tree = false,
                 .ignored = std::move(r.ignored),
                 .points = r.points,
                 .how = "IN-BETWEEN " + std::to_string(p.r) + " OF " + std::to_string(p.n) +
                        " BY ANGLES, KEY FRAMES " + std::to_string(p.a) + "-" +
                        std::to_string(p.b)};
}

const SequenceKind& kind_of(SequenceCode code) {
    for (const auto group : {primary_kinds(), secondary_kinds(), structural_kinds()}) {
        for (const SequenceKind& kind : group) {
            if (kind.code == code) {
                return kind;
            }
        }
    }
    throw ArrayError("sequence code X'" + std::to_string(static_cast<int>(code)) +
                     "' has no interpreter");
}

} // namespace seq

SequenceFrames::SequenceFrames(ArrayArea& area, Libraries& libraries, std::string_view sequence,
                               InbetweenMethod method)
    : m_state(std::make_unique<State>(area, libraries, method)) {
    const Entry called(area, Group::sequence);
    try {
        (void)c6_name(sequence);
    } catch (const ArrayError& e) {
        throw emu::InputError(std::string("SEQUENCE: ") + e.what());
    }
    std::vector<std::string> chain;
    try {
        (void)m_state->resolve(std::string(sequence), chain, nullptr);
    } catch (const ArrayError& e) {
        // What was read is freed with the state (~State).
        throw emu::InputError("SEQUENCE " + std::string(sequence) + ": " + e.what());
    }
}

SequenceFrames::~SequenceFrames() = default;

const std::string& SequenceFrames::name() const {
    return m_state->nodes[0]->name;
}
SequenceCode SequenceFrames::code() const {
    return m_state->entry(*m_state->nodes[0]).code;
}
int SequenceFrames::frame_count() const {
    return m_state->nodes[0]->count;
}
bool SequenceFrames::cyclic() const {
    return m_state->nodes[0]->cyclic;
}
bool SequenceFrames::structured() const {
    return m_state->nodes[0]->structured_roots && !m_state->nodes[0]->unstructured_roots;
}

SequenceFrame SequenceFrames::frame(int k, std::string_view picture_name,
                                    std::uint16_t array_frame) {
    const Entry called(m_state->area, Group::sequence);
    State& s = *m_state;
    const seq::Node& top = *s.nodes[0];
    const std::string at = top.where() + ", FRAME " + std::to_string(k);
    if (k < 1 || k > top.count) {
        throw emu::InputError(at + ": THE SEQUENCE HAS FRAMES 1-" + std::to_string(top.count));
    }
    std::string name;
    try {
        name = c6_text(c6_name(picture_name));
    } catch (const ArrayError& e) {
        throw emu::InputError(at + ": " + e.what());
    }
    const emu::Ticks before = s.area.supervisor().cpu().total_ns();
    seq::Built b;
    try {
        b = s.build(0, k, name, array_frame != 0 ? array_frame : static_cast<std::uint16_t>(k));
    } catch (const CoreFullError& e) {
        throw emu::InputError(at + ": CORE FULL (" + e.what() + ")");
    } catch (const ArrayError& e) {
        throw emu::InputError(at + ": " + e.what());
    }
    if (b.own_tree && b.tree && s.area.live(*b.tree)) {
        SpicArray(s.area, *b.tree).free_arrays();
    }
    SequenceFrame out{.picture = std::move(b.picture),
                      .ignored = std::move(b.ignored),
                      .cpu_ns = s.area.supervisor().cpu().total_ns() - before,
                      .points = b.points,
                      .how = std::move(b.how)};
    return out;
}

CyclicCheck SequenceFrames::cyclic_check(std::string_view picture_name) {
    CyclicCheck c;
    const int n = frame_count();
    SequenceFrame first = frame(1, picture_name);
    auto measure = [&](int k, double& into, bool where) {
        SequenceFrame other = frame(k, picture_name);
        try {
            const PointDistance d = max_point_distance(m_state->area, first.picture, other.picture);
            into = d.distance;
            if (where) {
                c.b = d.b;
                c.row = d.row;
            }
        } catch (const ArrayError& e) {
            free_picture(m_state->area, other.picture);
            free_picture(m_state->area, first.picture);
            throw emu::InputError(m_state->nodes[0]->where() + ": FRAMES 1 AND " +
                                  std::to_string(k) + ": " + e.what());
        }
        free_picture(m_state->area, other.picture);
    };
    if (n > 1) {
        measure(n, c.join, true);
        measure(2, c.first_step, false);
    }
    free_picture(m_state->area, first.picture);
    return c;
}

} // namespace anim
