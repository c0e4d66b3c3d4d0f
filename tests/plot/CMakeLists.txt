# Tests of the CalComp 835 microfilm plotter, its plotting library and its film output
# (docs/plotter-835.md): records, lens masks and clipping, timing, bad input on line and off
# line, the same film on line and off line, golden frames within a tolerance, `m44 plot`.
# The benchmark is built but not registered as a test.
get_filename_component(_m44_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_executable(plot_tests plot_device_test.cpp plot_library_test.cpp)
target_include_directories(plot_tests PRIVATE ${_m44_root})
target_compile_definitions(plot_tests PRIVATE M44_PLOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(plot_tests PRIVATE m44_plotting m44_film m44_machine m44_cli_plot
  GTest::gtest_main)
gtest_discover_tests(plot_tests PROPERTIES LABELS plot DISCOVERY_TIMEOUT 120)

find_package(benchmark CONFIG REQUIRED)
add_executable(plot_bench plot_bench.cpp)
target_link_libraries(plot_bench PRIVATE m44_film benchmark::benchmark_main)
