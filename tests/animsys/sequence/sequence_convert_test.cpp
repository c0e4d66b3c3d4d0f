// Tests of R-Q4, converting a secondary sequence into a primary one (animsys/sequence/convert.h):
// thesis chapter 3 section C and docs/layouts.md sections 5, 6, 11 and 16. The shipped deck
// tapes/decks/manwoman.deck (MAN, WOMAN, RUNA, RUN) is loaded onto a formatted 2314 pack; the
// converted frames are read back through the interpreter and compared with the frames computed
// before, bit for bit, and the item's bytes are compared with section 6's offsets.
#include "animsys/batch/deck_loader.h"
#include "animsys/core/frame_set.h"
#include "animsys/core/upic_array.h"
#include "animsys/library/libraries.h"
#include "animsys/sequence/convert.h"
#include "animsys/sequence/sequence_frames.h"
#include "emulator/core/error.h"
#include "emulator/dasd/image_volume_store.h"
#include "tests/support/animsys_area.h"
#include "tests/support/host_tools.h"
#include "tests/support/pack_tools.h"
#include "tests/support/shipped_deck.h"
#include "tests/support/test_installation.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>

namespace anim {
namespace {

// One frame as its bytes in core: for each part, its B and rows 1..NU of its UPIC array.
using FrameBytes = std::vector<std::pair<std::string, Bytes>>;

class ConvertTest : public ::testing::Test {
protected:
    explicit ConvertTest(std::uint32_t storage = emu::CoreStorage::default_size)
        : t(test::animation_config(emu::InstallationConfig{.storage_bytes = storage})) {
        emu::test::init_volume(pack);
        t.machine->disk(0).mount(dev::CkdImage::open(pack));
        services.mount(0);
        lib.format(LibrarySpace{.library_tracks = 20, .library_secondary = 20});
        (void)batch::load_deck(*t.machine, area, lib, test::shipped_deck());
        area.compact();
    }

    // Files an entry with the references the deck loader would count (R-S7): the sequences
    // it names.
    void store(const SequenceEntry& e, bool refs = true) {
        const std::vector<std::uint8_t> bytes = encode(e);
        std::vector<Bytes> rows;
        for (std::size_t at = 0; at < bytes.size(); at += sequence_row_bytes) {
            rows.emplace_back(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                              bytes.begin() + static_cast<std::ptrdiff_t>(at + sequence_row_bytes));
        }
        lib.store_sequence(e.name, static_cast<std::uint8_t>(e.code), rows, 0);
        std::vector<int> slots;
        switch (e.code) {
        case SequenceCode::SSS:
        case SequenceCode::SSDP:
            slots = {1};
            break;
        case SequenceCode::CSN:
        case SequenceCode::CSC:
        case SequenceCode::CSV:
            for (int i = 1; i <= e.p; ++i) {
                slots.push_back(i);
            }
            break;
        default:
            break;
        }
        if (!refs) {
            return;
        }
        for (const int slot : slots) {
            lib.add_reference({IndexId::seq, e.name_at(slot), ""}, {IndexId::seq, e.name, ""});
        }
    }
    Bytes core_bytes(std::uint32_t address, std::uint32_t length) {
        const auto v = area.storage().view(address, length);
        return {v.begin(), v.end()};
    }
    // Every frame of a sequence, as bytes read from core (then freed).
    std::vector<FrameBytes> all_frames(const std::string& sequence,
                                       InbetweenMethod method = InbetweenMethod::points) {
        SequenceFrames s(area, lib, sequence, method);
        std::vector<FrameBytes> out;
        for (int k = 1; k <= s.frame_count(); ++k) {
            const SequenceFrame f = s.frame(k, "F");
            FrameBytes fb;
            for (const PicturePart& p : f.picture.parts) {
                const UpicArray u(area, p.handle);
                fb.emplace_back(p.b, core_bytes(area.address(p.handle), u.rows_used() * 10U));
            }
            out.push_back(std::move(fb));
            free_picture(area, f.picture);
        }
        return out;
    }
    ArrayHandle handle_of(ArrayKind kind, const std::string& name) {
        for (const BlockInfo& b : area.blocks()) {
            if (b.kind == kind && b.name == name) {
                return *area.handle_at(b.origin + block_header_bytes);
            }
        }
        ADD_FAILURE() << name << " not in core";
        return {};
    }
    std::string error_of(const std::string& sequence, const std::string& frame_set = {}) {
        try {
            (void)convert_to_primary(area, lib, sequence, frame_set);
        } catch (const emu::InputError& e) {
            return e.what();
        }
        return "(nothing thrown)";
    }
    // The blocks of the array area and the bytes of every block in use.
    std::vector<std::pair<BlockInfo, Bytes>> core_state() {
        std::vector<std::pair<BlockInfo, Bytes>> out;
        for (const BlockInfo& b : area.blocks()) {
            out.emplace_back(b,
                             b.kind == ArrayKind::free ? Bytes{} : core_bytes(b.origin, b.length));
        }
        return out;
    }
    static bool same(const std::vector<std::pair<BlockInfo, Bytes>>& a,
                     const std::vector<std::pair<BlockInfo, Bytes>>& b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
            return x.first.origin == y.first.origin && x.first.length == y.first.length &&
                   x.first.kind == y.first.kind && x.first.name == y.first.name &&
                   x.second == y.second;
        });
    }
    std::vector<ItemRef> dependants(IndexId index, const std::string& name,
                                    const std::string& name2 = {}) {
        return lib.dependants({index, name, name2});
    }
    static bool has(const std::vector<ItemRef>& refs, const ItemRef& r) {
        return std::find(refs.begin(), refs.end(), r) != refs.end();
    }

