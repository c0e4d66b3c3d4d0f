// The core map picture (frontend/raster/core_map_draw.h): bands where the addresses say,
// the used part solid and the rest pale, the array area enlarged beside storage (R-O3, R-M1).
#include "frontend/raster/core_map_draw.h"

#include <gtest/gtest.h>

namespace front {
namespace {

CoreMapPicture two_area_map() {
    CoreMapPicture p;
    p.title = "CORE MAP 262144 BYTES";
    p.storage_bytes = 262'144;
    p.areas = {
        {.origin = 0, .length = 65'536, .used = 65'536, .label = "RESIDENT", .colour = 1},
        {.origin = 65'536, .length = 196'608, .used = 49'152, .label = "ARRAYS", .colour = 2}};
    p.zoom_origin = 65'536;
    p.zoom_length = 196'608;
    p.zoom = {
        {.origin = 65'536, .length = 98'304, .used = 98'304, .label = "UPIC MAN.HEAD", .colour = 3},
        {.origin = 163'840, .length = 98'304, .used = 0, .label = "FREE", .colour = 0}};
    return p;
}

bool same(const std::uint8_t* p, const std::uint8_t* q) {
    return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

// R-O3: the budget of core, drawn. The storage column has its resident quarter solid and the
// array area mostly pale (a quarter used); the enlarged column shows the UPIC block solid and the
// free block in the free colour.
TEST(CoreMapDraw, BandsSitWhereTheirAddressesAreAndShowWhatIsUsed_R_O3) {
    const Image image = draw_core_map(two_area_map(), 1000, 1200);
    ASSERT_EQ(image.width, 1000);
    ASSERT_EQ(image.height, 1200);
    // Columns: storage at x 30..101, rows 70..1140 (1070 px for 256K), drawn to scale.
    const int sx = 30 + 35;
    const int resident_y = 70 + 1070 / 8;        // inside the first quarter
    const int array_used_y = 70 + 1070 * 5 / 16; // the array area's first quarter (used)
    const int array_free_y = 70 + 1070 * 3 / 4;  // past its used part
    EXPECT_FALSE(same(image.at(sx, resident_y), image.at(sx, array_free_y)));
    EXPECT_FALSE(same(image.at(sx, array_used_y), image.at(sx, array_free_y)));
    // The array area block by block (x 550..621): the UPIC block, all used, and the free one.
    const int zx = 550 + 35;
    EXPECT_FALSE(same(image.at(zx, 70 + 1070 / 4), image.at(zx, 70 + 1070 * 3 / 4)));
    // The same picture twice is the same bytes (deterministic).
    EXPECT_EQ(draw_core_map(two_area_map(), 1000, 1200), image);
}

TEST(CoreMapDraw, ManyThinBlocksAreCountedNotOverprinted) {
    CoreMapPicture p = two_area_map();
    p.zoom.clear();
    for (std::uint32_t i = 0; i < 400; ++i) {
        p.zoom.push_back({.origin = 65'536 + i * 480,
                          .length = 480,
                          .used = 240,
                          .label = "UPIC X.Y",
                          .colour = 3});
    }
    const Image many = draw_core_map(p, 1000, 1200);
    p.zoom.resize(1);
    const Image one = draw_core_map(p, 1000, 1200);
    EXPECT_NE(many, one);
}

} // namespace
} // namespace front
