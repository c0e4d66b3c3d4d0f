// The map of main storage: which area sits where, how large it is and how much of it is used.
// The thesis plans a "200K machine" with a 20-30K resident control program, overlays for the
// other procedures, and the rest of core for arrays (R-M1, R-O3); this map is how
// that budget is shown and checked.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace emu {

enum class CoreAreaKind : std::uint8_t {
    permanent, // the 360's fixed low-storage locations (PSWs, CSW, CAW, timer)
    resident,  // the resident control program and its work areas
    overlay,   // the overlay area that segments are read into
    arrays,    // the array area
};

// Names an area of the map, in the order areas were added.
enum class AreaId : std::uint8_t {};

struct CoreArea {
    std::string name;
    CoreAreaKind kind = CoreAreaKind::resident;
    std::uint32_t origin = 0;
    std::uint32_t length = 0;
    std::uint32_t used = 0;
    std::uint32_t high_water = 0; // the most `used` has been
};

class CoreMap {
public:
    explicit CoreMap(std::uint32_t storage_bytes) : m_storage_bytes(storage_bytes) {}

    // Adds an area; throws ConfigError if it overlaps another or leaves storage.
    AreaId add(CoreArea area);
    void set_used(AreaId area, std::uint32_t used);
    const CoreArea& area(AreaId id) const { return m_areas.at(static_cast<std::size_t>(id)); }
    // For reports and tests: the area of that name.
    std::optional<CoreArea> find(const std::string& name) const;
    // Every area, in address order.
    std::vector<CoreArea> by_address() const;
    std::uint32_t storage_bytes() const { return m_storage_bytes; }

    // A printed map: one line an area, origin and length in hex and decimal.
    std::string text() const;

private:
    std::uint32_t m_storage_bytes;
    std::vector<CoreArea> m_areas;
};

const char* core_area_kind_name(CoreAreaKind kind);

} // namespace emu
