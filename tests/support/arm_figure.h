// The two-limb arm the picture tests pose (tests/animsys/picture): UPARM, the principal node,
// its shoulder (pivot) at (1, 1), its elbow hinge (row 3) at (3, 1) and two flesh points; LOARM,
// an end limb drawn about (0, 0), attached at the elbow, which moves it there (R-S2). One copy
// for every test that builds it, and the look-up of a completed picture's part by name.
#pragma once

#include "animsys/core/spic_array.h"
#include "animsys/core/upic_array.h"
#include "animsys/picture/pose.h"
#include "animsys/picture/spic_ops.h"

#include <gtest/gtest.h>
#include <string>

namespace anim::test {

inline SpicArray build_arm(ArrayArea& area) {
    UpicArray up = UpicArray::create(area, "ARM", "UPARM", 2, 2);
    up.set_point(2, {.x = 1.0, .y = 1.0, .intensity = 0});
    up.add_hinge({.x = 3.0, .y = 1.0, .intensity = 0});
    up.add_point({.x = 1.0, .y = 1.25, .intensity = 0});
    up.add_point({.x = 3.0, .y = 1.25, .intensity = 1});
    UpicArray lo = UpicArray::create(area, "ARM", "LOARM", 2, 1);
    lo.add_point({.x = 0.0, .y = 0.125, .intensity = 0});
    lo.add_point({.x = 1.5, .y = -0.125, .intensity = 1});
    SpicArray arm = SpicArray::create(area, "ARM", 4);
    arm.set_principal("UPARM");
    EXPECT_EQ(spic_ops::attach(area, arm, 2, "LOARM", "", 3), 3);
    return arm;
}

// The part of a completed picture named B (a test failure, and the first part, when none is).
inline const PicturePart& part(const FrameResult& f, const std::string& b) {
    for (const PicturePart& p : f.picture.parts) {
        if (p.b == b) {
            return p;
        }
    }
    ADD_FAILURE() << "no part " << b;
    return f.picture.parts.front();
}

} // namespace anim::test
