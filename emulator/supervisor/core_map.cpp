// The map of main storage; see core_map.h.
#include "emulator/supervisor/core_map.h"

#include "emulator/core/error.h"

#include <algorithm>
#include <cstdio>

namespace emu {

const char* core_area_kind_name(CoreAreaKind kind) {
    switch (kind) {
    case CoreAreaKind::permanent:
        return "permanent";
    case CoreAreaKind::resident:
        return "resident";
    case CoreAreaKind::overlay:
        return "overlay";
    case CoreAreaKind::arrays:
        return "arrays";
    }
    return "?";
}

AreaId CoreMap::add(CoreArea area) {
    if (area.length == 0 || area.origin > m_storage_bytes ||
        area.length > m_storage_bytes - area.origin) {
        throw ConfigError("core area " + area.name + " (" + std::to_string(area.length) +
                          " bytes at " + std::to_string(area.origin) + ") does not fit in " +
                          std::to_string(m_storage_bytes) + "-byte storage");
    }
    for (const auto& other : m_areas) {
        if (area.origin < other.origin + other.length && other.origin < area.origin + area.length) {
            throw ConfigError("core area " + area.name + " overlaps " + other.name);
        }
    }
    area.high_water = area.used;
    m_areas.push_back(std::move(area));
    return static_cast<AreaId>(m_areas.size() - 1);
}

void CoreMap::set_used(AreaId id, std::uint32_t used) {
    CoreArea& area = m_areas.at(static_cast<std::size_t>(id));
    area.used = std::min(used, area.length);
    area.high_water = std::max(area.high_water, area.used);
}

std::vector<CoreArea> CoreMap::by_address() const {
    std::vector<CoreArea> sorted = m_areas;
    std::sort(sorted.begin(), sorted.end(),
              [](const CoreArea& a, const CoreArea& b) { return a.origin < b.origin; });
    return sorted;
}

std::optional<CoreArea> CoreMap::find(const std::string& name) const {
    for (const auto& area : m_areas) {
        if (area.name == name) {
            return area;
        }
    }
    return std::nullopt;
}

std::string CoreMap::text() const {
    std::string out = "  origin   end      length  used    kind       area\n";
    char line[160];
    for (const auto& a : by_address()) {
        std::snprintf(line, sizeof line, "  %06X   %06X   %6u  %6u  %-9s  %s\n",
                      static_cast<unsigned>(a.origin),
                      static_cast<unsigned>(a.origin + a.length - 1),
                      static_cast<unsigned>(a.length), static_cast<unsigned>(a.used),
                      core_area_kind_name(a.kind), a.name.c_str());
        out += line;
    }
    std::snprintf(line, sizeof line, "  storage %u bytes\n",
                  static_cast<unsigned>(m_storage_bytes));
    out += line;
    return out;
}

} // namespace emu
