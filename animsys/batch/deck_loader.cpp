// The R-I6 LOAD job (deck_loader.h): phase 1, the deck checked against the libraries and itself
// (docs/layouts.md section 11: which index holds each referee, what REFS counts; section 5: what
// each sequence code names; R-S7: a used item is DON'T MODIFY); phase 3, the items filed with
// the index-specific bytes of section 11 and their references counted (R-S7, R-F4: one count for
// each referring item). Phase 2 (core) is deck_loader_build.cpp; the 2540 and 1403 job is
// deck_loader_job.cpp. Every check is charged by the mix of deck_loader_charges.h it stands for.
#include "animsys/batch/deck_loader.h"

#include "animsys/batch/deck_loader_charges.h"
#include "animsys/batch/deck_sequences.h"
#include "animsys/core/activity_table.h"
#include "animsys/core/angle_table.h"
#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"
#include "animsys/core/spic_array.h"
#include "animsys/library/libraries.h"
#include "emulator/core/error.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

namespace anim::batch {

namespace {

using Key = std::tuple<IndexId, std::string, std::string>;

// What phase 1 knows of an item: from the deck (an earlier item) or from its index row.
struct Known {
    bool in_deck = false;
    std::uint8_t kind = 0x01;     // the index KIND
    int hinges_used = 1;          // a UPIC: HU
    int frames = 0;               // a sequence; a frame set: NF
    int keys = 0;                 // an angle table: NKU
    std::uint16_t last_frame = 0; // a scene
    std::string name2{};          // a frame set: its SEQFS row's base SPIC
    std::optional<IndexRow> row{};
};

// One item of the deck as phase 1 leaves it for phases 2 and 3.
struct Plan {
    DeckEntry entry{};
    ItemRef self{};
    int card = 0;
    std::string what{}; // "SEQ RUN", for messages
    std::vector<ItemRef> refs{};
    bool replaces = false;
    int frames = 0;                      // a sequence
    std::vector<detail::FilmRow> film{}; // a film
    detail::Built built{};
};

std::string upic_text(const std::string& a, const std::string& b) {
    return a + "." + b;
}

std::string block_text(std::uint32_t packed) {
    const LibraryAddress at = LibraryAddress::of(packed);
    return std::to_string(at.block) + "/" + std::to_string(at.offset);
}

const char* curve_word(std::uint8_t kind) {
    static constexpr std::array<const char*, 5> words{"?", "TCC", "ACC", "RCC", "SCC"};
    return kind < words.size() ? words[kind] : "?";
}

class Loader {
public:
    Loader(emu::SystemServices& m, ArrayArea& area, Libraries& lib, const Deck& deck,
           LoadOptions options)
        : m_s(m.supervisor()), m_area(area), m_lib(lib), m_deck(deck), m_options(options),
          m_builder(area) {}

    LoadReport run();

private:
    [[noreturn]] static void refuse(const Plan& p, const std::string& field, int card,
                                    const std::string& what) {
        throw emu::InputError("card " + std::to_string(card) + " (" + p.what +
                              (field.empty() ? "" : ", " + field) + "): " + what);
    }
    const Known* known(IndexId index, const std::string& name, const std::string& name2 = {});
    const Known* frame_set(const std::string& name);
    // The referee, which must exist with one of the kinds; added to the plan's references.
    const Known& need(Plan& p, const std::string& field, int card, const ItemRef& ref,
                      std::initializer_list<std::uint8_t> kinds = {0x01});
    // A picture slot (layouts.md section 5 "PIC"): a UPIC, or a SPIC or frame set by name.
    const Known& need_pic(Plan& p, const std::string& field, const PicRef& pic, bool spic_ok);
    void name_free(Plan& p);
    void remember(const Plan& p, Known k) {
        k.in_deck = true;
        const Key key{p.self.index, p.self.name, p.self.name2};
        enter(key);
        m_known[key] = k;
    }
    // The program's table of items checked, searched (the entries compared up to the key, or
    // all of them) and written; m_known and m_absent hold what its entries say.
    void search_table(const Key& key);
    void enter(const Key& key);

    void check_upic(Plan& p, const UpicItem& u);
    void check_spic(Plan& p, const SpicItem& s);
    void check_sequence(Plan& p, const SequenceItem& q);
    void check_scene(Plan& p, const SceneItem& s);
    void check_film(Plan& p, const FilmItem& f);
    void check_angle_names(const Plan& p, const SequenceItem& q);
    void check_continuation(Plan& p, const ContinuationData& c, bool camera);
    std::uint16_t library_last_frame(const std::string& scene);

