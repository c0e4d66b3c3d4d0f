# The 2400 tape tests: the AWSTAPE image, IBM standard labels, every tape CCW through a real
# channel, the `m44 tape` command, and the Hercules tools (tapemap, hetmap, hetget, hetinit,
# hetupd) as independent readers and writers. The Hercules tools must be on PATH (CI installs
# the Debian package hercules); a missing tool fails its test.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_executable(tape_tests
  aws_tape_test.cpp
  tape_labels_test.cpp
  tape_2400_test.cpp
  cmd_tape_test.cpp
  hercules_interop_test.cpp)
# m44_cli brings `m44 tape`, so its C++ runs under test with arguments.
target_link_libraries(tape_tests PRIVATE m44_tape_labels m44_cli GTest::gtest_main)
gtest_discover_tests(tape_tests PROPERTIES LABELS tape DISCOVERY_TIMEOUT 120)

# Dataset bytes per host second through channel programs; built, not registered as a test.
find_package(benchmark CONFIG REQUIRED)
add_executable(tape_bench tape_2400_bench.cpp)
target_link_libraries(tape_bench PRIVATE m44_tape_2400 benchmark::benchmark_main)
