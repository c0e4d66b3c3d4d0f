// Tests of the control curves (docs/layouts.md section 9; thesis l. 3595-3740, fig 3.21, R-C1):
// a TCC and an ACC in UPIC form with P1 as the pivot and the differences as flesh rows, byte for
// byte; RCC and SCC values; growth by copy; the library forms of UPIC arrays and value curves
// and the checks of their loads.
#include "animsys/core/control_curve.h"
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

// R-C1: "what is stored is DP1=p2-p1, DP2=P3-P2 ..." in UPIC form; P1 is the pivot.
TEST(ControlPathCurve, RC1TccStoresP1AndTheDifferencesInUpicForm) {
    Area t;
    const std::vector<CurvePoint> path{{1.0, 1.0}, {2.0, 1.0}, {2.0, 3.0}};
    ControlPathCurve tcc = ControlPathCurve::create(t.area, ArrayKind::tcc, "PATH1", path);
    EXPECT_EQ(t.area.kind(tcc.handle()), ArrayKind::tcc);
    EXPECT_EQ(t.core().load_u8(t.area.block_origin(tcc.handle()) + 4), 0x08);
    const std::uint32_t base = t.area.address(tcc.handle());
    // NA 4, NU 4, HA 1, HU 1, 0; the pivot P1 (1, 1), I 0; DP1 (1, 0) and DP2 (0, 2), I 1.
    EXPECT_EQ(t.bytes(base, 40), (Bytes{0,    4,    0, 4, 0,    1,    0, 1, 0, 0, //
                                        0x41, 0x10, 0, 0, 0x41, 0x10, 0, 0, 0, 0, //
                                        0x41, 0x10, 0, 0, 0,    0,    0, 0, 0, 1, //
                                        0,    0,    0, 0, 0x41, 0x20, 0, 0, 0, 1}));
    EXPECT_EQ(tcc.point_count(), 3);
    EXPECT_EQ(tcc.first_point(), (CurvePoint{1.0, 1.0}));
    EXPECT_EQ(tcc.differences(), (std::vector<CurvePoint>{{1.0, 0.0}, {0.0, 2.0}}));
    EXPECT_EQ(tcc.points(), path);
    ControlPathCurve again(t.area, tcc.handle());
    EXPECT_EQ(again.points(), path);
}

TEST(ControlPathCurve, RC1AccGrowsByCopyWhenAPointIsAppended) {
    Area t;
    ControlPathCurve acc = ControlPathCurve::create(
        t.area, ArrayKind::acc, "ATT1", std::vector<CurvePoint>{{0.0, 0.0}, {0.5, 0.5}});
    EXPECT_EQ(t.area.kind(acc.handle()), ArrayKind::acc);
    EXPECT_EQ(acc.upic().rows_allowed(), 3);
    acc.append_point({1.5, 0.5}); // NA 3 -> 13
    EXPECT_EQ(acc.upic().rows_allowed(), 13);
    EXPECT_EQ(acc.points(), (std::vector<CurvePoint>{{0.0, 0.0}, {0.5, 0.5}, {1.5, 0.5}}));
    EXPECT_EQ(acc.differences().back(), (CurvePoint{1.0, 0.0}));
    EXPECT_EQ(error_of<ArrayError>([&] {
                  (void)ControlPathCurve::create(t.area, ArrayKind::tcc, "ONE",
                                                 std::vector<CurvePoint>{{1.0, 1.0}});
              }),
              "TCC ONE: a control path needs two points or more");
    EXPECT_THROW((void)ControlPathCurve::create(t.area, ArrayKind::rcc, "NO",
                                                std::vector<CurvePoint>{{0, 0}, {1, 1}}),
                 ArrayError);
    EXPECT_THROW((void)UpicArray::create(t.area, ArrayKind::spic, "MAN", "", 4, 1), ArrayError);
    const ArrayHandle spic = t.area.allocate(ArrayKind::spic, {.a = "MAN"}, 32, 16);
    EXPECT_THROW((void)UpicArray(t.area, spic), ArrayError);
}

// R-C1, fig 3.21: an RCC stores Dtheta(n), an SCC SCALE(n), 4 bytes each after the header.
TEST(RotationScaleCurve, RC1RccAndSccAreByteExact) {
    Area t;
    RotationScaleCurve rcc = RotationScaleCurve::create(t.area, ArrayKind::rcc, "SPIN", 4);
    EXPECT_EQ(rcc.append(10.0), 1);
    EXPECT_EQ(rcc.append(-10.0), 2);
    EXPECT_EQ(rcc.append(0.0), 3);
    EXPECT_EQ(t.bytes(t.area.address(rcc.handle()), 24),
              (Bytes{0,    4,    0, 3, 0, 3, 0, 0, 0x41, 0xA0, 0, 0,
                     0xC1, 0xA0, 0, 0, 0, 0, 0, 0, 0,    0,    0, 0}));
    RotationScaleCurve scc = RotationScaleCurve::create(t.area, ArrayKind::scc, "GROW", 2);
    (void)scc.append(1.5);
    EXPECT_EQ(t.bytes(t.area.address(scc.handle()), 12),
              (Bytes{0, 2, 0, 1, 0, 4, 0, 0, 0x41, 0x18, 0, 0}));
    EXPECT_EQ(scc.value(1), 1.5);
    scc.set_value(1, 2.0);
    EXPECT_EQ(scc.values(), std::vector<double>{2.0});
    EXPECT_THROW((void)scc.value(2), ArrayError);
}

