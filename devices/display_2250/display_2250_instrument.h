// An instrument clipped to the 2250 Display Unit Model 1: it reads what no System/360 program
// could (how many regeneration passes the unit has made, whether a pass is under way, the last
// pass's strokes and figures, the unit's timing constants). The project measures the thesis's
// questions (regeneration time, refresh rate, flicker) with it; docs/display-2250.md ("The
// graphics library") says which figures come from it and which from the program's own view.
#pragma once

#include "devices/display_2250/display_2250_types.h"

#include <cstdint>

namespace dev {

struct Display2250Config;

class Display2250Instrument {
public:
    virtual ~Display2250Instrument() = default;
    virtual const Display2250Config& config() const = 0;
    virtual std::uint64_t regenerations() const = 0;
    virtual bool regenerating() const = 0;
    virtual const Regeneration& last_regeneration() const = 0;
};

} // namespace dev
