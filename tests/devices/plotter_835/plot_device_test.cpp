// Tests of the CalComp 835 (devices/plotter_835): the record format, lens masks and clipping,
// the controller's timing, bad records on line and off line, and snapshots.
#include "devices/plotter_835/calcomp_835.h"
#include "devices/plotter_835/plot_controller.h"
#include "devices/tape_2400/aws_tape.h"
#include "emulator/core/error.h"
#include "tests/devices/plotter_835/plot_rig.h"

#include <gtest/gtest.h>

namespace {

using dev::PlotRecord;
using dev::PlotRecordType;
namespace p835 = dev::plot835;

std::vector<std::uint8_t> bytes_of(std::initializer_list<PlotRecord> records) {
    return dev::encode_records(std::vector<PlotRecord>(records));
}

std::filesystem::path tape_of(const std::filesystem::path& dir,
                              std::vector<std::vector<std::uint8_t>> blocks, bool tape_mark) {
    std::vector<dev::AwsRecord> records;
    for (auto& b : blocks) {
        records.push_back({.data = std::move(b)});
    }
    if (tape_mark) {
        records.push_back({.data = {}, .tape_mark = true});
    }
    const auto bytes = dev::AwsTape::encode(records);
    const auto path = dir / "plot.aws";
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    return path;
}

TEST(PlotRecords, EncodeDecodeRoundTrip) {
    const std::vector<PlotRecord> records{PlotRecord::move(-8192, 8191), PlotRecord::draw(4095, 0),
                                          PlotRecord::intensity(2), PlotRecord::advance_film(3),
                                          PlotRecord::end_of_plot()};
    const auto bytes = dev::encode_records(records);
    ASSERT_EQ(bytes.size(), 20u);
    EXPECT_EQ(bytes[0] >> 4, 1); // MOVE
    for (std::size_t i = 0; i < records.size(); ++i) {
        const auto d = dev::decode_record(bytes, i * 4);
        ASSERT_TRUE(d.record);
        EXPECT_EQ(*d.record, records[i]);
    }
    EXPECT_EQ(dev::encode_record(PlotRecord::draw(1, 2)), 0x20004002u);
    EXPECT_THROW(PlotRecord::draw(8192, 0), std::out_of_range);
}

TEST(PlotRecords, UnknownTypeAndTruncatedRecord) {
    const std::vector<std::uint8_t> bad{0x70, 0, 0, 0, 0x20, 0};
    const auto unknown = dev::decode_record(bad, 0);
    EXPECT_FALSE(unknown.record);
    EXPECT_EQ(unknown.fault, dev::RecordFault::unknown_type);
    EXPECT_EQ(unknown.type_code, 7);
    const auto cut = dev::decode_record(bad, 4);
    EXPECT_EQ(cut.fault, dev::RecordFault::truncated);
    EXPECT_EQ(cut.bytes_present, 2u);
}

TEST(LensMask, AperturesHaveTheirAspects) {
    using dev::Lens;
    using dev::LensMask;
    EXPECT_EQ(LensMask::for_lens(Lens::mm16).height, 2991); // 0.404 x 0.295 in
    EXPECT_EQ(LensMask::for_lens(Lens::mm35).height, 2987); // Academy 0.864 x 0.630 in
    EXPECT_EQ(LensMask::for_lens(Lens::tv).height, 3072);   // 4:3
    EXPECT_EQ(LensMask::for_lens(Lens::full_raster).height, 4096);
    const auto tv = LensMask::for_lens(Lens::tv);
    EXPECT_FALSE(tv.contains({2.0, 513.0}));   // a rounded corner
    EXPECT_TRUE(tv.contains({2048.0, 513.0})); // the bottom edge's middle
    EXPECT_EQ(dev::lens_from_name("tv"), Lens::tv);
    EXPECT_FALSE(dev::lens_from_name("70mm"));
}

TEST(PlotEngine, ClipsFarOffVectorsToTheAperture) {
    dev::PlotEngine engine({.raster = 1024, .lens = dev::Lens::mm16});
    const auto block = bytes_of({PlotRecord::move(-8000, 2048), PlotRecord::draw(8000, 2048),
                                 PlotRecord::move(-8000, -8000), PlotRecord::draw(-7000, -8000),
                                 PlotRecord::advance_film()});
    const auto result = engine.execute_block(block, 1, "block 1");
    ASSERT_FALSE(result.fault);
    const auto frames = engine.take_frames();
    ASSERT_EQ(frames.size(), 1u);
    const auto& f = frames[0];
    ASSERT_EQ(f.strokes.size(), 1u); // the second vector is wholly off the frame
    EXPECT_EQ(f.strokes[0], (dev::FilmStroke{0, 512, 1023, 512, 3}));
    EXPECT_EQ(f.vectors, 2u);
    EXPECT_EQ(f.vectors_clipped, 2u);
    // The visible part is timed (4,096 units), the invisible one as a blanked move.
    const emu::Ticks expected = 5 * p835::record_decode_ns + 3 * p835::move_ns +
                                p835::draw_time_ns(4096) + p835::advance_film_ns;
    EXPECT_EQ(result.plot_ns, expected);
}

TEST(PlotEngine, TimingOfAKnownBlock) {
    dev::PlotEngine engine({.raster = 1024, .lens = dev::Lens::full_raster});
    const auto block = bytes_of({PlotRecord::move(100, 100), PlotRecord::draw(1100, 100),
                                 PlotRecord::intensity(1), PlotRecord::draw(1100, 1100),
                                 PlotRecord::advance_film(2), PlotRecord::end_of_plot()});
    const auto result = engine.execute_block(block, 1, "block 1");
    EXPECT_TRUE(result.end_of_plot);
    // 6 decodes, 8 us move, two 1,000-unit draws (16 + 12 us each), 4 us intensity, two frames.
    EXPECT_EQ(result.plot_ns, 6'000u + 8'000 + 2 * 28'000 + 4'000 + 2 * 250'000'000ull);
    const auto frames = engine.take_frames();
    ASSERT_EQ(frames.size(), 2u); // END after an advance exposes no extra frame
    EXPECT_EQ(frames[0].strokes[1].level, 1);
    EXPECT_TRUE(frames[1].strokes.empty());
    EXPECT_EQ(frames[0].exposure_ns, 5'000u + 8'000 + 2 * 28'000 + 4'000);
}

TEST(PlotController, UnknownRecordNamesFrameAndRecordAndKeepsFrames) {
    const auto dir = plot_test::scratch_dir("unknown");
    auto good = bytes_of({PlotRecord::draw(4000, 4000), PlotRecord::advance_film()});
    auto bad = bytes_of({PlotRecord::draw(0, 4000), PlotRecord::move(0, 0)});
    bad[4] = 0x9F; // record 2: type 9
    dev::PlotController controller(tape_of(dir, {good, bad}, true),
                                   {.raster = 1024, .lens = dev::Lens::full_raster});
    controller.run();
    ASSERT_TRUE(controller.error());
    EXPECT_NE(controller.error()->find("frame 2, block 2, record 2 (byte 4"), std::string::npos)
        << *controller.error();
    EXPECT_NE(controller.error()->find("unknown type 9"), std::string::npos);
    const auto frames = controller.take_frames();
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_FALSE(frames[0].partial);
    EXPECT_TRUE(frames[1].partial);
    EXPECT_EQ(frames[1].strokes.size(), 1u);
}

TEST(PlotController, TruncatedRecordIsReported) {
    const auto dir = plot_test::scratch_dir("truncated");
    auto block = bytes_of({PlotRecord::draw(4000, 4000), PlotRecord::draw(0, 4000)});
    block.resize(7);
    dev::PlotController controller(tape_of(dir, {block}, true));
    controller.run();
    ASSERT_TRUE(controller.error());
    EXPECT_NE(controller.error()->find("frame 1, block 1, record 2 (byte 4"), std::string::npos)
        << *controller.error();
    EXPECT_NE(controller.error()->find("truncated record (3 of 4 bytes)"), std::string::npos);
}

TEST(PlotController, TapeWithoutAnEndIsReported) {
    const auto dir = plot_test::scratch_dir("noend");
    dev::PlotController controller(
        tape_of(dir,
                {bytes_of({PlotRecord::draw(100, 100), PlotRecord::advance_film(),
                           PlotRecord::draw(200, 0)})},
                true));
    EXPECT_EQ(controller.count_frames(), 1u);
    controller.run();
    ASSERT_TRUE(controller.error());
    EXPECT_NE(controller.error()->find("a tape mark after block 1 (record 3 of the run) and no "
                                       "end-of-plot record; frame 2 was open"),
              std::string::npos)
        << *controller.error();
    EXPECT_EQ(controller.take_frames().size(), 2u);
}

TEST(CalComp835, BadRecordOnLineIsUnitCheckWithDataCheck) {
    plot_test::PlotRig rig;
    auto& sup = rig.supervisor();
    const std::uint32_t data = sup.allocate_resident("TEST DATA", 16);
    const std::uint32_t ccw = sup.allocate_resident("TEST CCW", 8);
    sup.storage().store_u32(data, dev::encode_record(PlotRecord::draw(100, 100)));
    sup.storage().store_u32(data + 4, 0xC0000000u); // type 12
    emu::ChannelProgramWriter(sup.storage(), ccw, 8).add(0x01, data, 0, 8);
    const emu::IoResult result = sup.execute(rig.address, ccw);
    EXPECT_TRUE(result.unit_check());
    ASSERT_EQ(result.sense.size(), 1u);
    EXPECT_EQ(result.sense[0], dev::CalComp835::SenseBit::data_check);
    ASSERT_TRUE(rig.plotter.last_fault());
    EXPECT_NE(rig.plotter.last_fault()->message.find("frame 1, write 1, record 2"),
              std::string::npos);
}

TEST(CalComp835, RejectsUnknownCommandAndSavesItsState) {
    plot_test::PlotRig rig;
    auto& sup = rig.supervisor();
    const std::uint32_t ccw = sup.allocate_resident("TEST CCW", 8);
    emu::ChannelProgramWriter(sup.storage(), ccw, 8).add(0x02, 0x1000, 0, 4); // read
    const emu::IoResult result = sup.execute(rig.address, ccw);
    EXPECT_TRUE(result.unit_check());
    ASSERT_EQ(result.sense.size(), 1u);
    EXPECT_EQ(result.sense[0], dev::CalComp835::SenseBit::command_reject);
    rig.plotter.engine().execute_block(bytes_of({PlotRecord::draw(1000, 2000)}), 1, "write 1");
    auto save = emu::StateArchive::for_save();
    rig.plotter.serialize(save);
    dev::CalComp835 other;
    auto load = emu::StateArchive::for_load(save.bytes());
    other.serialize(load);
    EXPECT_TRUE(load.at_end());
    auto again = emu::StateArchive::for_save();
    other.serialize(again);
    EXPECT_EQ(again.bytes(), save.bytes());
    EXPECT_EQ(other.engine().open_frame().strokes.size(), 1u);
}

TEST(Plotter835Config, RefusesOtherRasters) {
    EXPECT_THROW(dev::PlotEngine({.raster = 2048}), emu::ConfigError);
    EXPECT_NO_THROW(dev::PlotEngine({.raster = 4096}));
}

} // namespace
