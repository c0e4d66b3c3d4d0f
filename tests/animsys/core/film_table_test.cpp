// Tests of the film table (docs/layouts.md section 10; thesis l. 4040-4047, R-F1, R-F2): the
// header and rows byte for byte, film order as given, the relative-block addresses (section 12)
// and their refresh, growth by copy, the library form and the checks of its load.
#include "animsys/core/film_table.h"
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

FilmScene title() {
    return {.scene = "TITLE", .last_frame = 120, .act = {3, 100}, .cit = {5, 3000}};
}
FilmScene street() {
    return {.scene = "STREET", .last_frame = 1200, .act = {7, 0}, .cit = {8, 16}};
}

// R-F1: a film is an ordered list of scenes, each with a pointer to its activity table and its
// camera instruction table.
TEST(FilmTable, RF1HeaderAndRowsAreByteExact) {
    Area t;
    FilmTable film = FilmTable::create(t.area, "FILM1", 2);
    EXPECT_EQ(film.add(title()), 1);
    EXPECT_EQ(film.add(street()), 2);
    EXPECT_EQ(t.core().load_u8(t.area.block_origin(film.handle()) + 4), 0x0C);
    EXPECT_EQ(t.bytes(t.area.address(film.handle()), 8 + 32),
              (Bytes{0,    2,    0,    2,    0,    16,   0,    0,                        //
                     0xE3, 0xC9, 0xE3, 0xD3, 0xC5, 0x40, 0x00, 0x78, 0, 3, 0, 100, 0, 5, //
                     0x0B, 0xB8,                                                         //
                     0xE2, 0xE3, 0xD9, 0xC5, 0xC5, 0xE3, 0x04, 0xB0, 0, 7, 0, 0,   0, 8, 0, 16}));
    EXPECT_EQ(film.scene(2), street());
}

// R-F2: the order is the order given; a scene may come back; addresses are refreshed in place.
TEST(FilmTable, RF2OrderIsKeptAndTheTableGrowsByCopy) {
    Area t;
    FilmTable film = FilmTable::create(t.area, "FILM1", 1);
    const ArrayHandle handle = film.handle();
    (void)film.add(street());
    (void)film.add(title()); // NA 1 -> 5
    (void)film.add(street());
    EXPECT_EQ(film.handle(), handle);
    EXPECT_EQ(film.rows_allowed(), 5);
    EXPECT_EQ(film.scenes(), (std::vector<FilmScene>{street(), title(), street()}));
    EXPECT_EQ(film.find("TITLE"), 2);
    EXPECT_EQ(film.find("STREET"), 1);
    EXPECT_EQ(film.find("CHASE"), 0);
    EXPECT_EQ(film.total_frames(), 2520);
    film.set_addresses("STREET", {9, 200}, {10, 0});
    EXPECT_EQ(t.core().load_u32(film.row_address(1) + 8), 0x0009'00C8U);
    EXPECT_EQ(t.core().load_u32(film.row_address(3) + 12), 0x000A'0000U);
    EXPECT_EQ(film.scene(2), title());
}

TEST(FilmTable, BadScenesAreRefusedAndCoreIsUnchanged) {
    Area t;
    FilmTable film = FilmTable::create(t.area, "FILM1", 2);
    (void)film.add(title());
    const Bytes before = t.bytes(t.area.address(film.handle()), 8 + 32);
    FilmScene bad = street();
    bad.act.offset = 3520;
    EXPECT_EQ(error_of<ArrayError>([&] { (void)film.add(bad); }),
              "film table FILM1: scene STREET: ACT address: offset 3520 is past the 3520-byte "
              "block");
    bad = street();
    bad.scene = "STREETS2";
    EXPECT_THROW((void)film.add(bad), ArrayError);
    EXPECT_THROW(film.set_addresses("TITLE", {0, 0}, {0, 4000}), ArrayError);
    EXPECT_THROW(film.set_addresses("CHASE", {0, 0}, {0, 0}), ArrayError);
    EXPECT_EQ(t.bytes(t.area.address(film.handle()), 8 + 32), before);
}

TEST(FilmTable, LibraryFormRoundTripsAndLoadChecksEveryRow) {
    Area t;
    FilmTable film = FilmTable::create(t.area, "FILM1", 4);
    (void)film.add(title());
    (void)film.add(street());
    const Bytes item = film.item_bytes();
    EXPECT_EQ(item.size(), 8U + 2U * 16U);
    FilmTable copy = FilmTable::load(t.area, "FILM2", item);
    EXPECT_EQ(copy.item_bytes(), item);
    EXPECT_EQ(copy.rows_allowed(), 4);
    EXPECT_EQ(copy.scenes(), film.scenes());
    const std::size_t blocks = t.area.blocks().size();
    const auto load_error = [&](const Bytes& bytes) {
        return error_of<emu::InputError>([&] { (void)FilmTable::load(t.area, "BAD", bytes); });
    };
    Bytes b = item;
    b[8 + 16 + 10] = 0x0D; // STREET's ACT offset X'0DC0' = 3520
    b[8 + 16 + 11] = 0xC0;
    EXPECT_EQ(load_error(b),
              "film table BAD: row 2, ACT address: the offset is past the 3520-byte block");
    b = item;
    b[8] = 0x00;
    EXPECT_EQ(load_error(b), "film table BAD: row 1, scene name: X'00C9E3D3C540' is not a name");
    b = item;
    b[5] = 20;
    EXPECT_EQ(load_error(b), "film table BAD: header, row width: 20 where 16 is required");
    b = item;
    b[1] = 1;
    EXPECT_EQ(load_error(b), "film table BAD: header, NU: 2 rows used is more than NA 1");
    b = item;
    b[6] = 1;
    EXPECT_EQ(load_error(b), "film table BAD: header, halfword 4: not zero");
    EXPECT_EQ(t.area.blocks().size(), blocks);
}

} // namespace
} // namespace anim
