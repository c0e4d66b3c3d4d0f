// Tests of the frame-set item and its directory (docs/layouts.md section 6; thesis l. 2614-2616,
// 2870-2876, R-Q3 SA/SPSS/SPSB): the directory byte for byte in core, frame offsets and lengths,
// the checks of a directory and of whole items of both kinds, each with its message.
#include "animsys/core/frame_set.h"
#include "animsys/core/upic_array.h"
#include "tests/support/animsys_area.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace anim {
namespace {

using test::Area;
using test::Bytes;
using test::error_of;

void append(Bytes& to, const Bytes& more) {
    to.insert(to.end(), more.begin(), more.end());
}

// A frame's UPIC in library form: the header, the pivot and `points` flesh points.
Bytes upic_frame(Area& t, const std::string& b, int points) {
    UpicArray upic = UpicArray::create(t.area, "FS", b, static_cast<std::uint16_t>(points), 1);
    for (int i = 0; i < points; ++i) {
        (void)upic.add_point({.x = 0.5 * i, .y = 1.0, .intensity = 1});
    }
    Bytes bytes = upic.item_bytes();
    t.area.free(upic.handle());
    return bytes;
}

// A SPIC tree (layouts.md section 3) of `nodes` UPIC nodes carried in the item (KIND X'03').
Bytes tree(int nodes) {
    Bytes bytes(16U * static_cast<std::size_t>(nodes + 1), 0);
    bytes[1] = static_cast<std::uint8_t>(nodes + 1); // NA
    bytes[3] = static_cast<std::uint8_t>(nodes + 1); // NU
    for (int r = 2; r <= nodes + 1; ++r) {
        const std::size_t at = 16U * static_cast<std::size_t>(r - 1);
        std::fill_n(bytes.begin() + static_cast<std::ptrdiff_t>(at), 6, 0x40);
        bytes[at] = static_cast<std::uint8_t>(0xC1 + r);                        // C, D ...
        bytes[at + 7] = static_cast<std::uint8_t>(r == 2 ? 0 : 2);              // FN
        bytes[at + 9] = static_cast<std::uint8_t>(r == 2 && nodes > 1 ? 3 : 0); // SN
        bytes[at + 14] = 0x03;
    }
    return bytes;
}

// R-Q3 SA: a set of unstructured frames, one UPIC array each.
TEST(FrameSet, RQ3UnstructuredDirectoryIsByteExact) {
    Area t;
    const Bytes f1 = upic_frame(t, "F", 1); // 30 bytes
    const Bytes f2 = upic_frame(t, "F", 2); // 40 bytes
    const std::vector<std::uint32_t> lengths{30, 40};
    FrameSetDirectory dir =
        FrameSetDirectory::create(t.area, "FLAMES", FrameSetKind::unstructured, 0, lengths);
    EXPECT_EQ(t.area.kind(dir.handle()), ArrayKind::frame_set_directory);
    EXPECT_EQ(t.bytes(t.area.address(dir.handle()), 16),
              (Bytes{0, 2, 0, 1, 0, 0, 0, 86, 0, 0, 0, 16, 0, 0, 0, 46}));
    EXPECT_EQ(dir.frame_count(), 2);
    EXPECT_EQ(dir.kind(), FrameSetKind::unstructured);
    EXPECT_EQ(dir.item_length(), 86U);
    EXPECT_EQ(dir.frame_offset(2), 46U);
    EXPECT_EQ(dir.frame_length(2), 40U);
    EXPECT_EQ(dir.tree_length(), 0U);
    EXPECT_THROW((void)dir.frame_offset(3), ArrayError);
    Bytes item = dir.item_bytes();
    append(item, f1);
    append(item, f2);
    EXPECT_NO_THROW(FrameSetDirectory::check_item("FLAMES", item));
    // What the check examined, and what the animation system charges for it (docs/cost-model.md,
    // "The rest of the animation system's work"): the directory 18,000 ns; 2 frames at 11,500;
    // 2 UPIC headers at 30,250; their 2 + 3 rows after the headers at 22,000.
    const charges::ItemExamined examined = FrameSetDirectory::check_item("FLAMES", item);
    EXPECT_EQ(examined.frames, 2U);
    EXPECT_EQ(examined.headers, 0U);
    EXPECT_EQ(examined.trees, 0U);
    EXPECT_EQ(examined.arrays, 2U);
    EXPECT_EQ(examined.upic_rows, 5U);
    emu::Supervisor& sup = t.area.supervisor();
    const emu::Ticks before = sup.cpu().total_ns();
    charges::item_check(sup, examined);
    EXPECT_EQ(sup.cpu().total_ns() - before, 18'000 + 2 * 11'500 + 2 * 30'250 + 5 * 22'000);
    FrameSetDirectory again =
        FrameSetDirectory::load(t.area, "FLAME2", Bytes(item.begin(), item.begin() + 16));
    EXPECT_EQ(again.item_bytes(), dir.item_bytes());
    const auto item_error = [](const Bytes& bytes) {
        return error_of<emu::InputError>([&] { FrameSetDirectory::check_item("FLAMES", bytes); });
    };
    Bytes b = item;
    b[11] = 18;
    EXPECT_EQ(item_error(b), "frame set FLAMES: OFF(1): 18 where frame 1 follows the directory "
                             "at 16");
    b = item;
    b[15] = 10;
    EXPECT_EQ(item_error(b), "frame set FLAMES: OFF(2): 10 is not after OFF(1) 16");
    b = item;
    b[16 + 3] = 2; // frame 1's NU 2: 20 bytes of its 30
    EXPECT_EQ(item_error(b), "frame set FLAMES: frame 1: its arrays take 20 of its 30 bytes");
    b = item;
    b[16 + 19] = 5; // frame 1's pivot intensity 5
    EXPECT_EQ(item_error(b), "frame set FLAMES: frame 1: row 2, I: 5 is not 0 or 1 for a hinge");
    b = item;
    b.push_back(0);
    EXPECT_EQ(item_error(b), "frame set FLAMES: header, LEN: 86 where the item is 87 bytes");
    b = item;
    b[3] = 3;
    EXPECT_EQ(item_error(b),
              "frame set FLAMES: header, KIND: 3 is neither 1 (unstructured) nor 2 (structured)");
}

// R-Q3 SPSS, SPSB: structured frames share a tree; a frame may carry its own.
TEST(FrameSet, RQ3StructuredItemChecksTreeAndFrames) {
    Area t;
    const Bytes shared = tree(2); // 48 bytes
    Bytes frame1{0, 0, 0, 2};     // the shared tree, two UPIC arrays
    append(frame1, upic_frame(t, "C", 1));
    append(frame1, upic_frame(t, "D", 2));
    Bytes frame2{0, 1, 0, 1}; // its own tree of one node
    append(frame2, tree(1));
    append(frame2, upic_frame(t, "C", 3));
    const std::vector<std::uint32_t> lengths{static_cast<std::uint32_t>(frame1.size()),
                                             static_cast<std::uint32_t>(frame2.size())};
    Bytes item = FrameSetDirectory::directory_bytes(FrameSetKind::structured, 48, lengths);
    EXPECT_EQ(item, (Bytes{0, 2, 0, 2, 0, 0, 0, 0xE0, 0, 0, 0, 64, 0, 0, 0, 138}));
    append(item, shared);
    append(item, frame1);
    append(item, frame2);
    EXPECT_EQ(item.size(), 224U); // 16 + 48 + 74 + 86
    EXPECT_NO_THROW(FrameSetDirectory::check_item("BMWLKF", item));
    FrameSetDirectory dir =
        FrameSetDirectory::load(t.area, "BMWLKF", Bytes(item.begin(), item.begin() + 16));
    EXPECT_EQ(dir.tree_length(), 48U);
    EXPECT_EQ(dir.frame_length(1), 74U);
    const auto item_error = [](const Bytes& bytes) {
        return error_of<emu::InputError>([&] { FrameSetDirectory::check_item("BMWLKF", bytes); });
    };
    Bytes b = item;
    b[64 + 3] = 1; // NUP 1 where the shared tree has 2 UPIC nodes
    EXPECT_EQ(item_error(b), "frame set BMWLKF: frame 1, NUP: 1 where the tree has 2 UPIC nodes");
    b = item;
    b[16 + 16 + 14] = 0x00; // a node whose UPIC is not in the item
    EXPECT_EQ(item_error(b).rfind("frame set BMWLKF: shared tree row 2, KIND: 0: ", 0), 0U);
    b = item;
    b[16 + 7] = 8; // CP set
    EXPECT_EQ(item_error(b),
              "frame set BMWLKF: shared tree, CP: a continuation pointer is 0 in a library item");
    b = item;
    b[138 + 1] = 2; // TREE 2
    EXPECT_EQ(item_error(b), "frame set BMWLKF: frame 2, TREE: 2 is neither 0 nor 1");
    const std::vector<std::uint32_t> none{};
    EXPECT_THROW((void)FrameSetDirectory::directory_bytes(FrameSetKind::structured, 48, none),
                 ArrayError);
    EXPECT_THROW((void)FrameSetDirectory::directory_bytes(FrameSetKind::structured, 0, lengths),
                 ArrayError);
}

TEST(FrameSet, LoadChecksTheDirectoryBeforeWriting) {
    Area t;
    const std::size_t blocks = t.area.blocks().size();
    const auto load_error = [&](const Bytes& bytes) {
        return error_of<emu::InputError>(
            [&] { (void)FrameSetDirectory::load(t.area, "BAD", bytes); });
    };
    EXPECT_EQ(load_error(Bytes{0, 0, 0, 1, 0, 0, 0, 20, 0, 0, 0, 12}),
              "frame set BAD: header, NF: a frame set has one frame or more");
    EXPECT_EQ(load_error(Bytes{0, 2, 0, 1, 0, 0, 0, 20, 0, 0, 0, 16}),
              "frame set BAD: header, NF: 2 frames need a 16-byte directory; there are 12 bytes");
    EXPECT_EQ(load_error(Bytes{0, 1, 0, 1, 0, 0, 0, 12, 0, 0, 0, 12}),
              "frame set BAD: header, LEN: 12 bytes cannot hold 1 frames");
    EXPECT_EQ(load_error(Bytes{0, 1, 0, 2, 0, 0, 0, 40, 0, 0, 0, 12}),
              "frame set BAD: OFF(1): 12 leaves no room for the shared tree");
    EXPECT_EQ(load_error(Bytes{0, 1, 0, 2, 0, 0, 0, 40, 0, 0, 0, 40}),
              "frame set BAD: OFF(1): 40 is not inside the item's 40 bytes");
    EXPECT_EQ(t.area.blocks().size(), blocks);
}

} // namespace
} // namespace anim
