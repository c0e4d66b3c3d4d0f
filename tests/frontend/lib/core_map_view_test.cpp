// The core map as a picture's bands (frontend/lib/core_map_view.h): every block of the
// array area a band, and above 48 blocks the runs of one group (the UPICs of one frame) one band,
// so that a core of hundreds of arrays stays readable (R-O3).
#include "frontend/lib/core_map_view.h"

#include <gtest/gtest.h>

namespace {

anim::CoreSnapshot snapshot_of(int frames, int upics_a_frame) {
    anim::CoreSnapshot s;
    s.storage_bytes = 262'144;
    s.array_origin = 0xA000;
    s.array_length = 221'184;
    std::uint32_t at = s.array_origin;
    for (int f = 1; f <= frames; ++f) {
        for (int u = 0; u < upics_a_frame; ++u) {
            s.blocks.push_back(
                {.origin = at,
                 .length = 96,
                 .kind = anim::ArrayKind::upic,
                 .flags = 0,
                 .width = 10,
                 .name = "GRID.L" + std::to_string(u) + "(" + std::to_string(f) + ")",
                 .used = 94});
            at += 96;
        }
    }
    s.blocks.push_back({.origin = at,
                        .length = s.array_origin + s.array_length - at,
                        .kind = anim::ArrayKind::free,
                        .flags = 0,
                        .width = 0,
                        .name = "",
                        .used = 0});
    return s;
}

TEST(CoreMapView, RO3ManyArraysAreGroupedByFrame) {
    const front::CoreMapPicture p = front::core_map_picture(snapshot_of(4, 16), "MAP");
    ASSERT_EQ(p.zoom.size(), 5U); // four frames and the free block
    EXPECT_EQ(p.zoom[0].label, "UPIC GRID(1), 16 ARRAYS");
    EXPECT_EQ(p.zoom[0].length, 16U * 96U);
    EXPECT_EQ(p.zoom[0].used, 16U * 94U);
    EXPECT_EQ(p.zoom[3].label, "UPIC GRID(4), 16 ARRAYS");
    EXPECT_EQ(p.zoom[4].label, "FREE");
}

TEST(CoreMapView, RO3AFewArraysKeepABandEach) {
    const front::CoreMapPicture p = front::core_map_picture(snapshot_of(2, 4), "MAP");
    ASSERT_EQ(p.zoom.size(), 9U);
    EXPECT_EQ(p.zoom[0].label, "UPIC GRID.L0(1)");
}

} // namespace