TEST(RotationScaleCurve, RU4GrowsByCopyAndRoundTripsItsLibraryForm) {
    Area t;
    RotationScaleCurve rcc = RotationScaleCurve::create(t.area, ArrayKind::rcc, "SPIN", 1);
    const ArrayHandle handle = rcc.handle();
    for (int i = 0; i < 6; ++i) {
        (void)rcc.append(5.0 * i);
    }
    EXPECT_EQ(rcc.handle(), handle);
    EXPECT_EQ(rcc.rows_allowed(), 9); // 1 -> 5 -> 9: NA + max(NA / 2, 4)
    EXPECT_EQ(rcc.value(6), 25.0);
    const Bytes item = rcc.item_bytes();
    EXPECT_EQ(item.size(), 8U + 6U * 4U);
    RotationScaleCurve copy = RotationScaleCurve::load(t.area, ArrayKind::rcc, "SPIN2", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(copy.values(), rcc.values());
    const auto load_error = [&](ArrayKind kind, const Bytes& bytes) {
        return error_of<emu::InputError>(
            [&] { (void)RotationScaleCurve::load(t.area, kind, "BAD", bytes); });
    };
    EXPECT_EQ(load_error(ArrayKind::scc, item), "SCC BAD: header, KIND: 3 where 4 is required");
    Bytes b = item;
    b[8 + 4 + 1] = 0x01; // V(2) unnormalised
    EXPECT_EQ(load_error(ArrayKind::rcc, b),
              "RCC BAD: row 2, V(2): not a normalised short floating-point number");
    b = item;
    b.push_back(0);
    EXPECT_EQ(load_error(ArrayKind::rcc, b),
              "RCC BAD: header, NU: 6 values need 32 bytes; the item is 33");
}

TEST(UpicArray, LibraryFormRoundTripsAndLoadChecksEveryRow) {
    Area t;
    UpicArray upic = UpicArray::create(t.area, "MAN1", "LEG", 5, 3);
    (void)upic.add_hinge({.x = 1.0, .y = 0.5, .intensity = 1});
    (void)upic.add_point({.x = -2.5, .y = 1.0, .intensity = 0});
    (void)upic.add_point({.x = 2.5, .y = 1.0, .intensity = 1});
    const Bytes item = upic.item_bytes();
    EXPECT_EQ(item.size(), 10U * upic.rows_used()); // rows 1..NU
    UpicArray copy = UpicArray::load(t.area, "MAN2", "LEG", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(copy.rows_allowed(), upic.rows_allowed());
    EXPECT_EQ(copy.point(6).x, 2.5);
    EXPECT_EQ(t.area.flags(copy.handle()), flag_library_copy);
    const std::size_t blocks = t.area.blocks().size();
    const auto load_error = [&](const Bytes& bytes, ArrayKind kind = ArrayKind::upic) {
        return error_of<emu::InputError>(
            [&] { (void)UpicArray::load(t.area, "BAD", "LEG", bytes, kind); });
    };
    Bytes b = item;
    b[1] = 5; // NA 5 < NU 6
    EXPECT_EQ(load_error(b), "UPIC BAD.LEG: header, NU: 6 is more than NA 5");
    b = item;
    b.resize(50);
    EXPECT_EQ(load_error(b), "UPIC BAD.LEG: header, NU: 6 rows are not the item's 50 bytes");
    b = item;
    b[7] = 4; // HU 4 > HA 3
    EXPECT_EQ(load_error(b), "UPIC BAD.LEG: header, HU: 4 is not 1 to HA 3");
    b = item;
    b[29] = 2; // the attachment hinge's intensity
    EXPECT_EQ(load_error(b), "UPIC BAD.LEG: row 3, I: 2 is not 0 or 1 for a hinge");
    b = item;
    b[30] = 0x41; // the free hinge slot, row 4
    EXPECT_EQ(load_error(b), "UPIC BAD.LEG: row 4, X: a free hinge slot is not zero");
    b = item;
    b[58] = 0xFF; // flesh row 6 intensity negative
    EXPECT_EQ(load_error(b), "UPIC BAD.LEG: row 6, I: -255 is negative");
    b = item;
    b[9] = 1;
    EXPECT_EQ(load_error(b), "UPIC BAD.LEG: header, halfword 5: not zero");
    EXPECT_EQ(load_error(item, ArrayKind::tcc), "TCC BAD.LEG: header, HA: a control curve has "
                                                "HA = HU = 1");
    EXPECT_EQ(t.area.blocks().size(), blocks);
    // A TCC's library form loads as a TCC.
    ControlPathCurve tcc = ControlPathCurve::create(t.area, ArrayKind::tcc, "PATH1",
                                                    std::vector<CurvePoint>{{0, 0}, {1, 2}});
    const UpicArray loaded =
        UpicArray::load(t.area, "PATH2", "", tcc.upic().item_bytes(), ArrayKind::tcc);
    EXPECT_EQ(ControlPathCurve(t.area, loaded.handle()).points(), tcc.points());
}

} // namespace
} // namespace anim
