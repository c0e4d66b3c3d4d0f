// The labelled columns of the activity table and the camera instruction table that the scene's
// messages name (thesis chapter 3 section D, l. 3375-3560 and 3748-4034; docs/layouts.md
// sections 7 and 8): each refusal says which column of which row is wrong.
#pragma once

namespace anim::scene {

struct Column {
    int number;
    const char* name;
};

inline constexpr Column tracked_column{2, "TRACKED ACTIVITY"}; // the camera table's column 2
inline constexpr Column sequence_column{3, "SEQUENCE"};
inline constexpr Column f0_column{4, "F0"};
inline constexpr Column mask_column{6, "MASK"}; // the camera's continuation row
inline constexpr Column tcc_column{7, "TCC"};
inline constexpr Column rcc_column{8, "RCC"};
inline constexpr Column scc_column{9, "SCC"};
inline constexpr Column td_column{10, "TIE-DOWN POINT"};
inline constexpr Column acc_column{12, "ACC"};

} // namespace anim::scene
