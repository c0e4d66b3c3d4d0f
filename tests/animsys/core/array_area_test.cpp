// Tests of the array area (docs/layouts.md section 13; thesis section 4, l. 2426-2453): block
// headers byte for byte, first fit, free and merge, growth by copying (R-U4) with and without a
// work area, compaction with stable handles, CORE FULL, and the CPU time of a copy. Every byte is
// checked through CoreStorage.
#include "animsys/core/array_area.h"
#include "animsys/core/core_charges.h"
#include "tests/support/animsys_area.h"
#include "tests/support/test_installation.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace anim {
namespace {

struct Area {
    emu::test::TestInstallation installation{anim::test::animation_config()};
    ArrayArea area{installation.machine->supervisor()};
    emu::CoreStorage& core() { return installation.machine->storage(); }
};

// Fills an array with a pattern that depends on its seed and the byte's offset.
void fill_pattern(ArrayArea& area, ArrayHandle h, std::uint32_t bytes, std::uint8_t seed) {
    const std::uint32_t base = area.address(h);
    for (std::uint32_t i = 0; i < bytes; ++i) {
        area.storage().store_u8(base + i, static_cast<std::uint8_t>(seed + i * 7));
    }
}

bool has_pattern(const ArrayArea& area, ArrayHandle h, std::uint32_t bytes, std::uint8_t seed) {
    const std::uint32_t base = area.address(h);
    for (std::uint32_t i = 0; i < bytes; ++i) {
        if (area.storage().load_u8(base + i) != static_cast<std::uint8_t>(seed + i * 7)) {
            return false;
        }
    }
    return true;
}

std::vector<std::uint8_t> bytes_at(const emu::CoreStorage& core, std::uint32_t address,
                                   std::uint32_t length) {
    const auto view = core.view(address, length);
    return {view.begin(), view.end()};
}

TEST(ArrayArea, StartsAsOneFreeBlockCoveringTheCoreMapsArrayArea) {
    Area t;
    const auto map_area = t.installation.machine->supervisor().core_map().find("array area");
    ASSERT_TRUE(map_area.has_value());
    EXPECT_EQ(t.area.origin(), 0x10000U);
    EXPECT_EQ(t.area.length(), 196'608U);
    EXPECT_EQ(t.core().load_u32(0x10000), 196'608U);
    EXPECT_EQ(t.core().load_u8(0xA004), 0x00); // KIND free
    const AreaUsage u = t.area.usage();
    EXPECT_EQ(u.arrays, 0U);
    EXPECT_EQ(u.largest_free, 196'608U);
}

TEST(ArrayArea, BlockHeaderIsByteExact) {
    Area t;
    const ArrayHandle h = t.area.allocate(ArrayKind::upic, {.a = "MAN1", .b = "LEG"}, 100, 10);
    const std::uint32_t block = t.area.block_origin(h);
    EXPECT_EQ(block, 0x10000U);
    EXPECT_EQ(t.area.address(h), 0x10018U);
    EXPECT_EQ(t.area.address(h) % 8, 0U);
    const std::vector<std::uint8_t> expected{0x00, 0x00, 0x00, 0x80, // LEN 128 = 24 + 104
                                             0x01, 0x00, 0x00, 0x0A, // KIND UPIC, FLAGS, WIDTH 10
                                             0xD4, 0xC1, 0xD5, 0xF1, 0x40, 0x40, // MAN1
                                             0xD3, 0xC5, 0xC7, 0x40, 0x40, 0x40, // LEG
                                             0x00, 0x00, 0x00, 0x00};            // FRAME, zero
    EXPECT_EQ(bytes_at(t.core(), block, 24), expected);
    // The rest of the area is the next block, free.
    EXPECT_EQ(t.core().load_u32(0x10080), 196'608U - 128U);
    EXPECT_EQ(t.core().load_u8(0xA084), 0x00);
    EXPECT_EQ(t.area.name(h), "MAN1.LEG");
}

TEST(ArrayArea, RS5NamesLongerThanSixAreRefusedNotTruncated) {
    Area t;
    try {
        (void)t.area.allocate(ArrayKind::sequence_table, {.a = "MANRUNHEADTURN"}, 20, 20);
        FAIL() << "a 14-character name was accepted";
    } catch (const ArrayError& e) {
        EXPECT_STREQ(e.what(), "NAME MANRUNHEADTURN IS LONGER THAN 6 CHARACTERS");
    }
    EXPECT_EQ(t.area.usage().arrays, 0U);
}

TEST(ArrayArea, AllocateFreeAndCompactKeepEveryByteAndHandles) {
    Area t;
    std::vector<ArrayHandle> handles;
    const std::vector<std::uint32_t> sizes{1000, 250, 4096, 10, 777, 3000};
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        handles.push_back(
            t.area.allocate(ArrayKind::angle_table, {.a = "T" + std::to_string(i)}, sizes[i], 4));
        fill_pattern(t.area, handles[i], sizes[i], static_cast<std::uint8_t>(i * 31));
    }
    t.area.free(handles[0]);
    t.area.free(handles[2]);
    EXPECT_FALSE(t.area.live(handles[0]));
    EXPECT_THROW((void)t.area.address(handles[0]), ArrayError);
    const std::uint32_t before = t.area.block_origin(handles[5]);
    t.area.compact();
    EXPECT_LT(t.area.block_origin(handles[5]), before);
    EXPECT_EQ(t.area.block_origin(handles[1]), 0x10000U);
    for (const std::size_t i : {1U, 3U, 4U, 5U}) {
        EXPECT_TRUE(t.area.live(handles[i]));
        EXPECT_TRUE(has_pattern(t.area, handles[i], sizes[i], static_cast<std::uint8_t>(i * 31)))
            << "array T" << i;
    }
    // One free block at the top, the live blocks contiguous from the origin.
    const auto blocks = t.area.blocks();
    ASSERT_EQ(blocks.size(), 5U);
    EXPECT_EQ(blocks.back().kind, ArrayKind::free);
    std::uint32_t at = 0x10000;
    for (const BlockInfo& b : blocks) {
        EXPECT_EQ(b.origin, at);
        at += b.length;
    }
    EXPECT_EQ(at, 0x10000U + 196'608U);
}

TEST(ArrayArea, FreeMergesAdjacentFreeBlocks) {
    Area t;
    const ArrayHandle a = t.area.allocate(ArrayKind::tcc, {.a = "A"}, 96, 10);
    const ArrayHandle b = t.area.allocate(ArrayKind::tcc, {.a = "B"}, 96, 10);
    const ArrayHandle c = t.area.allocate(ArrayKind::tcc, {.a = "C"}, 96, 10);
    t.area.free(a);
    t.area.free(b);
    const auto blocks = t.area.blocks();
    ASSERT_EQ(blocks.size(), 3U);
    EXPECT_EQ(blocks[0].kind, ArrayKind::free);
    EXPECT_EQ(blocks[0].length, 240U);
    // First fit reuses the merged block.
    const ArrayHandle d = t.area.allocate(ArrayKind::tcc, {.a = "D"}, 200, 10);
    EXPECT_EQ(t.area.block_origin(d), 0x10000U);
    EXPECT_TRUE(t.area.live(c));
}

TEST(ArrayArea, PinnedBlocksAreNotMovedByCompaction) {
    Area t;
    const ArrayHandle a = t.area.allocate(ArrayKind::rcc, {.a = "A"}, 1000, 4);
    const ArrayHandle p = t.area.allocate(ArrayKind::rcc, {.a = "P"}, 100, 4);
    const ArrayHandle c = t.area.allocate(ArrayKind::rcc, {.a = "C"}, 100, 4);
    fill_pattern(t.area, c, 100, 9);
    t.area.set_flags(p, flag_pinned);
    const std::uint32_t pinned_at = t.area.block_origin(p);
    t.area.free(a);
    t.area.compact();
    EXPECT_EQ(t.area.block_origin(p), pinned_at);
    EXPECT_EQ(t.area.block_origin(c), pinned_at + 128);
    EXPECT_TRUE(has_pattern(t.area, c, 100, 9));
    EXPECT_EQ(t.area.blocks().front().kind, ArrayKind::free); // the space in front stays
}

TEST(ArrayArea, RU4GrowCopiesIntoALargerBlockAndKeepsTheHandle) {
    Area t;
    const ArrayHandle h = t.area.allocate(ArrayKind::scc, {.a = "S"}, 400, 4);
    const ArrayHandle after = t.area.allocate(ArrayKind::scc, {.a = "AFTER"}, 64, 4);
    fill_pattern(t.area, h, 400, 3);
    const std::uint32_t old_block = t.area.block_origin(h);
    t.area.grow(h, 2000);
    EXPECT_NE(t.area.block_origin(h), old_block);
    EXPECT_EQ(t.area.capacity(h), 2000U);
    EXPECT_TRUE(has_pattern(t.area, h, 400, 3));
    for (std::uint32_t i = 400; i < 2000; ++i) {
        ASSERT_EQ(t.core().load_u8(t.area.address(h) + i), 0) << "byte " << i;
    }
    EXPECT_EQ(t.core().load_u8(old_block + 4), 0x00); // the old block is free
    EXPECT_EQ(t.area.kind(h), ArrayKind::scc);
    EXPECT_EQ(t.core().load_u8(t.area.block_origin(h) + 4), 0x0B);
    EXPECT_TRUE(t.area.live(after));
}

// Sizes for a full area: a work area able to hold X, X of 60,000 bytes, and a filler leaving
// 50,000 bytes free, so that X grown to 100,000 fits only once the old X is gone.
struct FullArea : Area {
    void fill(bool with_work_area) {
        if (with_work_area) {
            work = area.reserve_work_area(60'048);
        }
        x = area.allocate(ArrayKind::activity_table, {.a = "X"}, 60'000, 52);
        fill_pattern(area, x, 60'000, 77);
        const std::uint32_t left = area.usage().largest_free;
        filler = area.allocate(ArrayKind::activity_table, {.a = "FILL"}, left - 50'000 - 24, 52);
        fill_pattern(area, filler, left - 50'000 - 24, 5);
        filler_bytes = left - 50'000 - 24;
    }
    ArrayHandle work{};
    ArrayHandle x{};
    ArrayHandle filler{};
    std::uint32_t filler_bytes = 0;
};

TEST(ArrayArea, RU4GrowGoesThroughTheWorkAreaWhenOldAndNewCannotBothFit) {
    FullArea t;
    t.fill(true);
    ASSERT_EQ(t.area.usage().largest_free, 50'000U);
    t.area.grow(t.x, 100'000);
    EXPECT_EQ(t.area.capacity(t.x), 100'000U);
    EXPECT_TRUE(has_pattern(t.area, t.x, 60'000, 77));
    EXPECT_TRUE(has_pattern(t.area, t.filler, t.filler_bytes, 5));
    EXPECT_TRUE(t.area.live(t.work));
    EXPECT_EQ(t.area.usage().arrays, 3U);
}

TEST(ArrayArea, RU4WithoutAWorkAreaOrANIMWORKTheGrowIsRefusedLosingNothing) {
    FullArea t;
    t.fill(false);
    t.area.compact();
    const std::uint32_t x_at = t.area.block_origin(t.x);
    try {
        t.area.grow(t.x, 100'000);
        FAIL() << "grew without a work area";
    } catch (const ArrayError& e) {
        EXPECT_NE(std::string(e.what()).find("array area full"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no ANIM.WORK"), std::string::npos) << e.what();
    }
    EXPECT_EQ(t.area.block_origin(t.x), x_at);
    EXPECT_EQ(t.area.capacity(t.x), 60'000U);
    EXPECT_TRUE(has_pattern(t.area, t.x, 60'000, 77));
    EXPECT_TRUE(has_pattern(t.area, t.filler, t.filler_bytes, 5));
}

TEST(ArrayArea, RU4CoreFullAfterCompactionNamesTheArrayAndLosesNothing) {
    FullArea t;
    t.fill(true);
    const ArrayHandle small = t.area.allocate(ArrayKind::tcc, {.a = "SMALL"}, 40'000, 10);
    fill_pattern(t.area, small, 40'000, 1);
    t.area.free(t.work); // 60,072 bytes free in front, ~10,000 at the top
    // Fits only after compaction gathers the two pieces.
    const ArrayHandle mid = t.area.allocate(ArrayKind::tcc, {.a = "MID"}, 65'000, 10);
    fill_pattern(t.area, mid, 65'000, 2);
    const std::string map_before = t.area.core_map_text();
    try {
        (void)t.area.allocate(ArrayKind::tcc, {.a = "BIG"}, 90'000, 10);
        FAIL() << "90,000 bytes were found";
    } catch (const CoreFullError& e) {
        EXPECT_EQ(e.array_name(), "BIG");
        EXPECT_EQ(e.bytes_asked(), 90'000U);
        EXPECT_NE(std::string(e.what()).find("CORE FULL"), std::string::npos);
    }
    EXPECT_THROW(t.area.grow(t.x, 200'000), CoreFullError);
    EXPECT_EQ(t.area.core_map_text(), map_before);
    EXPECT_TRUE(has_pattern(t.area, t.x, 60'000, 77));
    EXPECT_TRUE(has_pattern(t.area, t.filler, t.filler_bytes, 5));
    EXPECT_TRUE(has_pattern(t.area, small, 40'000, 1));
    EXPECT_TRUE(has_pattern(t.area, mid, 65'000, 2));
}

TEST(ArrayArea, CopyProfileIsTheDocumentedFullwordLoop) {
    const auto count = [](const std::vector<emu::OpCount>& p, emu::Op op) {
        std::uint64_t n = 0;
        for (const emu::OpCount& c : p) {
            n += c.op == op ? c.count : 0;
        }
        return n;
    };
    const auto aligned = ArrayArea::copy_profile(0xA100, 0xA000, 400);
    EXPECT_EQ(count(aligned, emu::Op::LM), 1U);
    EXPECT_EQ(count(aligned, emu::Op::SRL), 1U);
    EXPECT_EQ(count(aligned, emu::Op::SR), 1U);
    for (const emu::Op op : {emu::Op::L, emu::Op::ST, emu::Op::LA, emu::Op::BCT}) {
        EXPECT_EQ(count(aligned, op), 100U);
    }
    EXPECT_EQ(count(aligned, emu::Op::LH), 0U);
    // Both at 2 mod 4, 42 bytes: a halfword, 10 fullwords.
    const auto half_in = ArrayArea::copy_profile(0xA002, 0xA102, 42);
    EXPECT_EQ(count(half_in, emu::Op::LH), 1U);
    EXPECT_EQ(count(half_in, emu::Op::L), 10U);
    // Fullword against halfword: the halfword loop.
    const auto mixed = ArrayArea::copy_profile(0xA000, 0xA102, 40);
    EXPECT_EQ(count(mixed, emu::Op::LH), 20U);
    EXPECT_EQ(count(mixed, emu::Op::STH), 20U);
    EXPECT_EQ(count(mixed, emu::Op::L), 0U);
}

TEST(ArrayArea, CompactionChargesTheCopyOnTheCostModel) {
    Area t;
    const ArrayHandle a = t.area.allocate(ArrayKind::camera_table, {.a = "A"}, 1000, 52);
    const ArrayHandle b = t.area.allocate(ArrayKind::camera_table, {.a = "B"}, 400, 52);
    const std::uint32_t b_at = t.area.block_origin(b);
    t.area.free(a);
    emu::Supervisor& sup = t.installation.machine->supervisor();
    const emu::Ticks before = sup.cpu().total_ns();
    const std::uint64_t loads_before = sup.cpu().count(emu::Op::L);
    t.area.compact();
    // B's block is 424 bytes: 106 fullwords.
    const emu::Model44CostModel& model = t.installation.machine->cost_model();
    const emu::Ticks expected = model.time_of(emu::Op::LM) + model.time_of(emu::Op::SRL) +
                                model.time_of(emu::Op::SR) +
                                106 * (model.time_of(emu::Op::L) + model.time_of(emu::Op::ST) +
                                       model.time_of(emu::Op::LA) + model.time_of(emu::Op::BCT));
    // The call from outside any routine: the linkage and the overlay supervisor's entry (its
    // four L and three L).
    EXPECT_EQ(sup.cpu().total_ns() - before, expected + model.cost_of(emu::call_linkage_profile()) +
                                                 model.cost_of(emu::segment_entry_profile()));
    EXPECT_EQ(sup.cpu().count(emu::Op::L) - loads_before, 106U + 4U + 3U);
    EXPECT_EQ(model.cost_of(ArrayArea::copy_profile(b_at, 0x10000, 424)), expected);
}

TEST(ArrayArea, CoreMapTextAndTheInstallationsCoreMapShowTheArrays) {
    Area t;
    const ArrayHandle h = t.area.allocate(ArrayKind::upic, {.a = "MAN1", .b = "ARM"}, 200, 10);
    t.core().store_u16(t.area.address(h) + 2, 3); // NU = 3 rows used
    const std::string text = t.area.core_map_text();
    EXPECT_NE(text.find("MAN1.ARM"), std::string::npos) << text;
    EXPECT_NE(text.find("X'10000'"), std::string::npos) << text;
    EXPECT_NE(text.find("% FULL"), std::string::npos) << text;
    EXPECT_EQ(t.area.blocks().front().used, 24U + 30U);
    const auto map_area = t.installation.machine->supervisor().core_map().find("array area");
    ASSERT_TRUE(map_area.has_value());
    EXPECT_EQ(map_area->used, 224U);
}

// The mixes motion mapping's match, node_names and segment_names, the chain's resolve and the
// structural secondaries charge (docs/cost-model.md, "The rest of the animation system's
// work"): 5 names compared at C, CH, 2 BC not taken, BXLE; 4 rows tested at IC, CLI, BC not
// taken, BXLE, 3 of their names kept at L, LH, ST, STH; nothing for no names.
TEST(CoreCharges, NamesComparedAndRowsListedChargeTheirMix) {
    Area t;
    emu::Supervisor& sup = t.installation.machine->supervisor();
    const emu::Model44CostModel& model = t.installation.machine->cost_model();
    const auto ns = [&](emu::Op op) { return model.time_of(op); };
    emu::Ticks before = sup.cpu().total_ns();
    charges::names_compared(sup, 5);
    EXPECT_EQ(
        sup.cpu().total_ns() - before,
        5 * (ns(emu::Op::C) + ns(emu::Op::CH) + 2 * ns(emu::Op::BC_not_taken) + ns(emu::Op::BXLE)));
    EXPECT_EQ(sup.cpu().total_ns() - before, 37'500);
    before = sup.cpu().total_ns();
    charges::rows_listed(sup, 4, 3);
    EXPECT_EQ(
        sup.cpu().total_ns() - before,
        4 * (ns(emu::Op::IC) + ns(emu::Op::CLI) + ns(emu::Op::BC_not_taken) + ns(emu::Op::BXLE)) +
            3 * (ns(emu::Op::L) + ns(emu::Op::LH) + ns(emu::Op::ST) + ns(emu::Op::STH)));
    EXPECT_EQ(sup.cpu().total_ns() - before, 48'500);
    before = sup.cpu().total_ns();
    charges::names_compared(sup, 0);
    EXPECT_EQ(sup.cpu().total_ns(), before);
}

} // namespace
} // namespace anim
