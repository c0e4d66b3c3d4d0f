# Tests of the face rasteriser, the image files and the live window (docs/display-rendering.md).
# raster_tests links only m44_raster; image_tests adds OpenImageIO; window_test needs an X
# display (returns 77, counted as skipped, without one; CI runs it under xvfb-run -a).
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_executable(raster_tests raster_test.cpp keyboard_test.cpp core_map_draw_test.cpp)
target_link_libraries(raster_tests PRIVATE m44_raster GTest::gtest_main)
gtest_discover_tests(raster_tests PROPERTIES LABELS raster DISCOVERY_TIMEOUT 120)

add_executable(image_tests image_test.cpp)
target_link_libraries(image_tests PRIVATE m44_image GTest::gtest_main)
gtest_discover_tests(image_tests PROPERTIES LABELS raster DISCOVERY_TIMEOUT 120)

add_executable(window_test window_test.cpp)
target_link_libraries(window_test PRIVATE m44_window)
add_test(NAME window.matches_headless COMMAND window_test)
set_tests_properties(window.matches_headless PROPERTIES SKIP_RETURN_CODE 77 LABELS window)

# Host milliseconds to rasterise one face; run by hand, not a test.
find_package(benchmark CONFIG REQUIRED)
add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE m44_raster benchmark::benchmark_main)