    // One descriptor per kind of deck item: phase 1 (false: checked, built and filed with its
    // scene), phase 2 and phase 3's store into its library (the listing fields filled).
    struct ItemRole {
        ItemKind kind;
        bool (Loader::*plan)(Plan& p);
        void (Loader::*build)(Plan& p);
        IndexRow (Loader::*store)(Plan& p, StoredItem& out, Replace replace);
    };
    static const ItemRole& role_of(ItemKind kind);
    bool plan_upic(Plan& p);
    bool plan_spic(Plan& p);
    bool plan_angle_table(Plan& p);
    bool plan_sequence(Plan& p);
    bool plan_curve(Plan& p);
    bool plan_scene_table(Plan& p);
    bool plan_scene(Plan& p);
    bool plan_film(Plan& p);
    void build_upic(Plan& p) { p.built = m_builder.upic(m_deck.upics[p.entry.index]); }
    void build_spic(Plan& p) { p.built = m_builder.spic(m_deck.spics[p.entry.index]); }
    void build_angle_table(Plan& p) {
        p.built = m_builder.angle_table(m_deck.angle_tables[p.entry.index]);
    }
    void build_sequence(Plan& p) { p.built = m_builder.sequence(m_deck.sequences[p.entry.index]); }
    void build_curve(Plan& p) { p.built = m_builder.curve(m_deck.curves[p.entry.index]); }
    void build_scene(Plan& p);
    void build_film(Plan& p) { p.built = m_builder.film(m_deck.films[p.entry.index], p.film); }
    void build_with_scene(Plan&) {}
    // The item and its index row (Libraries::store), with the listing's BYTES and WHERE.
    IndexRow store(const Plan& p, StoredItem& out, Replace replace, std::uint8_t kind);
    IndexRow store_upic(Plan& p, StoredItem& out, Replace replace);
    IndexRow store_spic(Plan& p, StoredItem& out, Replace replace);
    IndexRow store_angle_table(Plan& p, StoredItem& out, Replace replace);
    IndexRow store_curve(Plan& p, StoredItem& out, Replace replace);
    IndexRow store_sequence(Plan& p, StoredItem& out, Replace replace);
    IndexRow store_scene(Plan& p, StoredItem& out, Replace replace);
    IndexRow store_film(Plan& p, StoredItem& out, Replace replace);
    IndexRow store_with_scene(Plan&, StoredItem&, Replace) { return {}; }

    std::vector<Plan> check_deck();
    void build_deck(std::vector<Plan>& plans);
    void file_deck(std::vector<Plan>& plans);
    StoredItem file(Plan& p);

