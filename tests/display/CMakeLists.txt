# Tests of the IBM 2250 Display Unit Model 1 (devices/display_2250): orders and golden stroke
# lists, beam timing, commands, status and sense, light pen, keyboards, snapshots, and the
# buffer-load chain on a real channel. The benchmark is built but not registered as a test.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_executable(display_tests
  display_2250_test.cpp
  display_2250_orders_test.cpp
  display_2250_channel_test.cpp)
target_link_libraries(display_tests PRIVATE m44_display_2250 GTest::gtest_main)
gtest_discover_tests(display_tests PROPERTIES LABELS display DISCOVERY_TIMEOUT 120)

find_package(benchmark CONFIG REQUIRED)
add_executable(display_bench display_2250_bench.cpp)
target_link_libraries(display_bench PRIVATE m44_display_2250 benchmark::benchmark_main)
