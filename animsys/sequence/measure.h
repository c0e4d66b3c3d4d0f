// R-Q5: "measure an angle table from an existing sequence" (thesis chapter 2 and chapter 3
// section C; R-A1, fig 3.11): for each frame, each UPIC node's skeleton angle (upic_ops.h
// skeleton_angle) relative to its direction in the base SPIC as stored, one key-frame column per
// frame measured; the principal node's pivot gives the XAXIS and YAXIS rows (the change since
// the previous column). The table then serves any similarly structured figure (R-Q6). The
// differences are REAL*4 arithmetic on the emulated unit, stored as it leaves them: truncated
// (ERRATA 1; only card and typed input is rounded).
#pragma once

#include "animsys/core/angle_table.h"
#include "animsys/core/spic_array.h"
#include "animsys/library/libraries.h"

#include <string_view>
#include <vector>

namespace anim {

// A new angle table `table_name` in core: a row for each UPIC node of `base` (whose UPICs are in
// core), a column for each of `frames` (1-based frames of the sequence; empty = every frame),
// then XAXIS and YAXIS. A node's value is its own turn: its measured angle less its father's
// when the father's row is locked. Hinge states are taken from `states` by row name (null: all
// locked). emu::InputError naming the sequence and the frame when a frame lacks a node of base.
AngleTable measure_angle_table(ArrayArea& area, Libraries& libraries, std::string_view sequence,
                               const SpicArray& base, std::string_view table_name,
                               const std::vector<int>& frames = {},
                               const AngleTable* states = nullptr);

} // namespace anim
