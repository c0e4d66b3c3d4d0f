// The activity interpreter's tests share this fixture (animsys/scene/scene_frames.h;
// docs/scenes.md): a formatted 2314 pack with the animation libraries, sequences filed directly or
// by a deck, and the helpers that read placed pictures back from emulated core as short HFP images.
#pragma once

#include "animsys/batch/deck_loader.h"
#include "animsys/core/frame_set.h"
#include "animsys/library/libraries.h"
#include "animsys/scene/control_paths.h"
#include "animsys/scene/scene_frames.h"
#include "animsys/sequence/sequence_frames.h"
#include "emulator/core/error.h"
#include "tests/support/animsys_area.h"
#include "tests/support/deck_cards.h"
#include "tests/support/frame_set_item.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/shipped_deck.h"
#include "tests/support/test_installation.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <numbers>

namespace anim::test {

using scene::PlacedPicture;
using scene::Placement;
using scene::Rectangle;
using scene::SceneFrames;

using Points = std::vector<std::pair<double, double>>;

// The short image of a value the tests give (exact: every value is a binary fraction).
inline std::uint32_t e(double v) {
    return emu::Real4::from_card(v).to_bits();
}

inline std::array<std::uint8_t, 8> halfwords(std::uint16_t a) {
    return {static_cast<std::uint8_t>(a >> 8), static_cast<std::uint8_t>(a), 0, 0, 0, 0, 0, 0};
}

// A continuation row naming these curves (blank: none) and a tie-down point.
inline Continuation curves(const std::string& tcc, const std::string& rcc, const std::string& scc,
                           const std::string& acc = {}, double td_x = 0, double td_y = 0) {
    Continuation c;
    c.tcc = tcc;
    c.rcc = rcc;
    c.scc = scc;
    c.acc = acc;
    c.tie_down_x = td_x;
    c.tie_down_y = td_y;
    return c;
}

class SceneTest : public ::testing::Test {
protected:
    SceneTest() {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        lib.format();
    }

    void store(const SequenceEntry& entry) {
        const std::vector<std::uint8_t> bytes = encode(entry);
        std::vector<Bytes> rows;
        for (std::size_t at = 0; at < bytes.size(); at += sequence_row_bytes) {
            rows.emplace_back(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                              bytes.begin() + static_cast<std::ptrdiff_t>(at + sequence_row_bytes));
        }
        lib.store_sequence(entry.name, static_cast<std::uint8_t>(entry.code), rows, 0);
    }
    // A standalone UPIC .b: the pivot at the origin, the flesh points in order (a move to the
    // first, lines after).
    UpicArray upic(const std::string& a, const std::string& b, const Points& points) {
        UpicArray u = UpicArray::create(area, a, b, static_cast<std::uint16_t>(points.size()), 1);
        for (std::size_t i = 0; i < points.size(); ++i) {
            (void)u.add_point({.x = points[i].first,
                               .y = points[i].second,
                               .intensity = static_cast<std::int16_t>(i == 0 ? 0 : 1)});
        }
        return u;
    }
    // SM sequence `name` of the standalone UPIC .name.
    void store_picture(const std::string& name, const Points& points) {
        UpicArray u = upic("", name, points);
        lib.store(StoreRequest{.index = IndexId::upic, .kind = 0x01, .name = "", .name2 = name},
                  u.item_bytes());
        area.free(u.handle());
        store(SequenceEntry::sm(name, {"", name}));
    }
    // BOX: the rectangle x 1..3, y 0..1 as one SM picture; its E is itself, centre (2, 0.5).
    void store_box() { store_picture("BOX", {{1, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 0}}); }
    // SA sequence `name` of an unstructured frame set, frame k drawn through frames[k - 1].
    void store_frames(const std::string& name, const std::vector<Points>& frames) {
        std::vector<Bytes> items;
        for (const Points& f : frames) {
            UpicArray u = upic(name, "", f);
            items.push_back(u.item_bytes());
            area.free(u.handle());
        }
        const Bytes item = unstructured_frame_set(items);
        lib.store({.index = IndexId::upic,
                   .kind = 0x02,
                   .name = name,
                   .specific = halfwords(static_cast<std::uint16_t>(frames.size()))},
                  item);
        lib.add_frame_set(name, "", false);
        store(SequenceEntry::sa(name, name, 0));
    }
    // BLINK: three frames, frame k a line from (0, k) to (1, k).
    void store_blink() {
        store_frames("BLINK", {{{0, 1}, {1, 1}}, {{0, 2}, {1, 2}}, {{0, 3}, {1, 3}}});
    }
    void load_deck(const std::vector<std::string>& lines) {
        std::vector<batch::Card> cards;
        for (const std::string& l : lines) {
            cards.push_back({static_cast<int>(cards.size()) + 1, l});
        }
        (void)batch::load_deck(*t.machine, area, lib, batch::parse_deck(cards));
    }

    static Activity activity(const std::string& name, const std::string& sequence, std::uint16_t f0,
                             std::uint16_t ff, Envelope e0, Envelope ef, std::int16_t cel = 1) {
        return {.name = name,
                .cel = cel,
                .sequence = sequence,
                .f0 = f0,
                .ff = ff,
                .e0 = e0,
                .ef = ef,
                .cont = std::nullopt};
    }
    ActivityTable table(const std::vector<Activity>& list) {
        ActivityTable tab = ActivityTable::create(area, "SCN1", 4);
        for (const Activity& a : list) {
            (void)tab.add(a);
        }
        return tab;
    }

    // Row `row` of the placed picture's only part, as images.
    std::pair<std::uint32_t, std::uint32_t> at(const PlacedPicture& p, int row) {
        const UpicArray::PointE q = UpicArray(area, p.picture.parts.at(0).handle).point_e(row);
        return {q.x.to_bits(), q.y.to_bits()};
    }
    std::pair<std::uint32_t, std::uint32_t> xy(double x, double y) { return {e(x), e(y)}; }
    std::vector<std::string> live_blocks() {
        std::vector<std::string> out;
        for (const BlockInfo& b : area.blocks()) {
            if (b.kind != ArrayKind::free) {
                out.push_back(std::string(array_kind_name(b.kind)) + " " + b.name + " " +
                              std::to_string(b.length));
            }
        }
        return out;
    }
    // The refusal SceneFrames gives for the table, core and the table checked unchanged.
    std::string refusal(const ActivityTable& tab) {
        const std::vector<std::string> before = live_blocks();
        const Bytes rows = tab.item_bytes();
        std::string message = "(nothing thrown)";
        try {
            SceneFrames s(area, lib, tab);
        } catch (const emu::InputError& err) {
            message = err.what();
        }
        EXPECT_EQ(live_blocks(), before);
        EXPECT_EQ(tab.item_bytes(), rows);
        return message;
    }

    emu::test::ScratchDir dir{"m44_scene_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries lib{*t.machine, services, 0};
    ArrayArea area{t.machine->supervisor()};
};

} // namespace anim::test
