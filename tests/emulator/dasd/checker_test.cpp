// The strict checker on hand-damaged packs: each finding names cylinder, head, record and
// dataset; the damage Hercules' tools miss (docs/volumes-2314.md, "The checker") is caught.
#include "emulator/core/error.h"
#include "emulator/dasd/pack_checker.h"
#include "pack_test_support.h"

#include <fstream>

namespace emu::dasd {
namespace {

using test::new_volume;
using test::pattern;
using test::ScratchDir;

const DatasetAttributes fb80{dsorg_ps, recfm_f | recfm_blocked, 80, 3520};

struct Damaged {
    ScratchDir dir;
    std::filesystem::path path = dir / "d.2314";
    std::optional<dev::CkdImage> image;
    std::optional<ImageVolumeStore> store;
    std::optional<Volume> volume;
    Damaged() {
        image.emplace(new_volume(path, "DMG001"));
        store.emplace(*image);
        volume.emplace(*store);
        volume->put_sequential("DATA.SEQ", fb80, {},
                               {pattern(3520, 1), pattern(3520, 2), pattern(800, 3)});
        volume->allocate("DATA.LIB", DatasetAttributes{dsorg_po, recfm_f | recfm_blocked, 80, 800},
                         SpaceRequest{SpaceUnit::tracks, 3, 0, 3});
        volume->put_member("DATA.LIB", "BETA", {pattern(800, 4)});
        volume->put_member("DATA.LIB", "ALPHA", {pattern(800, 5)});
    }
    // The raw slot bytes of a track.
    void patch(std::uint16_t cylinder, std::uint16_t head, std::size_t offset,
               std::vector<std::uint8_t> bytes) {
        std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(static_cast<std::streamoff>(512 + (cylinder * 20u + head) * 7680u + offset));
        file.write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<std::streamsize>(bytes.size()));
    }
    DscbRecord dscb(const Cchhr& at) {
        for (const dev::CkdRecord& r : image->read_track(at.cylinder, at.head).records) {
            if (r.count.record == at.record) {
                DscbRecord out;
                std::copy(r.key.begin(), r.key.end(), out.key.begin());
                std::copy(r.data.begin(), r.data.end(), out.data.begin());
                return out;
            }
        }
        return {};
    }
    void put_dscb(const Cchhr& at, const DscbRecord& record) {
        store->write_key_data(at.cylinder, at.head, at.record, record.key, record.data);
    }
    std::string findings() {
        std::string text;
        for (const Finding& f : check_pack(*image).findings) {
            text += f.text() + "\n";
        }
        return text;
    }
    std::size_t errors() { return check_pack(*image).errors(); }
};

TEST(Checker, AcceptsTheUndamagedPack) {
    Damaged pack;
    EXPECT_EQ(pack.findings(), "");
}

TEST(Checker, TrackHeaderThatDisagreesWithItsSlot) {
    Damaged pack;
    pack.patch(1, 2, 3, {0x00, 0x05}); // HA head 5 in the slot of head 2
    const std::string text = pack.findings();
    EXPECT_NE(text.find("error: cyl 1 head 2 "), std::string::npos) << text;
}

TEST(Checker, RecordOverrunningTheEndOfTrackMarker) {
    Damaged pack;
    // The first data record of DATA.SEQ (cyl 1 head 0 rec 1) claims 7600 bytes.
    pack.patch(1, 0, 5 + 8 + 8 + 6, {0x1D, 0xB0});
    const std::string text = pack.findings();
    EXPECT_NE(text.find("error: cyl 1 head 0"), std::string::npos) << text;
    EXPECT_NE(text.find("end-of-track"), std::string::npos) << text;
    // ... and DATA.SEQ can no longer be followed to its EOF.
    EXPECT_NE(text.find("(DATA.SEQ)"), std::string::npos) << text;
}

TEST(Checker, CountNamingAnotherTrackAndRecordNumbering) {
    Damaged pack;
    dev::CkdTrack track = pack.image->read_track(1, 1);
    track.records[1].count.head = 7;
    track.records[2].count.record = 9;
    pack.image->write_track(track);
    const std::string text = pack.findings();
    EXPECT_NE(text.find("cyl 1 head 1 rec 1 count names cyl 1 head 7"), std::string::npos) << text;
    EXPECT_NE(text.find("is numbered 9"), std::string::npos) << text;
}

TEST(Checker, SequentialDatasetWithoutEof) {
    Damaged pack;
    const DatasetInfo seq = *pack.volume->find("DATA.SEQ");
    const TrackNumber last = seq.extents[0].last_track();
    dev::CkdTrack track = pack.image->read_track(0 + last / 20, last % 20);
    track.records.pop_back(); // the EOF
    pack.image->write_track(track);
    const std::string text = pack.findings();
    EXPECT_NE(text.find("(DATA.SEQ) the data: no end-of-file record within its 2 tracks"),
              std::string::npos)
        << text;
}

TEST(Checker, SpaceBothFreeAndAllocated) {
    Damaged pack;
    const Cchhr f5_at{0, 1, 2};
    Format5Dscb f5 = Format5Dscb::decode(pack.dscb(f5_at));
    f5.extents[25] = FreeExtent{20, 0, 1}; // DATA.SEQ's first track
    pack.put_dscb(f5_at, f5.encode());
    const std::string text = pack.findings();
    EXPECT_NE(text.find("error: cyl 1 head 0 (DATA.SEQ) 1 track(s) from here are free in the F5 "
                        "and allocated to DATA.SEQ"),
              std::string::npos)
        << text;
}

TEST(Checker, OverlappingExtentsNameBothDatasets) {
    Damaged pack;
    const DatasetInfo lib = *pack.volume->find("DATA.LIB");
    Format1Dscb f1 = lib.f1;
    f1.extents[0] = pack.volume->find("DATA.SEQ")->extents[0];
    pack.put_dscb(lib.dscb, f1.encode());
    const std::string text = pack.findings();
    EXPECT_NE(text.find("(DATA.LIB) the track is also allocated to DATA.SEQ"), std::string::npos)
        << text;
}

TEST(Checker, ExtentOutsideTheVolumeAndBadDates) {
    Damaged pack;
    const DatasetInfo seq = *pack.volume->find("DATA.SEQ");
    Format1Dscb f1 = seq.f1;
    f1.created = DasdDate{1971, 366};
    f1.extents[1] = Extent{1, 1, 210, 0, 210, 3};
    f1.extent_count = 2;
    pack.put_dscb(seq.dscb, f1.encode());
    const std::string text = pack.findings();
    EXPECT_NE(text.find("rec 3 (DATA.SEQ) creation date: day 366 of 1971"), std::string::npos)
        << text;
    EXPECT_NE(text.find("extent 2 (cyl 210 head 0 to cyl 210 head 3) is not inside"),
              std::string::npos)
        << text;
}

TEST(Checker, DirectoryOutOfOrderAndKeyWrong) {
    Damaged pack;
    const DatasetInfo lib = *pack.volume->find("DATA.LIB");
    const TrackNumber t = lib.extents[0].first_track();
    dev::CkdTrack track = pack.image->read_track(t / 20, t % 20);
    std::swap_ranges(track.records[1].data.begin() + 2, track.records[1].data.begin() + 10,
                     track.records[1].data.begin() + 14); // ALPHA <-> BETA names
    pack.image->write_track(track);
    const std::string text = pack.findings();
    EXPECT_NE(text.find("(DATA.LIB) directory entry ALPHA is not in ascending order"),
              std::string::npos)
        << text;
}

TEST(Checker, WrongF4ConstantAndDanglingF3Pointer) {
    Damaged pack;
    Format4Dscb f4 = Format4Dscb::decode(pack.dscb({0, 1, 1}));
    f4.tolerance = 512;
    pack.put_dscb({0, 1, 1}, f4.encode());
    const DatasetInfo seq = *pack.volume->find("DATA.SEQ");
    Format1Dscb f1 = seq.f1;
    f1.extent_count = 4;
    f1.next = Cchhr{0, 1, 20};
    pack.put_dscb(seq.dscb, f1.encode());
    const std::string text = pack.findings();
    EXPECT_NE(text.find("F4 DS4DEVTL is 512, the 2314's is 534"), std::string::npos) << text;
    EXPECT_NE(text.find("(DATA.SEQ) DS1PTRDS cyl 0 head 1 rec 20 does not lead to an F3"),
              std::string::npos)
        << text;
}

TEST(Checker, DosBitStateIsANoteAndOrphanF3AnError) {
    Damaged pack;
    Format4Dscb f4 = Format4Dscb::decode(pack.dscb({0, 1, 1}));
    f4.vtoc_indicators |= vtoci_dos;
    pack.put_dscb({0, 1, 1}, f4.encode());
    EXPECT_EQ(pack.errors(), 0u) << pack.findings();
    EXPECT_NE(pack.findings().find("note: cyl 0 head 1 rec 1 the DOS bit"), std::string::npos);
    f4.vtoc_indicators = 0;
    pack.put_dscb({0, 1, 1}, f4.encode());
    pack.put_dscb({0, 1, 20}, Format3Dscb{}.encode());
    EXPECT_NE(pack.findings().find("error: cyl 0 head 1 rec 20 an F3 DSCB no F1 points at"),
              std::string::npos)
        << pack.findings();
}

TEST(Checker, NoVolumeLabel) {
    ScratchDir dir;
    dev::CkdImage image = dev::CkdImage::create(dir / "raw.2314");
    const CheckReport report = check_pack(image);
    ASSERT_FALSE(report.accepted());
    EXPECT_NE(report.findings.back().text().find("cyl 0 head 0 rec 3 no VOL1"), std::string::npos);
}

} // namespace
} // namespace emu::dasd

