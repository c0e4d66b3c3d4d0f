# Tests of the animation system's data layer: the array area (docs/layouts.md section 13) and the
# UPIC array (section 2), every byte checked through emulated core; the libraries and indexes on a
# 2314 pack (sections 11 and 12), every byte through the dataset services.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest CONFIG REQUIRED)
endif()
include(GoogleTest)

add_executable(animsys_tests
  array_area_test.cpp
  upic_array_test.cpp
  spic_array_test.cpp
  angle_table_test.cpp
  sequence_table_test.cpp
  activity_table_test.cpp
  control_curve_test.cpp
  film_table_test.cpp
  frame_set_test.cpp
  library_test.cpp
  work_dataset_test.cpp
  deck_test.cpp
  deck_loader_test.cpp
  display_library_test.cpp
  display_picture_test.cpp
  display_film_test.cpp
  buffer_loads_test.cpp
  picture_upic_ops_test.cpp
  picture_spic_ops_test.cpp
  picture_pose_test.cpp
  picture_inbetween_test.cpp
  picture_graft_test.cpp
  motion_job_test.cpp
  sequence_frames_test.cpp
  sequence_convert_test.cpp
  sequence_more_test.cpp
)
target_link_libraries(animsys_tests PRIVATE m44_animsys m44_jobs m44_tapes GTest::gtest_main)
gtest_discover_tests(animsys_tests PROPERTIES LABELS animsys DISCOVERY_TIMEOUT 120)

# `m44 lib` (frontend/cmd_lib*): the librarian's lists and dumps, called as functions.
add_executable(lib_cli_tests cmd_lib_test.cpp core_map_view_test.cpp)
target_link_libraries(lib_cli_tests PRIVATE m44_cli_lib m44_jobs GTest::gtest_main)
gtest_discover_tests(lib_cli_tests PROPERTIES LABELS animsys DISCOVERY_TIMEOUT 120)
