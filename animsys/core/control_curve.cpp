// Control curves in core: thesis l. 3595-3740 and fig 3.21 (R-C1), docs/layouts.md section 9.
// A TCC or ACC keeps P1 in the pivot row so that it is drawn where it was sketched and is
// rotated or scaled about its start; only the differences drive an activity. Values are short
// HFP rounded on store (layouts.md section 0); the absolute points are summed from what is
// stored, so what is read back is what the 360 would compute from the array.
#include "animsys/core/control_curve.h"

#include "animsys/core/routines.h"

#include "emulator/core/error.h"
#include "emulator/hfp/hfp.h"

namespace anim {

namespace {

constexpr std::uint16_t value_bytes = 4;

bool path_kind(ArrayKind kind) {
    return kind == ArrayKind::tcc || kind == ArrayKind::acc;
}

std::uint16_t kind_code(ArrayKind kind) {
    return kind == ArrayKind::rcc ? 3 : 4;
}

} // namespace

ControlPathCurve ControlPathCurve::create(ArrayArea& area, ArrayKind kind, std::string_view name,
                                          std::span<const CurvePoint> points, std::uint16_t spare) {
    const Entry called(area, Group::array_io);
    const std::string what = std::string(array_kind_name(kind)) + " " + std::string(name);
    if (!path_kind(kind)) {
        throw ArrayError(what + ": a path curve is a TCC or an ACC");
    }
    if (points.size() < 2) {
        throw ArrayError(what + ": a control path needs two points or more");
    }
    if (points.size() - 1 + spare > 32'000) {
        throw ArrayError(what + ": too many points for one array");
    }
    // Every value is checked before the array is made.
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string field = "P" + std::to_string(i + 1);
        (void)e_bits(points[i].x, what, field + " x");
        (void)e_bits(points[i].y, what, field + " y");
        if (i > 0) {
            (void)e_bits(points[i].x - points[i - 1].x, what, "DP" + std::to_string(i) + " x");
            (void)e_bits(points[i].y - points[i - 1].y, what, "DP" + std::to_string(i) + " y");
        }
    }
    UpicArray upic = UpicArray::create(area, kind, name, "",
                                       static_cast<std::uint16_t>(points.size() - 1 + spare), 1);
    upic.set_point(UpicArray::pivot_row, {.x = points[0].x, .y = points[0].y, .intensity = 0});
    for (std::size_t i = 1; i < points.size(); ++i) {
        (void)upic.add_point({.x = points[i].x - points[i - 1].x,
                              .y = points[i].y - points[i - 1].y,
                              .intensity = 1});
    }
    return ControlPathCurve(area, upic);
}

ControlPathCurve::ControlPathCurve(ArrayArea& area, ArrayHandle handle)
    : m_area(&area), m_upic(area, handle) {
    if (!path_kind(area.kind(handle))) {
        throw ArrayError("array " + area.name(handle) + " is not a TCC or an ACC");
    }
}

int ControlPathCurve::point_count() const {
    return m_upic.rows_used() - 1;
}

CurvePoint ControlPathCurve::first_point() const {
    const UpicPoint p = m_upic.point(UpicArray::pivot_row);
    return {p.x, p.y};
}

std::vector<CurvePoint> ControlPathCurve::differences() const {
    std::vector<CurvePoint> list;
    for (int row = m_upic.first_flesh_row(); row <= m_upic.rows_used(); ++row) {
        const UpicPoint p = m_upic.point(row);
        list.push_back({p.x, p.y});
    }
    return list;
}

std::vector<CurvePoint> ControlPathCurve::points() const {
    std::vector<CurvePoint> list{first_point()};
    for (const CurvePoint& d : differences()) {
        list.push_back({list.back().x + d.x, list.back().y + d.y});
    }
    return list;
}

void ControlPathCurve::append_point(const CurvePoint& point) {
    const CurvePoint last = points().back();
    // Checked before add_point, which would grow the array first.
    const std::string what =
        std::string(array_kind_name(m_area->kind(handle()))) + " " + m_area->name(handle());
    (void)e_bits(point.x - last.x, what, "DP x");
    (void)e_bits(point.y - last.y, what, "DP y");
    (void)m_upic.add_point({.x = point.x - last.x, .y = point.y - last.y, .intensity = 1});
}

RotationScaleCurve RotationScaleCurve::create(ArrayArea& area, ArrayKind kind,
                                              std::string_view name, int values) {
    const Entry called(area, Group::array_io);
    if (kind != ArrayKind::rcc && kind != ArrayKind::scc) {
        throw ArrayError(std::string(array_kind_name(kind)) + " " + std::string(name) +
                         ": a value curve is an RCC or an SCC");
    }
    return {area, create_table(area, kind, {.a = std::string(name), .b = "", .frame = 0}, values,
                               value_bytes, kind_code(kind))};
}

RotationScaleCurve::RotationScaleCurve(ArrayArea& area, ArrayHandle handle)
    : RowTable(area, handle, area.kind(handle) == ArrayKind::rcc ? ArrayKind::rcc : ArrayKind::scc,
               value_bytes) {}

RotationScaleCurve RotationScaleCurve::load(ArrayArea& area, ArrayKind kind, std::string_view name,
                                            std::span<const std::uint8_t> bytes) {
    const Entry called(area, Group::array_io);
    if (kind != ArrayKind::rcc && kind != ArrayKind::scc) {
        throw ArrayError(std::string(array_kind_name(kind)) + " " + std::string(name) +
                         ": a value curve is an RCC or an SCC");
    }
    const ArrayName array_name{.a = std::string(name), .b = "", .frame = 0};
    const std::string what = item_what(kind, array_name);
    (void)c6_field(name, false, what, "name");
    const int nu = check_item_header(bytes, kind_code(kind), "KIND", what);
    if (bytes.size() != table_header_bytes + std::size_t{value_bytes} * nu) {
        throw emu::InputError(what + ": header, NU: " + std::to_string(nu) + " values need " +
                              std::to_string(table_header_bytes + value_bytes * nu) +
                              " bytes; the item is " + std::to_string(bytes.size()));
    }
    for (int n = 1; n <= nu; ++n) {
        if (!is_stored_e(get_u32(bytes, table_header_bytes + value_bytes * (n - 1U)))) {
            throw emu::InputError(what + ": row " + std::to_string(n) + ", V(" + std::to_string(n) +
                                  "): not a normalised short floating-point number");
        }
    }
    return {area, store_item(area, kind, array_name, bytes, value_bytes)};
}

int RotationScaleCurve::append(double value) {
    const int n = rows_used() + 1;
    const std::uint32_t bits = e_bits(value, what(), "V(" + std::to_string(n) + ")");
    make_room(n);
    area().storage().store_u32(row_address(n), bits);
    set_rows_used(n);
    mark_modified();
    return n;
}

double RotationScaleCurve::value(int n) const {
    if (n < 1 || n > rows_used()) {
        throw ArrayError(what() + " has no value " + std::to_string(n) + " (1-" +
                         std::to_string(rows_used()) + ")");
    }
    return emu::from_hfp_short(area().storage().load_u32(row_address(n)));
}

void RotationScaleCurve::set_value(int n, double value) {
    (void)this->value(n);
    const std::uint32_t bits = e_bits(value, what(), "V(" + std::to_string(n) + ")");
    area().storage().store_u32(row_address(n), bits);
    mark_modified();
}

std::vector<double> RotationScaleCurve::values() const {
    std::vector<double> list;
    for (int n = 1; n <= rows_used(); ++n) {
        list.push_back(value(n));
    }
    return list;
}

} // namespace anim