namespace emu::dasd {
namespace {

// Issue 16: a writer did not check the volume first, so an F5 that called DATA.SEQ's first
// track free let the next allocation write over it. Every write that takes or gives space now
// checks the VTOC's space first and refuses a volume that breaks it, writing nothing.
TEST(Checker, AWriterRefusesAVolumeWhoseF5CallsAllocatedTracksFree) {
    Damaged pack;
    const Cchhr f5_at{0, 1, 2};
    Format5Dscb f5 = Format5Dscb::decode(pack.dscb(f5_at));
    f5.extents[25] = FreeExtent{20, 0, 1}; // DATA.SEQ's first track, cylinder 1 head 0
    pack.put_dscb(f5_at, f5.encode());
    pack.image->sync();
    const std::string before = test::read_file(pack.path);
    try {
        pack.volume->put_sequential("DATA.NEW", fb80, {}, {pattern(3520, 9)});
        FAIL() << "the write went ahead";
    } catch (const emu::InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "volume DMG001: the F5 DSCB calls track 20 (cylinder 1 head 0) free, but "
                  "dataset DATA.SEQ (extent 0) holds it: the VTOC is inconsistent and nothing is "
                  "written (m44 pack check lists what is wrong)");
    }
    EXPECT_THROW(pack.volume->allocate("DATA.TWO", fb80, SpaceRequest{SpaceUnit::tracks, 1, 0, 1}),
                 emu::InputError);
    EXPECT_THROW(pack.volume->extend("DATA.LIB", 1), emu::InputError);
    EXPECT_THROW(pack.volume->remove("DATA.LIB"), emu::InputError);
    pack.image->sync();
    EXPECT_EQ(test::read_file(pack.path), before);
}

} // namespace
} // namespace emu::dasd