    emu::test::ScratchDir dir{"m44_conv_"};
    std::filesystem::path pack = dir / "anim01.2314";
    emu::test::TestInstallation t{anim::test::animation_config()};
    emu::DatasetServices services{*t.machine};
    Libraries lib{*t.machine, services, 0};
    ArrayArea area{t.machine->supervisor()};
};

const ItemRef seq_sr{IndexId::seq, "SR", ""};

// R-Q4, R-Q1, R-Q3 SSS: an SSS of RUN (frames 5-9 twice, IF 1: 19 frames) becomes an SPSS on a
// structured frame set whose frames are the computed frames, bit for bit.
TEST_F(ConvertTest, RQ4SssOfRunBecomesSpssWithTheSameFrames) {
    store(SequenceEntry::sss("SR", "RUN", {.n0 = 5, .nf = 9, .nc = 2}, 1));
    const std::vector<FrameBytes> before = all_frames("SR");
    ASSERT_EQ(before.size(), 19U);
    const AreaUsage core_before = area.usage();

    const Conversion c = convert_to_primary(area, lib, "SR");
    EXPECT_EQ(c.from, SequenceCode::SSS);
    EXPECT_EQ(c.to, SequenceCode::SPSS);
    EXPECT_TRUE(c.structured);
    EXPECT_EQ(c.frame_set, "SR");
    EXPECT_EQ(c.base_spic, "MAN");
    EXPECT_EQ(c.frames, 19);
    EXPECT_EQ(c.own_trees, 0);
    // The conversion's emulated figures: 2.0 s of CPU computing the 19 frames, 9.9 s in all with
    // the pack's I/O, and the most core it held at once.
    // (The index searches and the filing's ANIM.XREF work are charged: 5.4 ms of the computing,
    // 22.2 ms in all, overlapped with the pack's I/O.)
    // (And the rest of the conversion's own work, docs/cost-model.md "The rest of the animation
    // system's work": 46.6 ms more, the 19 frames' tree images of 16 nodes at 41,250 ns a node,
    // 12.5 ms; 18 of them compared word by word with the tree kept, 10.0 ms; the assembly's scan
    // of each tree and search of each frame's parts, most of the rest; and the entries decoded
    // and encoded. The pack's I/O then starts at other angles: 73.3 ms more in all.)
    // (And the check of the assembled item, charges::item_check: its directory, 19 frames and
    // their headers, the shared tree of 16 rows, 19 x 16 UPIC arrays of 2,109 rows after their
    // headers; 50 ms more in all as the pack's I/O moves on again.) (And each UPIC and angle
    // table read from the libraries moved from the I/O buffer into its array: 2,488,250 ns.)
    const emu::Ticks check =
        18'000 + 19 * (11'500 + 9'000) + 13'000 + 16 * 6'500 + 19 * 16 * 30'250 + 2'109 * 22'000;
    EXPECT_EQ(c.compute_cpu_ns, 5'578'370'170 + check);
    EXPECT_EQ(c.cpu_ns, 5'629'409'670 + check);
    EXPECT_EQ(c.elapsed_ns, 13'551'595'580);
    EXPECT_EQ(c.core_peak, 35'576U);
    EXPECT_NE(c.text().find("19 FRAMES, 0 WITH A TREE OF THEIR OWN"), std::string::npos)
        << c.text();
    EXPECT_EQ(area.usage().in_use, core_before.in_use); // the kept frames are freed again

    // The rewritten entry (layouts.md section 5): SPSS, IF 0, S1 the set, S2 the base SPIC.
    const std::vector<Bytes> rows = lib.fetch_sequence("SR");
    ASSERT_EQ(rows.size(), 1U);
    EXPECT_EQ(rows[0], (Bytes{0xE2, 0xD9, 0x40, 0x40, 0x40, 0x40, 0x04, 0x00, 0xE2, 0xD9,
                              0x40, 0x40, 0x40, 0x40, 0xD4, 0xC1, 0xD5, 0x40, 0x40, 0x40}));

    // Converted frames = computed frames, point for point, the same short HFP bits (R-Q4).
    const std::vector<FrameBytes> after = all_frames("SR");
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t k = 0; k < after.size(); ++k) {
        EXPECT_EQ(after[k], before[k]) << "frame " << k + 1;
    }

    // The index rows (layouts.md section 11).
    const IndexRow pic = *lib.find(IndexId::spic, "SR");
    EXPECT_EQ(pic.kind, 0x02);
    EXPECT_EQ(pic.refs, 1); // its SEQFS row
    EXPECT_EQ(pic.len, c.item_bytes);
    EXPECT_EQ(pic.specific, (std::array<std::uint8_t, 8>{0, 19, 0, 0, 0, 0, 0, 0}));
    const IndexRow fs = *lib.find(IndexId::seqfs, "SR", "MAN");
    EXPECT_EQ(fs.kind, 0x02);
    EXPECT_EQ(fs.name2, "MAN");
    EXPECT_EQ(fs.addr, pic.row);
    EXPECT_EQ(fs.len, c.item_bytes);
    EXPECT_EQ(fs.refs, 1); // the sequence
    EXPECT_EQ(fs.specific[1], 19);
    const IndexRow sq = *lib.find(IndexId::seq, "SR");
    EXPECT_EQ(sq.kind, 0x04);
    EXPECT_EQ(sq.len, 1U);
    EXPECT_EQ(sq.specific[1], 19);

    // References moved: SR no longer uses RUN; it uses its frame set and MAN; the set uses MAN.
    EXPECT_FALSE(has(dependants(IndexId::seq, "RUN"), seq_sr));
    EXPECT_EQ(dependants(IndexId::seqfs, "SR", "MAN"), std::vector<ItemRef>{seq_sr});
    const std::vector<ItemRef> man = dependants(IndexId::spic, "MAN");
    EXPECT_TRUE(has(man, seq_sr));
    EXPECT_TRUE(has(man, (ItemRef{IndexId::seqfs, "SR", "MAN"})));
    EXPECT_EQ(c.dropped, std::vector<ItemRef>{(ItemRef{IndexId::seq, "RUN", ""})});
    EXPECT_EQ(lib.find(IndexId::seq, "RUN")->refs, 0);

    // A second conversion is refused: SR is primary now.
    EXPECT_EQ(error_of("SR"), "CONVERT SEQUENCE SR: SEQUENCE SR IS SPSS, ALREADY A PRIMARY "
                              "SEQUENCE");
}

// Layouts.md section 6, byte for byte: the directory and the shared tree (MAN's, its UPIC
// nodes KIND X'03'), as the interpreter reads them into core, and frame 1's header.
// R-Q2: a frame of a frame set reads only the library blocks that hold it ("only the needed row
// ... is read into core, never the whole table"), not the whole item. The converted SR is 19
// frames in SPIC.LIB; each frame is read as an index search (the frame set's item by name) and
// then its own blocks.
TEST_F(ConvertTest, RQ2AFrameOfAFrameSetReadsOnlyItsBlocks) {
    store(SequenceEntry::sss("SR", "RUN", {.n0 = 5, .nf = 9, .nc = 2}, 1));
    (void)convert_to_primary(area, lib, "SR");
    const IndexRow item = *lib.find(IndexId::spic, "SR");
    const LibraryAddress at = LibraryAddress::of(item.addr);
    const std::uint64_t whole = (at.offset + item.len + 3'519) / 3'520;
    SequenceFrames frames(area, lib, "SR");
    ASSERT_EQ(frames.frame_count(), 19);
    std::vector<std::uint64_t> blocks;
    std::uint64_t total = 0;
    for (int k = 1; k <= 19; ++k) {
        const std::uint64_t before = lib.counters().library_blocks_read;
        const SequenceFrame f = frames.frame(k, "TEST");
        blocks.push_back(lib.counters().library_blocks_read - before);
        total += blocks.back();
        free_picture(area, f.picture);
    }
    // The item spans 8 blocks; a frame (about 1,270 bytes) lies in one block or across two.
    EXPECT_EQ(item.len, 24'562U);
    EXPECT_EQ(whole, 8U);
    const std::vector<std::uint64_t> expected{1, 1, 2, 1, 2, 1, 1, 2, 1, 1,
                                              2, 1, 1, 2, 1, 2, 1, 1, 2};
    EXPECT_EQ(blocks, expected);
    // The same from the item's directory (OFF(k), section 6): the blocks frame k's bytes touch.
    const Bytes bytes = lib.fetch(IndexId::spic, "SR");
    for (int k = 1; k <= 19; ++k) {
        const auto off = [&](int j) {
            return j > 19 ? item.len : get_f(std::span(bytes).subspan(4 + 4 * j));
        };
        const std::uint64_t first = at.position() + off(k);
        const std::uint64_t last = at.position() + off(k + 1) - 1;
        EXPECT_EQ(last / 3'520 - first / 3'520 + 1, expected[k - 1]) << k;
    }
    // 26 blocks for the 19 frames, where reading the whole item for each took 19 x 8 = 152.
    EXPECT_EQ(total, 26U);
}

TEST_F(ConvertTest, RQ4GoldenDirectoryAndSharedTree) {
    store(SequenceEntry::sss("SR", "RUN", {.n0 = 5, .nf = 9, .nc = 2}, 1));
    const Conversion c = convert_to_primary(area, lib, "SR");
    SequenceFrames s(area, lib, "SR");
    const ArrayHandle d = handle_of(ArrayKind::frame_set_directory, "SR");
    const std::uint32_t at = area.address(d);
    const std::uint32_t tree_at = 8 + 4 * 19;
    const std::uint32_t off1 = tree_at + 17 * 16; // 17 rows: header and 16 nodes
    const auto len = c.item_bytes;
    EXPECT_EQ(core_bytes(at, 12),
              (Bytes{0x00, 0x13, 0x00, 0x02, static_cast<std::uint8_t>(len >> 24),
                     static_cast<std::uint8_t>(len >> 16), static_cast<std::uint8_t>(len >> 8),
                     static_cast<std::uint8_t>(len), 0, 0, static_cast<std::uint8_t>(off1 >> 8),
                     static_cast<std::uint8_t>(off1)}));
    const std::uint32_t t0 = area.address(handle_of(ArrayKind::spic, "SR"));
    EXPECT_EQ(core_bytes(t0, 16), (Bytes{0, 17, 0, 17, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
    // Row 2 TRUNK: FN 0, SN 3, HFN 0, BN 0, KIND X'03', AREF 0.
    EXPECT_EQ(core_bytes(t0 + 16, 16),
              (Bytes{0xE3, 0xD9, 0xE4, 0xD5, 0xD2, 0x40, 0, 0, 0, 3, 0, 0, 0, 0, 0x03, 0}));
    // Row 3 NECK: FN 2, SN 4, HFN 3, BN 5 (LUPARM).
    EXPECT_EQ(core_bytes(t0 + 32, 16),
              (Bytes{0xD5, 0xC5, 0xC3, 0xD2, 0x40, 0x40, 0, 2, 0, 4, 0, 3, 0, 5, 0x03, 0}));
    // Row 11 PELVIS: FN 2, SN 12 (LTHIGH), HFN 2, BN 0: the pre-order of the tree.
    EXPECT_EQ(core_bytes(t0 + 160, 16),
              (Bytes{0xD7, 0xC5, 0xD3, 0xE5, 0xC9, 0xE2, 0, 2, 0, 12, 0, 2, 0, 0, 0x03, 0}));
    // Frame 1 in the library: TREE 0 (the shared tree), NUP 16, then TRUNK's UPIC array.
    const Bytes item = lib.fetch(IndexId::spic, "SR");
    ASSERT_EQ(item.size(), len);
    EXPECT_EQ(Bytes(item.begin() + off1, item.begin() + off1 + 4), (Bytes{0, 0, 0, 16}));
    EXPECT_EQ(item[off1 + 4 + 2], 0);         // TRUNK's NU, high byte
    EXPECT_EQ(item[off1 + 4 + 3], 1 + 4 + 7); // header, 4 hinges, 7 points
}

// R-Q4, R-Q3 SSDP: deleting LUPARM's branch over frames 2-3 gives frames of two structures;
// those two carry their own tree (TREE 1), and every frame comes back as it was computed.
TEST_F(ConvertTest, RQ4SsdpOverSomeFramesGivesFramesWithTheirOwnTree) {
    store(SequenceEntry::ssdp("DP", "RUN", "LUPARM", {.n0 = 2, .nf = 3, .nc = 1}));
    const std::vector<FrameBytes> before = all_frames("DP");
    const Conversion c = convert_to_primary(area, lib, "DP");
    EXPECT_EQ(c.from, SequenceCode::SSDP);
    EXPECT_EQ(c.to, SequenceCode::SPSS);
    EXPECT_EQ(c.frames, 21);
    EXPECT_EQ(c.own_trees, 2);
    const std::vector<FrameBytes> after = all_frames("DP");
    ASSERT_EQ(after.size(), 21U);
    for (std::size_t k = 0; k < after.size(); ++k) {
        EXPECT_EQ(after[k], before[k]) << "frame " << k + 1;
    }
    EXPECT_EQ(after[1].size(), 13U);
    EXPECT_EQ(after[3].size(), 16U);
    // Frame 2's header: TREE 1, NUP 13, then its own tree of 14 rows (NA = NU = 14).
    const Bytes item = lib.fetch(IndexId::spic, "DP");
    const std::uint32_t off2 =
        static_cast<std::uint32_t>(item[12]) << 24 | item[13] << 16 | item[14] << 8 | item[15];
    EXPECT_EQ(Bytes(item.begin() + off2, item.begin() + off2 + 8),
              (Bytes{0, 1, 0, 13, 0, 14, 0, 14}));
    EXPECT_EQ(lib.list(IndexId::seq).size(), 2U);   // RUN, DP: the entry was rewritten in place
    EXPECT_EQ(lib.fetch_sequence("DP").size(), 1U); // SPSS takes one row; SSDP took two
    EXPECT_FALSE(has(dependants(IndexId::seq, "RUN"), (ItemRef{IndexId::seq, "DP", ""})));
}

// R-Q4: an SPST becomes an SPSB, its key frames kept beside its SPIC and table; its frames
// (the in-betweens made from the kept key frames) are what they were, and its SPIC and table
// references stay.
TEST_F(ConvertTest, RQ4SpstBecomesSpsbKeepingItsSpicAndTable) {
    const std::vector<FrameBytes> before = all_frames("RUN");
    const Conversion c = convert_to_primary(area, lib, "RUN", "RUNF");
    EXPECT_EQ(c.to, SequenceCode::SPSB);
    EXPECT_EQ(c.frames, 6); // the key frames of RUNA
    EXPECT_EQ(c.sequence_frames, 21);
    EXPECT_EQ(c.base_spic, "MAN");
    EXPECT_TRUE(c.dropped.empty());
    const std::vector<FrameBytes> after = all_frames("RUN");
    ASSERT_EQ(after.size(), 21U);
    for (std::size_t k = 0; k < after.size(); ++k) {
        EXPECT_EQ(after[k], before[k]) << "frame " << k + 1;
    }
    const ItemRef run{IndexId::seq, "RUN", ""};
    EXPECT_TRUE(has(dependants(IndexId::spic, "MAN"), run));
    EXPECT_TRUE(has(dependants(IndexId::angt, "RUNA"), run));
    EXPECT_TRUE(has(dependants(IndexId::seqfs, "RUNF", "MAN"), run));
    EXPECT_EQ(lib.fetch_sequence("RUN").size(), 2U);
    EXPECT_EQ(error_of("RUN"),
              "CONVERT SEQUENCE RUN: SEQUENCE RUN IS SPSB, ALREADY A PRIMARY SEQUENCE");
}

// Bad input: each refused before anything is written; the libraries and core as they were.
TEST_F(ConvertTest, RQ4BadInputIsRefused) {
    store(SequenceEntry::sss("SR", "RUN", {}, 0));
    const auto core = core_state();
    const ControlRow spic = lib.control(IndexId::spic);
    EXPECT_EQ(error_of("NOSUCH"), "CONVERT SEQUENCE NOSUCH: SEQUENCE NOSUCH IS NOT IN THE LIBRARY");
    EXPECT_NE(error_of("SEQUENCE").find("LONGER THAN 6"), std::string::npos)
        << error_of("SEQUENCE");
    EXPECT_EQ(error_of("SR", "MAN")
                  .rfind("CONVERT SEQUENCE SR: THE FRAME-SET NAME MAN IS TAKEN: "
                         "ANIM.SPIC.INDEX ROW ",
                         0),
              0U)
        << error_of("SR", "MAN");
    store(SequenceEntry::sss("SX", "NOSEQ", {}, 0), false);
    EXPECT_NE(error_of("SX").find("SEQUENCE NOSEQ IS NOT IN THE LIBRARY"), std::string::npos);
    // A chain mixing structured and unstructured frames cannot be one frame set.
    UpicArray u = UpicArray::create(area, "", "DOT", 1, 1);
    (void)u.add_point({.x = 0.0, .y = 0.0, .intensity = 1});
    lib.store({.index = IndexId::upic, .kind = 0x01, .name = "", .name2 = "DOT"}, u.item_bytes());
    area.free(u.handle());
    store(SequenceEntry::sm("DOTS", {"", "DOT"}));
    store(SequenceEntry::concatenation(SequenceCode::CSV, "MIX", {"DOTS", "RUN"}));
    EXPECT_EQ(error_of("MIX"), "CONVERT SEQUENCE MIX, FRAME 2: ITS FRAMES MIX STRUCTURED AND "
                               "UNSTRUCTURED PICTURES (FRAME 1 IS UNSTRUCTURED); A FRAME SET "
                               "HOLDS ONE KIND");
    EXPECT_TRUE(same(core_state(), core));
    EXPECT_EQ(lib.control(IndexId::spic).high_water1, spic.high_water1);
    EXPECT_FALSE(lib.find(IndexId::spic, "MIX"));
    EXPECT_TRUE(lib.list(IndexId::seqfs).empty());
    EXPECT_EQ(lib.find(IndexId::seq, "SR")->kind, 0x07);
}

// An unstructured secondary (an SSS of an SM of a UPIC, cycled) becomes an SA on a KIND 1 set.
TEST_F(ConvertTest, RQ4UnstructuredSecondaryBecomesSa) {
    UpicArray u = UpicArray::create(area, "", "DOT", 2, 1);
    (void)u.add_point({.x = 0.0, .y = 0.1, .intensity = 0});
    (void)u.add_point({.x = 1.0, .y = 0.1, .intensity = 1});
    lib.store({.index = IndexId::upic, .kind = 0x01, .name = "", .name2 = "DOT"}, u.item_bytes());
    area.free(u.handle());
    store(SequenceEntry::sm("DOTS", {"", "DOT"}));
    store(SequenceEntry::sss("DOT3", "DOTS", {.n0 = 1, .nf = 1, .nc = 3}, 0));
    const std::vector<FrameBytes> before = all_frames("DOT3");
    const Conversion c = convert_to_primary(area, lib, "DOT3");
    EXPECT_EQ(c.to, SequenceCode::SA);
    EXPECT_FALSE(c.structured);
    EXPECT_EQ(c.base_spic, "");
    EXPECT_EQ(c.item_bytes, 8U + 12U + 3U * 40U); // directory, 3 UPIC arrays of 4 rows
    EXPECT_EQ(all_frames("DOT3"), before);
    const Bytes item = lib.fetch(IndexId::upic, "DOT3");
    EXPECT_EQ(Bytes(item.begin(), item.begin() + 12),
              (Bytes{0, 3, 0, 1, 0, 0, 0, 140, 0, 0, 0, 20}));
    EXPECT_EQ(lib.find(IndexId::seqfs, "DOT3")->kind, 0x01);
    EXPECT_EQ(lib.find(IndexId::seq, "DOT3")->kind, 0x01);
}

// R-Q1, R-U4 step 4: IF 120 between two key frames of MAN asks for 122 frames at once; in a
// 128K machine core is full first. The error names the sequence and the frame, and core and
// the libraries are as they were.
class ConvertSmallCoreTest : public ConvertTest {
protected:
    ConvertSmallCoreTest() : ConvertTest(131'072) {}
};

TEST_F(ConvertSmallCoreTest, RQ1CoreFullNamesTheSequenceAndTheFrame) {
    store(SequenceEntry::sss("BIG", "RUN", {.n0 = 1, .nf = 2, .nc = 1}, 120));
    const auto core = core_state();
    const ControlRow spic = lib.control(IndexId::spic);
    const std::string e = error_of("BIG");
    EXPECT_EQ(e.rfind("CONVERT SEQUENCE BIG, FRAME ", 0), 0U) << e;
    EXPECT_NE(e.find(": CORE FULL ("), std::string::npos) << e;
    EXPECT_TRUE(same(core_state(), core));
    EXPECT_EQ(lib.control(IndexId::spic).high_water1, spic.high_water1);
    EXPECT_FALSE(lib.find(IndexId::spic, "BIG"));
    EXPECT_EQ(lib.find(IndexId::seq, "BIG")->kind, 0x07);
    // The same sequence is still interpreted a frame at a time (R-Q1): frame 61 alone fits.
    SequenceFrames big(area, lib, "BIG");
    EXPECT_EQ(big.frame_count(), 122);
    const SequenceFrame f = big.frame(61, "F");
    EXPECT_EQ(f.picture.parts.size(), 16U);
    free_picture(area, f.picture);
}

} // namespace
} // namespace anim