    emu::Supervisor& m_s;
    ArrayArea& m_area;
    Libraries& m_lib;
    const Deck& m_deck;
    LoadOptions m_options;
    detail::Builder m_builder;
    std::map<Key, Known> m_known; // deck items so far, then library rows as found
    std::set<Key> m_absent;       // library searches that found nothing
    std::vector<Key> m_table;     // both, in the order the program's table has them
    std::optional<std::vector<IndexRow>> m_frame_sets{};
    std::map<std::string, std::pair<std::uint32_t, std::uint32_t>> m_scene_addresses{};
    LoadReport m_report{};
};

void Loader::search_table(const Key& key) {
    const auto at = std::find(m_table.begin(), m_table.end(), key);
    loader_charges::items_compared(m_s, static_cast<std::uint64_t>(at == m_table.end()
                                                                       ? m_table.size()
                                                                       : at - m_table.begin() + 1));
}

void Loader::enter(const Key& key) {
    loader_charges::entry_written(m_s);
    if (std::find(m_table.begin(), m_table.end(), key) == m_table.end()) {
        m_table.push_back(key);
    }
}

const Known* Loader::known(IndexId index, const std::string& name, const std::string& name2) {
    const Key key{index, name, name2};
    search_table(key);
    if (const auto it = m_known.find(key); it != m_known.end()) {
        return &it->second;
    }
    if (m_absent.contains(key)) {
        return nullptr;
    }
    const std::optional<IndexRow> row = m_lib.find(index, name, name2);
    enter(key);
    if (!row) {
        m_absent.insert(key);
        return nullptr;
    }
    Known k{.kind = row->kind, .row = row};
    const auto h = [&](int off) { return int{get_h(std::span(row->specific).subspan(off, 2))}; };
    k.hinges_used = index == IndexId::upic ? h(2) : 1;
    k.frames = index == IndexId::seq ? h(0) : 0;
    k.keys = index == IndexId::angt ? h(2) : 0;
    return &(m_known[key] = k);
}

const Known* Loader::frame_set(const std::string& name) {
    if (!m_frame_sets) {
        m_frame_sets = m_lib.list(IndexId::seqfs);
    }
    // The SEQFS rows listed once, searched by name each time (up to the one, or all).
    std::uint64_t compared = 0;
    for (const IndexRow& row : *m_frame_sets) {
        ++compared;
        if (row.name == name) {
            charges::names_compared(m_s, compared);
            Known k{.kind = row.kind,
                    .frames = get_h(std::span(row.specific).subspan(0, 2)),
                    .name2 = row.name2,
                    .row = row};
            const Key key{IndexId::seqfs, name, row.name2};
            enter(key);
            return &(m_known[key] = k);
        }
    }
    charges::names_compared(m_s, compared);
    return nullptr;
}

const Known& Loader::need(Plan& p, const std::string& field, int card, const ItemRef& ref,
                          std::initializer_list<std::uint8_t> kinds) {
    loader_charges::items_compared(m_s, 1); // the referee against the item itself
    if (ref == p.self) {
        refuse(p, field, card, item_text(ref) + " CANNOT REFER TO ITSELF");
    }
    const Known* k =
        ref.index == IndexId::seqfs ? frame_set(ref.name) : known(ref.index, ref.name, ref.name2);
    if (k == nullptr) {
        refuse(p, field, card, item_text(ref) + " IS NOT IN THE LIBRARY NOR IN THE DECK");
    }
    const auto kind_at = std::find(kinds.begin(), kinds.end(), k->kind);
    loader_charges::kinds_compared(
        m_s, static_cast<std::uint64_t>(kind_at == kinds.end() ? kinds.size()
                                                               : kind_at - kinds.begin() + 1));
    if (kind_at == kinds.end()) {
        std::string is = "KIND X'0" + std::to_string(k->kind) + "'";
        if (ref.index == IndexId::cc) {
            is = std::string("AN ") + curve_word(k->kind);
        } else if (ref.index == IndexId::seqfs) {
            is = k->kind == 0x02 ? "A STRUCTURED FRAME SET" : "AN UNSTRUCTURED FRAME SET";
        } else if (k->kind == 0x02) {
            is = "A FRAME SET";
        }
        refuse(p, field, card, item_text(ref) + " IS " + is + ", NOT WHAT " + field + " NAMES");
    }
    ItemRef stored = ref;
    if (ref.index == IndexId::seqfs) {
        stored.name2 = k->name2;
    }
    const auto listed = std::find(p.refs.begin(), p.refs.end(), stored);
    loader_charges::items_compared(
        m_s, static_cast<std::uint64_t>(listed == p.refs.end() ? p.refs.size()
                                                               : listed - p.refs.begin() + 1));
    if (listed == p.refs.end()) {
        loader_charges::reference_listed(m_s);
        p.refs.push_back(stored); // one count for each referring item (R-S7)
    }
    return *k;
}

const Known& Loader::need_pic(Plan& p, const std::string& field, const PicRef& pic, bool spic_ok) {
    loader_charges::fields_tested(m_s, 1); // A.B or A
    if (pic.is_upic) {
        return need(p, field, p.card, ItemRef{IndexId::upic, pic.a, pic.b});
    }
    if (spic_ok && known(IndexId::spic, pic.a) != nullptr) {
        return need(p, field, p.card, ItemRef{IndexId::spic, pic.a, {}});
    }
    return need(p, field, p.card, ItemRef{IndexId::seqfs, pic.a, {}}, {0x01, 0x02});
}

void Loader::name_free(Plan& p) {
    if (p.self.index == IndexId::spic && frame_set(p.self.name) != nullptr) {
        refuse(p, "NAME", p.card, "SPIC " + p.self.name + " IS THE NAME OF A FRAME SET");
    }
    const Known* k = known(p.self.index, p.self.name, p.self.name2);
    if (k == nullptr) {
        return;
    }
    loader_charges::replace_checked(m_s);
    const std::string text = item_text(p.self);
    if (k->in_deck) { // the parser keeps names unique; a second ACT/CAMERA pair is the same
        refuse(p, "NAME", p.card, text + " IS ALREADY IN THE DECK");
    }
    if (!m_options.replace) {
        refuse(p, "NAME", p.card,
               text + " IS ALREADY IN THE LIBRARY (" + index_dsname(p.self.index) + " ROW " +
                   std::to_string(k->row->row) + ")");
    }
    if ((p.self.index == IndexId::upic || p.self.index == IndexId::spic) && k->kind != 0x01) {
        refuse(p, "NAME", p.card, text + " IS A FRAME SET IN THE LIBRARY: NOT REPLACED");
    }
    if (k->row->on_tape()) {
        refuse(p, "NAME", p.card, text + " IS ON TAPE: READ IT BACK BEFORE REPLACING IT");
    }
    if (k->row->refs > 0) {
        refuse(p, "NAME", p.card,
               ItemInUseError(p.self, m_lib.dependants(p.self), k->row->refs)
                   .what()); // R-S7: DON'T MODIFY
    }
    p.replaces = true;
    const Key key{p.self.index, p.self.name, p.self.name2};
    m_known.erase(key); // the deck's version from now on
    std::erase(m_table, key);
}

void Loader::check_upic(Plan& p, const UpicItem& u) {
    name_free(p);
    remember(p, Known{.hinges_used = std::max<int>(1, static_cast<int>(u.hinges.size()))});
}

void Loader::check_spic(Plan& p, const SpicItem& s) {
    name_free(p);
    auto a_of = [&](const SpicNode& n) { return n.a.empty() ? s.name : n.a; };
    // A father found among the nodes by name (up to it) and tested for a label.
    auto node_named = [&](const std::string& b) -> const SpicNode& {
        const auto it = std::find_if(s.nodes.begin(), s.nodes.end(),
                                     [&](const SpicNode& n) { return n.b == b; });
        charges::names_compared(m_s, static_cast<std::uint64_t>(it - s.nodes.begin()) + 1);
        loader_charges::fields_tested(m_s, 1);
        return *it;
    };
    for (const SpicNode& node : s.nodes) {
        loader_charges::fields_tested(m_s, 1); // a label?
        if (node.is_label) {
            continue;
        }
        need(p, "NODE " + node.b, node.card, ItemRef{IndexId::upic, a_of(node), node.b});
        loader_charges::fields_tested(m_s, 2); // HINGE given, a father
        if (node.hinge == 0 || node.father.empty()) {
            continue;
        }
        // HFN is a row of the nearest ancestor that is not a label (layouts.md section 3).
        const SpicNode* up = &node_named(node.father);
        while (up->is_label && !up->father.empty()) {
            up = &node_named(up->father);
        }
        if (up->is_label) {
            continue;
        }
        const Known* father = known(IndexId::upic, a_of(*up), up->b);
        loader_charges::hinges_checked(m_s, 1);
        const int hu = father->hinges_used;
        if (node.hinge > hu + 1) {
            refuse(p, "HINGE", node.card,
                   "ROW " + std::to_string(node.hinge) + " IS NOT A HINGE OF UPIC " +
                       upic_text(a_of(*up), up->b) + " (" +
                       (father->in_deck ? "IN THE DECK" : "ANIM.UPIC.INDEX") +
                       "), WHOSE HINGES ARE ROWS 2-" + std::to_string(hu + 1));
        }
    }
    remember(p, Known{});
}

// R-A6: angle-table rows whose name the SPIC lacks are ignored; the report says which.
void Loader::check_angle_names(const Plan& p, const SequenceItem& q) {
    // The deck's items searched by name (up to the one, or all), then each list made: every
    // row's kind tested, the names kept; then each table row's name against the nodes.
    auto search = [&](const auto& items, auto named) {
        const auto it = std::find_if(items.begin(), items.end(), named);
        charges::names_compared(
            m_s,
            static_cast<std::uint64_t>(it == items.end() ? items.size() : it - items.begin() + 1));
        return it;
    };
    std::vector<std::string> nodes;
    std::uint64_t node_rows = 0;
    if (const auto it = search(m_deck.spics, [&](const SpicItem& s) { return s.name == q.spic; });
        it != m_deck.spics.end()) {
        for (const SpicNode& n : it->nodes) {
            ++node_rows;
            if (!n.is_label) {
                nodes.push_back(n.b);
            }
        }
    } else {
        // Read into core through the view (which checks it), its names taken, freed again.
        SpicArray spic = SpicArray::load(m_area, "ZQCHK", m_lib.fetch(IndexId::spic, q.spic));
        struct Freed {
            SpicArray& spic;
            ~Freed() { spic.free_arrays(); }
        } freed{spic};
        for (const anim::SpicNode& n : spic.nodes()) {
            ++node_rows;
            if (n.kind == SpicRowKind::upic || n.kind == SpicRowKind::frame_set) {
                nodes.push_back(n.name);
            }
        }
    }
    charges::rows_listed(m_s, node_rows, nodes.size());
    std::vector<std::string> rows;
    std::uint64_t table_rows = 0;
    if (const auto it = search(m_deck.angle_tables,
                               [&](const AngleTableItem& t) { return t.name == q.angle_table; });
        it != m_deck.angle_tables.end()) {
        for (const AngleRow& r : it->rows) {
            ++table_rows;
            if (r.kind == AngleRowKind::segment) {
                rows.push_back(r.name);
            }
        }
    } else {
        const AngleTable table =
            AngleTable::load(m_area, "ZQCHK", m_lib.fetch(IndexId::angt, q.angle_table));
        struct Freed {
            ArrayArea& area;
            ArrayHandle handle;
            ~Freed() { area.free(handle); }
        } freed{m_area, table.handle()};
        for (int r = 1; r <= table.rows_used(); ++r) {
            ++table_rows;
            if (table.row_kind(r) == anim::AngleRowKind::segment) {
                rows.push_back(table.name(r));
            }
        }
    }
    charges::rows_listed(m_s, table_rows, rows.size());
    for (const std::string& r : rows) {
        if (search(nodes, [&](const std::string& n) { return n == r; }) == nodes.end()) {
            m_report.notes.push_back("card " + std::to_string(p.card) + " (" + p.what +
                                     "): ANGLE TABLE " + q.angle_table + " ROW " + r +
                                     " NAMES NO NODE OF SPIC " + q.spic + ": IGNORED (R-A6)");
        }
    }
}

void Loader::check_sequence(Plan& p, const SequenceItem& q) {
    name_free(p);
    // The loader's searches as the code's checks ask for them (deck_sequences.h).
    class Referees final : public detail::SequenceReferees {
    public:
        Referees(Loader& l, Plan& p, const SequenceItem& q) : m_l(l), m_p(p), m_q(q) {}
        int sequence(const char* field, const std::string& name) override {
            return m_l
                .need(m_p, field, m_p.card, ItemRef{IndexId::seq, name, {}},
                      {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C, 0x0D,
                       0x0E, 0x0F})
                .frames;
        }
        void spic(const char* field, const std::string& name) override {
            m_l.need(m_p, field, m_p.card, ItemRef{IndexId::spic, name, {}});
        }
        int frame_set(std::uint8_t kind) override {
            return m_l
                .need(m_p, "SET", m_p.card, ItemRef{IndexId::seqfs, m_q.frame_set, {}}, {kind})
                .frames;
        }
        int angle_table() override {
            return m_l.need(m_p, "ANGT", m_p.card, ItemRef{IndexId::angt, m_q.angle_table, {}})
                .keys;
        }
        int picture(const char* field, const PicRef& pic, bool spic_ok) override {
            return m_l.need_pic(m_p, field, pic, spic_ok).frames;
        }
        void angle_names() override { m_l.check_angle_names(m_p, m_q); }

    private:
        Loader& m_l;
        Plan& m_p;
        const SequenceItem& m_q;
    } referees(*this, p, q);
    const int frames = detail::sequence_card(q.code).check(referees, q);
    // The frame count is a halfword of the sequence's index row (layouts.md section 11): a
    // sequence of more frames is refused here, not stored cut to 65,535.
    if (frames > 0xFFFF) {
        refuse(p, "", p.card,
               "its frames come to " + std::to_string(frames) +
                   "; a sequence holds at most 65535 (the frame count of its index row is a "
                   "halfword)");
    }
    p.frames = std::max(frames, 0);
    remember(p, Known{.kind = static_cast<std::uint8_t>(q.code), .frames = p.frames});
}

void Loader::check_continuation(Plan& p, const ContinuationData& c, bool camera) {
    const std::pair<const char*, const std::string*> curves[] = {
        {"TCC", &c.tcc}, {"ACC", &c.acc}, {"RCC", &c.rcc}, {"SCC", &c.scc}};
    const std::uint8_t kinds[] = {0x01, 0x02, 0x03, 0x04};
    loader_charges::fields_tested(m_s, camera ? 5 : 4); // each slot blank or not
    for (std::size_t i = 0; i < 4; ++i) {
        if (!curves[i].second->empty()) {
            need(p, curves[i].first, c.card, ItemRef{IndexId::cc, *curves[i].second, {}},
                 {kinds[i]});
        }
    }
    if (camera && c.mask) {
        need(p, "MASK", c.card, ItemRef{IndexId::upic, c.mask->a, c.mask->b});
    }
}

std::uint16_t Loader::library_last_frame(const std::string& scene) {
    // The scene's two tables read into core through their views, their last frames taken.
    const SceneTables t = m_lib.fetch_scene(scene);
    std::uint16_t last = 0;
    {
        const ActivityTable acts = ActivityTable::load(m_area, "ZQCHK", t.activities);
        struct Freed {
            ArrayArea& area;
            ArrayHandle handle;
            ~Freed() { area.free(handle); }
        } freed{m_area, acts.handle()};
        const std::vector<Activity> list = acts.activities();
        charges::field_check(m_area, list.size()); // each FF against the last so far
        for (const Activity& a : list) {
            last = std::max(last, a.ff);
        }
    }
    const CameraTable cams = CameraTable::load(m_area, "ZQCHK", t.cameras);
    struct Freed {
        ArrayArea& area;
        ArrayHandle handle;
        ~Freed() { area.free(handle); }
    } freed{m_area, cams.handle()};
    const std::vector<CameraInstruction> list = cams.instructions();
    charges::field_check(m_area, list.size());
    for (const CameraInstruction& c : list) {
        last = std::max(last, c.ff);
    }
    return last;
}

void Loader::check_scene(Plan& p, const SceneItem& s) {
    name_free(p);
    std::uint16_t last = 0;
    std::vector<std::string> activities;
    // Every ACT and CAMERA table of the deck compared by its scene's name; for each of this
    // scene's, its place in the deck checked, then each row's fields (deck_loader_charges.h).
    charges::names_compared(m_s, m_deck.activity_tables.size() + m_deck.camera_tables.size());
    for (const ActivityTableItem& t : m_deck.activity_tables) {
        if (t.scene != s.name) {
            continue;
        }
        Plan sub = p;
        sub.what = "ACT SCENE=" + s.name;
        charges::field_check(m_area, 1);
        if (t.card > s.card) {
            refuse(sub, "SCENE", t.card, "THE ACT CARDS OF A SCENE COME BEFORE ITS SCENE CARD");
        }
        for (const ActivityRow& r : t.rows) {
            need(sub, "SEQUENCE", r.card, ItemRef{IndexId::seq, r.sequence, {}},
                 {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C, 0x0D,
                  0x0E, 0x0F});
            loader_charges::fields_tested(m_s, 1); // a continuation
            if (r.continuation) {
                check_continuation(sub, *r.continuation, false);
            }
            loader_charges::names_kept(m_s, 1);
            activities.push_back(r.name);
            charges::field_check(m_area, 1); // FF against the last so far
            last = std::max(last, static_cast<std::uint16_t>(r.ff));
        }
        p.refs = sub.refs;
    }
    for (const CameraTableItem& t : m_deck.camera_tables) {
        if (t.scene != s.name) {
            continue;
        }
        Plan sub = p;
        sub.what = "CAMERA SCENE=" + s.name;
        charges::field_check(m_area, 1);
        if (t.card > s.card) {
            refuse(sub, "SCENE", t.card, "THE CAMERA CARDS OF A SCENE COME BEFORE ITS SCENE CARD");
        }
        for (const CameraRow& r : t.rows) {
            loader_charges::fields_tested(m_s, 2); // TRACKED blank, a continuation
            if (!r.tracked.empty()) {
                const auto it = std::find(activities.begin(), activities.end(), r.tracked);
                charges::names_compared(
                    m_s, static_cast<std::uint64_t>(it == activities.end()
                                                        ? activities.size()
                                                        : it - activities.begin() + 1));
                if (it == activities.end()) {
                    refuse(sub, "TRACKED", r.card,
                           "ACTIVITY " + r.tracked + " IS NOT IN THE ACT CARDS OF SCENE " + s.name);
                }
            }
            if (r.continuation) {
                check_continuation(sub, *r.continuation, true);
            }
            charges::field_check(m_area, 1);
            last = std::max(last, static_cast<std::uint16_t>(r.ff));
        }
        p.refs = sub.refs;
    }
    remember(p, Known{.last_frame = last});
}

void Loader::check_film(Plan& p, const FilmItem& f) {
    name_free(p);
    for (const std::string& scene : f.scenes) {
        const Known& k = need(p, "SCENES", p.card, ItemRef{IndexId::scn, scene, {}});
        detail::FilmRow row{.scene = scene, .last_frame = k.last_frame};
        loader_charges::fields_tested(m_s, 1); // in the deck or in SCN.INDEX
        if (!k.in_deck) {
            row.last_frame = library_last_frame(scene);
            row.act = k.row->addr;
            row.cit = k.row->len; // SCN.INDEX: the LEN field is the camera table's address
        }
        p.film.push_back(row);
    }
    remember(p, Known{});
}

const Loader::ItemRole& Loader::role_of(ItemKind kind) {
    using L = Loader;
    static constexpr std::array<ItemRole, 9> roles{{
        {ItemKind::upic, &L::plan_upic, &L::build_upic, &L::store_upic},
        {ItemKind::spic, &L::plan_spic, &L::build_spic, &L::store_spic},
        {ItemKind::angle_table, &L::plan_angle_table, &L::build_angle_table, &L::store_angle_table},
        {ItemKind::sequence, &L::plan_sequence, &L::build_sequence, &L::store_sequence},
        {ItemKind::activity_table, &L::plan_scene_table, &L::build_with_scene,
         &L::store_with_scene},
        {ItemKind::camera_table, &L::plan_scene_table, &L::build_with_scene, &L::store_with_scene},
        {ItemKind::curve, &L::plan_curve, &L::build_curve, &L::store_curve},
        {ItemKind::scene, &L::plan_scene, &L::build_scene, &L::store_scene},
        {ItemKind::film, &L::plan_film, &L::build_film, &L::store_film},
    }};
    return *std::find_if(roles.begin(), roles.end(),
                         [&](const ItemRole& r) { return r.kind == kind; });
}

bool Loader::plan_upic(Plan& p) {
    const UpicItem& u = m_deck.upics[p.entry.index];
    p.self = {IndexId::upic, u.a, u.b};
    p.card = u.card;
    p.what = "UPIC " + upic_text(u.a, u.b);
    check_upic(p, u);
    return true;
}

bool Loader::plan_spic(Plan& p) {
    const SpicItem& s = m_deck.spics[p.entry.index];
    p.self = {IndexId::spic, s.name, {}};
    p.card = s.card;
    p.what = "SPIC " + s.name;
    check_spic(p, s);
    return true;
}

bool Loader::plan_angle_table(Plan& p) {
    const AngleTableItem& a = m_deck.angle_tables[p.entry.index];
    p.self = {IndexId::angt, a.name, {}};
    p.card = a.card;
    p.what = "ANGT " + a.name;
    name_free(p);
    remember(p, Known{.keys = a.keys});
    return true;
}

bool Loader::plan_sequence(Plan& p) {
    const SequenceItem& q = m_deck.sequences[p.entry.index];
    p.self = {IndexId::seq, q.name, {}};
    p.card = q.card;
    p.what = "SEQ " + q.name;
    check_sequence(p, q);
    return true;
}

bool Loader::plan_curve(Plan& p) {
    const CurveItem& c = m_deck.curves[p.entry.index];
    p.self = {IndexId::cc, c.name, {}};
    p.card = c.card;
    p.what = std::string(curve_word(static_cast<std::uint8_t>(c.kind))) + " " + c.name;
    name_free(p);
    remember(p, Known{.kind = static_cast<std::uint8_t>(c.kind)});
    return true;
}

// An ACT or CAMERA table: its scene must be in the deck, which checks, builds and files it.
bool Loader::plan_scene_table(Plan& p) {
    const bool act = p.entry.kind == ItemKind::activity_table;
    const std::size_t i = p.entry.index;
    const std::string scene = act ? m_deck.activity_tables[i].scene : m_deck.camera_tables[i].scene;
    const int card = act ? m_deck.activity_tables[i].card : m_deck.camera_tables[i].card;
    const auto it = std::find_if(m_deck.scenes.begin(), m_deck.scenes.end(),
                                 [&](const SceneItem& s) { return s.name == scene; });
    charges::names_compared(m_s, static_cast<std::uint64_t>(it == m_deck.scenes.end()
                                                                ? m_deck.scenes.size()
                                                                : it - m_deck.scenes.begin() + 1));
    if (it == m_deck.scenes.end()) {
        throw emu::InputError("card " + std::to_string(card) + " (" + (act ? "ACT" : "CAMERA") +
                              " SCENE=" + scene +
                              ", SCENE): THE DECK HAS NO SCENE STATEMENT NAME=" + scene);
    }
    return false;
}

bool Loader::plan_scene(Plan& p) {
    const SceneItem& s = m_deck.scenes[p.entry.index];
    p.self = {IndexId::scn, s.name, {}};
    p.card = s.card;
    p.what = "SCENE " + s.name;
    check_scene(p, s);
    return true;
}

bool Loader::plan_film(Plan& p) {
    const FilmItem& f = m_deck.films[p.entry.index];
    p.self = {IndexId::flm, f.name, {}};
    p.card = f.card;
    p.what = "FILM " + f.name;
    check_film(p, f);
    return true;
}

void Loader::build_scene(Plan& p) {
    const std::string& name = m_deck.scenes[p.entry.index].name;
    const ActivityTableItem* act = nullptr;
    const CameraTableItem* cam = nullptr;
    for (const ActivityTableItem& t : m_deck.activity_tables) {
        act = t.scene == name ? &t : act;
    }
    for (const CameraTableItem& t : m_deck.camera_tables) {
        cam = t.scene == name ? &t : cam;
    }
    p.built = m_builder.scene(name, act, cam);
}

// The library form is taken from the item's arrays in core now, just before it is written.
IndexRow Loader::store(const Plan& p, StoredItem& out, Replace replace, std::uint8_t kind) {
    const detail::LibraryForm form = m_builder.library_form(p.built);
    const IndexRow row = m_lib.store(StoreRequest{.index = p.self.index,
                                                  .kind = kind,
                                                  .name = p.self.name,
                                                  .name2 = p.self.name2,
                                                  .specific = form.specific,
                                                  .replace = replace},
                                     form.bytes);
    out.bytes = row.len;
    out.where =
        "BLOCK " + std::to_string(row.addr >> 16) + " OFFSET " + std::to_string(row.addr & 0xFFFF);
    return row;
}

IndexRow Loader::store_upic(Plan& p, StoredItem& out, Replace replace) {
    out.kind = "UPIC";
    out.name = upic_text(p.self.name, p.self.name2);
    out.library = library_dsname(LibraryId::upic);
    return store(p, out, replace, 0x01);
}

IndexRow Loader::store_spic(Plan& p, StoredItem& out, Replace replace) {
    out.kind = "SPIC";
    out.library = library_dsname(LibraryId::spic);
    return store(p, out, replace, 0x01);
}

IndexRow Loader::store_angle_table(Plan& p, StoredItem& out, Replace replace) {
    out.kind = "ANGT";
    out.library = library_dsname(LibraryId::angt);
    return store(p, out, replace, 0x01);
}

IndexRow Loader::store_curve(Plan& p, StoredItem& out, Replace replace) {
    const auto kind = static_cast<std::uint8_t>(m_deck.curves[p.entry.index].kind);
    out.kind = curve_word(kind);
    out.library = library_dsname(kind <= 0x02 ? LibraryId::tcc : LibraryId::rscc);
    return store(p, out, replace, kind);
}

IndexRow Loader::store_sequence(Plan& p, StoredItem& out, Replace replace) {
    const SequenceItem& q = m_deck.sequences[p.entry.index];
    const detail::LibraryForm b = m_builder.sequence_form(q); // the rows in the in-core table
    out.kind = "SEQ";
    out.library = library_dsname(LibraryId::seq);
    const IndexRow row =
        m_lib.store_sequence(p.self.name, static_cast<std::uint8_t>(q.code), b.rows,
                             static_cast<std::uint16_t>(p.frames), replace);
    out.bytes = static_cast<std::uint32_t>(b.rows.size() * seq_row_bytes);
    out.where = "ROW " + std::to_string(row.addr) + " (" + std::to_string(row.len) +
                (row.len == 1 ? " ROW, " : " ROWS, ") + std::to_string(p.frames) + " FRAMES)";
    out.sequence_row = b.sequence_row;
    return row;
}

IndexRow Loader::store_scene(Plan& p, StoredItem& out, Replace replace) {
    const detail::LibraryForm b = m_builder.library_form(p.built);
    out.kind = "SCENE";
    out.library = std::string(library_dsname(LibraryId::act)) + "+CIT";
    const IndexRow row = m_lib.store_scene(p.self.name, SceneTables{b.bytes, b.bytes2, 0}, replace);
    out.bytes = static_cast<std::uint32_t>(b.bytes.size() + b.bytes2.size());
    out.where = "ACT " + block_text(row.addr) + " CIT " + block_text(row.len);
    m_scene_addresses[p.self.name] = {row.addr, row.len};
    return row;
}

// A film's rows get the SCN.INDEX addresses of the scenes this deck filed before it.
IndexRow Loader::store_film(Plan& p, StoredItem& out, Replace replace) {
    out.kind = "FILM";
    out.library = library_dsname(LibraryId::scnt);
    for (detail::FilmRow& r : p.film) {
        if (const auto it = m_scene_addresses.find(r.scene); it != m_scene_addresses.end()) {
            r.act = it->second.first;
            r.cit = it->second.second;
        }
    }
    m_builder.film_addresses(p.built, p.film);
    return store(p, out, replace, 0x01);
}

StoredItem Loader::file(Plan& p) {
    StoredItem out{.item = p.entry.kind, .card = p.card, .replaced = p.replaces};
    // R-S7, R-F4: the references are raised before the item is filed, so that a kill between
    // leaves a count too high, never too low; a failed filing takes them back. An unused item
    // being replaced (checked) is rewritten, never removed first, so that a failed filing
    // leaves it as it was; what it referred to and the new one does not is let go after.
    const std::vector<ItemRef> before =
        p.replaces ? m_lib.references_of(p.self) : std::vector<ItemRef>{};
    auto has = [](const std::vector<ItemRef>& list, const ItemRef& ref) {
        return std::find(list.begin(), list.end(), ref) != list.end();
    };
    std::vector<ItemRef> raised;
    for (const ItemRef& ref : p.refs) {
        if (!has(before, ref)) {
            m_lib.add_reference(ref, p.self, p.replaces);
            raised.push_back(ref);
        }
    }
    struct TakeBack {
        Libraries& lib;
        const ItemRef& self;
        std::vector<ItemRef>& raised;
        bool filed = false;
        ~TakeBack() {
            if (filed) {
                return;
            }
            for (const ItemRef& ref : raised) {
                try {
                    lib.drop_reference(ref, self);
                } catch (const std::exception&) {
                    // the count stays too high: the safe side
                }
            }
        }
    } take_back{m_lib, p.self, raised};
    const Replace replace = p.replaces ? Replace::if_unused : Replace::no;
    const IndexRow row = (this->*role_of(p.entry.kind).store)(p, out, replace);
    if (out.name.empty()) {
        out.name = p.self.name;
    }
    take_back.filed = true;
    for (const ItemRef& ref : before) {
        if (!has(p.refs, ref)) {
            m_lib.drop_reference(ref, p.self);
        }
    }
    out.index_row = row.row;
    for (const ItemRef& ref : p.refs) {
        out.refs.push_back(item_text(ref));
    }
    if (m_options.keep_in_core) {
        out.arrays = p.built.arrays;
    } else {
        m_builder.release(p.built);
    }
    return out;
}

// Phase 1: check the whole deck; nothing is written.
std::vector<Plan> Loader::check_deck() {
    std::vector<Plan> plans;
    for (const DeckEntry& e : m_deck.order) {
        Plan p{.entry = e};
        if ((this->*role_of(e.kind).plan)(p)) {
            plans.push_back(std::move(p));
        }
    }
    return plans;
}

// Phase 2: build every item in core; on any refusal free what this load allocated.
void Loader::build_deck(std::vector<Plan>& plans) {
    for (Plan& p : plans) {
        try {
            (this->*role_of(p.entry.kind).build)(p);
        } catch (const CoreFullError& e) {
            m_builder.undo();
            throw emu::InputError("card " + std::to_string(p.card) + " (" + p.what +
                                  "): CORE FULL: " + e.what() +
                                  ": THE ARRAYS OF THIS LOAD ARE FREED AND NOTHING IS STORED");
        } catch (const std::runtime_error& e) { // ArrayError, emu::InputError
            m_builder.undo();
            throw emu::InputError("card " + std::to_string(p.card) + " (" + p.what +
                                  "): " + e.what() + ": NOTHING IS STORED");
        }
    }
}

// Phase 3: file in deck order, each item with its references.
void Loader::file_deck(std::vector<Plan>& plans) {
    for (Plan& p : plans) {
        try {
            m_report.items.push_back(file(p));
        } catch (const std::exception& e) {
            // A pack that fills or fails part way: what was filed stays filed (and referenced);
            // the arrays of the rest are freed. The message says which is which.
            m_builder.undo();
            std::string stored;
            for (const StoredItem& item : m_report.items) {
                stored += (stored.empty() ? "" : ", ") + item.kind + " " + item.name;
            }
            throw FilingStopped(
                "card " + std::to_string(p.card) + " (" + p.what +
                    "): FILING STOPPED: " + e.what() + ": " +
                    std::to_string(m_report.items.size()) + " ITEMS BEFORE IT ARE STORED" +
                    (stored.empty() ? "" : " (" + stored + ")") + ", THE REST IS NOT",
                m_report.items.size());
        }
    }
}

LoadReport Loader::run() {
    const emu::Ticks cpu_start = m_s.cpu().total_ns();
    const LibraryCounters c0 = m_lib.counters();
    emu::Ticks t = m_s.now();
    std::vector<Plan> plans = check_deck();
    m_report.checking_ns = m_s.now() - t;
    t = m_s.now();
    build_deck(plans);
    m_report.building_ns = m_s.now() - t;
    t = m_s.now();
    file_deck(plans);
    m_report.sequence_table = m_builder.finish(m_options.keep_in_core);
    m_report.filing_ns = m_s.now() - t;

    const LibraryCounters& c1 = m_lib.counters();
    m_report.cpu_ns = m_s.cpu().total_ns() - cpu_start;
    m_report.index_blocks_read = c1.index_blocks_read - c0.index_blocks_read;
    m_report.index_blocks_written = c1.index_blocks_written - c0.index_blocks_written;
    m_report.library_blocks_read = c1.library_blocks_read - c0.library_blocks_read;
    m_report.library_blocks_written = c1.library_blocks_written - c0.library_blocks_written;
    return m_report;
}

} // namespace

LoadReport load_deck(emu::SystemServices& installation, ArrayArea& area, Libraries& libraries,
                     const Deck& deck, LoadOptions options) {
    const Entry called(area, Group::loader);
    return Loader(installation, area, libraries, deck, options).run();
}

} // namespace anim::batch
