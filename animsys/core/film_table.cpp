// The film table in core: thesis l. 4040-4047 (R-F1, R-F2) and docs/layouts.md section 10, with
// the relative-block addresses of section 12. The addresses are copies of SCN.INDEX's and are
// refreshed from it when the film is read, so set_addresses rewrites them in place.
#include "animsys/core/film_table.h"

#include "animsys/core/core_charges.h"
#include "animsys/core/routines.h"

#include "emulator/core/error.h"

namespace anim {

namespace {

std::uint32_t address_word(const LibraryAddress& a) {
    return (std::uint32_t{a.block} << 16) | a.offset;
}

LibraryAddress address_of(std::uint32_t word) {
    return {static_cast<std::uint16_t>(word >> 16), static_cast<std::uint16_t>(word & 0xFFFFU)};
}

std::vector<std::uint8_t> encode_row(const FilmScene& s, const std::string& what) {
    const std::string at = what + ": scene " + s.scene;
    std::vector<std::uint8_t> row(film_row_bytes, 0);
    put_c6(row, 0, c6_field(s.scene, false, at, "scene name"));
    if (s.last_frame > 32'767) {
        throw ArrayError(at + ": last frame " + std::to_string(s.last_frame) +
                         " is more than 32767");
    }
    put_u16(row, 6, s.last_frame);
    for (const auto& [address, field] :
         {std::pair{s.act, "ACT address"}, std::pair{s.cit, "CIT address"}}) {
        if (address.offset >= library_block_bytes) {
            throw ArrayError(at + ": " + field + ": offset " + std::to_string(address.offset) +
                             " is past the 3520-byte block");
        }
    }
    put_u32(row, 8, address_word(s.act));
    put_u32(row, 12, address_word(s.cit));
    return row;
}

} // namespace

FilmTable FilmTable::create(ArrayArea& area, std::string_view film, int rows) {
    const Entry called(area, Group::array_io);
    return {area,
            create_table(area, ArrayKind::film_table, {.a = std::string(film), .b = "", .frame = 0},
                         rows, film_row_bytes, film_row_bytes)};
}

FilmTable::FilmTable(ArrayArea& area, ArrayHandle handle)
    : RowTable(area, handle, ArrayKind::film_table, film_row_bytes) {}

FilmTable FilmTable::load(ArrayArea& area, std::string_view film,
                          std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    const ArrayName name{.a = std::string(film), .b = "", .frame = 0};
    const std::string what = item_what(ArrayKind::film_table, name);
    (void)c6_field(film, false, what, "name");
    const int nu = check_item_header(bytes, film_row_bytes, "row width", what);
    if (bytes.size() != table_header_bytes + std::size_t{film_row_bytes} * nu) {
        throw emu::InputError(what + ": header, NU: " + std::to_string(nu) + " rows need " +
                              std::to_string(table_header_bytes + film_row_bytes * nu) +
                              " bytes; the item is " + std::to_string(bytes.size()));
    }
    for (int r = 1; r <= nu; ++r) {
        const auto row =
            bytes.subspan(table_header_bytes + film_row_bytes * (r - 1U), film_row_bytes);
        const std::string at = what + ": row " + std::to_string(r) + ", ";
        if (!is_c6_name(row.first(6), false)) {
            throw emu::InputError(at + "scene name: " + c6_display(row.first(6)) +
                                  " is not a name");
        }
        if (get_u16(row, 6) > 32'767) {
            throw emu::InputError(at + "last frame: " + std::to_string(get_u16(row, 6)) +
                                  " is more than 32767");
        }
        if (address_of(get_u32(row, 8)).offset >= library_block_bytes) {
            throw emu::InputError(at + "ACT address: the offset is past the 3520-byte block");
        }
        if (address_of(get_u32(row, 12)).offset >= library_block_bytes) {
            throw emu::InputError(at + "CIT address: the offset is past the 3520-byte block");
        }
    }
    return {area, store_item(area, ArrayKind::film_table, name, bytes, film_row_bytes)};
}

int FilmTable::add(const FilmScene& scene) {
    const Entry called(area(), Group::array_io);
    charges::header(area());
    const std::vector<std::uint8_t> row = encode_row(scene, what());
    charges::row_store(area(), static_cast<std::uint32_t>(row.size()));
    const int r = rows_used() + 1;
    make_room(r);
    write_rows(r, row);
    set_rows_used(r);
    mark_modified();
    return r;
}

int FilmTable::find(std::string_view scene) const {
    C6 key{};
    try {
        key = c6_name(scene);
    } catch (const ArrayError&) {
        return 0;
    }
    for (int r = 1; r <= rows_used(); ++r) {
        if (get_c6(row_bytes(r), 0) == key) {
            return r;
        }
    }
    return 0;
}

FilmScene FilmTable::scene(int row) const {
    if (row < 1 || row > rows_used()) {
        throw ArrayError(what() + ": row " + std::to_string(row) + " is not in use (rows 1-" +
                         std::to_string(rows_used()) + ")");
    }
    const std::vector<std::uint8_t> bytes = row_bytes(row);
    return {.scene = c6_text(get_c6(bytes, 0)),
            .last_frame = get_u16(bytes, 6),
            .act = address_of(get_u32(bytes, 8)),
            .cit = address_of(get_u32(bytes, 12))};
}

void FilmTable::set_addresses(std::string_view scene_name, const LibraryAddress& act,
                              const LibraryAddress& cit) {
    if (find(scene_name) == 0) {
        throw ArrayError(what() + ": scene " + std::string(scene_name) + " is not in the film");
    }
    std::vector<std::pair<int, std::vector<std::uint8_t>>> rewrites;
    for (int r = 1; r <= rows_used(); ++r) {
        FilmScene s = scene(r);
        if (s.scene == scene_name) {
            s.act = act;
            s.cit = cit;
            rewrites.emplace_back(r, encode_row(s, what())); // all checked before any write
        }
    }
    for (const auto& [r, row] : rewrites) {
        write_rows(r, row);
    }
    mark_modified();
}

std::vector<FilmScene> FilmTable::scenes() const {
    std::vector<FilmScene> list;
    for (int r = 1; r <= rows_used(); ++r) {
        list.push_back(scene(r));
    }
    return list;
}

int FilmTable::total_frames() const {
    int total = 0;
    for (int r = 1; r <= rows_used(); ++r) {
        total += scene(r).last_frame;
    }
    return total;
}

} // namespace anim
