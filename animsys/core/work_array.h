// A routine's work array in the array area (docs/layouts.md section 13, "Work arrays"): KIND
// X'0F', made by ArrayArea::allocate_work when the routine needs it (not cleared: the routine
// stores every word before it reads it) and freed when this object goes, on every path, so
// that a routine's work space counts against core while it runs. REAL*4 values are stored as
// their images: the STE was charged by the unit that computed them, and a load is the RX
// operand of the statement that uses it.
#pragma once

#include "animsys/core/array_area.h"
#include "emulator/hfp/real4.h"

#include <cstdint>
#include <span>
#include <string_view>

namespace anim {

class WorkArray {
public:
    WorkArray(ArrayArea& area, std::string_view name, std::uint32_t bytes);
    ~WorkArray();
    WorkArray(const WorkArray&) = delete;
    WorkArray& operator=(const WorkArray&) = delete;

    // The core address of byte `offset`, taken afresh at each call: an allocation may compact
    // the area and move the array.
    std::uint32_t address(std::uint32_t offset = 0) const {
        return m_area.address(m_handle) + offset;
    }
    std::uint32_t size() const { return m_bytes; }
    std::span<const std::uint8_t> view() const { return m_area.storage().view(address(), m_bytes); }

    void put_e(std::uint32_t offset, emu::Real4 value) {
        m_area.storage().store_u32(address(offset), value.to_bits());
    }
    emu::Real4 get_e(std::uint32_t offset) const {
        return emu::Real4::from_bits(m_area.storage().load_u32(address(offset)));
    }

private:
    ArrayArea& m_area;
    ArrayHandle m_handle;
    std::uint32_t m_bytes;
};

} // namespace anim
