# The IBM 2314 tests: the CKD pack image, every channel command through a real channel, the
# emulated timing, and interoperation with the Hercules DASD tools (which must be on PATH; CI
# installs the hercules package). The benchmark disk_bench is built but not registered as a test.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest CONFIG REQUIRED)
endif()
include(GoogleTest)

add_executable(disk_tests
  ckd_image_test.cpp
  disk_2314_ccw_test.cpp
  disk_2314_timing_test.cpp
  hercules_interop_test.cpp
  hercules_ipl_test.cpp)
target_link_libraries(disk_tests PRIVATE m44_disk_2314 m44_text GTest::gtest_main)
gtest_discover_tests(disk_tests PROPERTIES LABELS disk DISCOVERY_TIMEOUT 120)

if(NOT TARGET benchmark::benchmark_main)
  find_package(benchmark CONFIG REQUIRED)
endif()
add_executable(disk_bench disk_2314_bench.cpp)
target_link_libraries(disk_bench PRIVATE m44_disk_2314 benchmark::benchmark_main)
