// The pieces the decoders of `m44 lib dump` share (cmd_lib_dump.cpp, cmd_lib_tables.cpp):
// docs/layouts.md sections 2-10 read back from the array area of a scratch installation. Kept
// out of cmd_lib.h so that the command's own header names no array-area type.
#pragma once

#include "animsys/core/array_area.h"
#include "frontend/cmd_lib.h"

#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace front::cli::lib {

inline std::string num(long value) {
    return std::to_string(value);
}

// An array loaded for decoding, freed when the decoder is done with it, so that the scratch
// area serves item after item.
class Loaded {
public:
    Loaded(anim::ArrayArea& area, anim::ArrayHandle handle) : m_area(area), m_handle(handle) {}
    ~Loaded() {
        if (m_area.live(m_handle)) {
            m_area.free(m_handle);
        }
    }
    Loaded(const Loaded&) = delete;
    Loaded& operator=(const Loaded&) = delete;

private:
    anim::ArrayArea& m_area;
    anim::ArrayHandle m_handle;
};

// The tables (cmd_lib_tables.cpp): a sequence entry (layouts.md section 5), a scene's activity
// and camera tables (sections 7, 8), a control curve (section 9), a film table (section 10).
void decode_table(anim::ArrayArea& area, const RawItem& item, std::ostream& out);
std::vector<std::string> film_scene_names(anim::ArrayArea& area, const std::string& film,
                                          std::span<const std::uint8_t> bytes);

} // namespace front::cli::lib
