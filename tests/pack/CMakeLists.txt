# The OS/360 volume tests on 2314 packs: DSCB bytes, dataset-name rules, the volume operations,
# PDS members, bad inputs, the strict checker on damaged packs, kill tests, `m44 pack`, and
# the Hercules tools (dasdinit, dasdload, dasdls, dasdseq, dasdcat, dasdpdsu) as independent
# readers and writers. The Hercules tools must be on PATH (CI installs the Debian package
# hercules); a missing tool fails its test.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_executable(pack_tests
  dscb_test.cpp
  volume_test.cpp
  checker_test.cpp
  kill_test.cpp
  cmd_pack_test.cpp
  hercules_pack_test.cpp)
target_link_libraries(pack_tests PRIVATE m44_dasd m44_cli GTest::gtest_main)
gtest_discover_tests(pack_tests PROPERTIES LABELS pack DISCOVERY_TIMEOUT 120)

# Dataset bytes per host second for put and get; built, not registered as a test.
find_package(benchmark CONFIG REQUIRED)
add_executable(pack_bench pack_bench.cpp)
target_link_libraries(pack_bench PRIVATE m44_dasd benchmark::benchmark_main)
