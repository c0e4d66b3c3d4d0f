// A routine's work array in the array area (work_array.h).
#include "animsys/core/work_array.h"

#include <string>

namespace anim {

WorkArray::WorkArray(ArrayArea& area, std::string_view name, std::uint32_t bytes)
    : m_area(area),
      m_handle(area.allocate_work({.a = std::string(name), .b = "", .frame = 0}, bytes)),
      m_bytes(bytes) {}

WorkArray::~WorkArray() {
    try {
        m_area.free(m_handle);
    } catch (...) {
        // freeing a live block does not fail; nothing to add to an error in flight
    }
}

} // namespace anim
