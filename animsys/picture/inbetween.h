// In-betweening (R-A5): the thesis's two ways of making the frames between key frames, chapter 3
// (l. 2684-2690): "The interpolation is quicker if we do a standard interpolation between
// completed pictures from the table than if we interpolate between columns of table values and
// calculate the intermediate picture from this new intermediate or interpolated angle table."
// The first way interpolates every point of two completed pictures linearly; the second
// interpolates the angle columns and computes each picture again (pose.h). They differ: a point
// interpolated on a straight line cuts the arc a rotating limb sweeps, so the first way shrinks
// a turning limb; max_point_distance measures by how much.
#pragma once

#include "animsys/picture/pose.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace anim {

// T = FLOAT(I) / FLOAT(N + 1), a REAL*4 result (the two FLOATs and a DER, executed): the
// place of in-between i of n.
emu::Real4 inbetween_fraction(emu::Supervisor& supervisor, int i, int n);

// One in-between at t, the point loop both inbetween_points and the sequence interpreter use:
// each part a copy of the part of `from` in the same place (named A = name, FRAME = frame), its
// points in use moved to pa + t (pb - pa), I from `from`, the loop geometry_cost.cpp's
// interpolate_in_place executed. The structure is the caller's to check; a failure
// frees the parts already made.
struct InbetweenPicture {
    CompletedPicture picture;
    int points = 0; // rows moved
};
InbetweenPicture inbetween_at(ArrayArea& area, const CompletedPicture& from,
                              const CompletedPicture& to, emu::Real4 t, std::string_view name,
                              std::uint16_t frame);

// n pictures between `from` and `to` (two completed pictures of the same structure: the same
// parts, B names and row counts), picture i at t = i / (n + 1), every point p = pa + t (pb - pa)
// truncated, I taken from `from`. Named name, FRAME = first_frame + i - 1. Everything is checked
// before the first array is made; a CORE FULL frees those already made.
std::vector<CompletedPicture> inbetween_points(ArrayArea& area, const CompletedPicture& from,
                                               const CompletedPicture& to, int n,
                                               std::string_view name, std::uint16_t first_frame);

// The other way: n pictures between key-frame columns key_from and key_to of the table, each
// computed from the linearly interpolated column (pose.h interpolate, compute_pose).
std::vector<CompletedPicture> inbetween_angles(ArrayArea& area, const SpicArray& spic,
                                               const AngleTable& table, int key_from, int key_to,
                                               int n, std::string_view name,
                                               std::uint16_t first_frame);

// The largest distance between corresponding points (rows in use) of two pictures of the same
// structure, and where it is: SQRT(DX*DX + DY*DY) for each pair, compared (CER).
struct PointDistance {
    double distance = 0.0;
    std::string b; // the part
    int row = 0;   // the UPIC row
};
PointDistance max_point_distance(ArrayArea& area, const CompletedPicture& a,
                                 const CompletedPicture& b);

} // namespace anim
