# Tests: one GoogleTest binary per folder, each case registered with CTest; benchmarks are built
# (Google Benchmark) and run once as a smoke test, their figures recorded in docs/performance.md.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

function(m44_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

m44_gtest(unit_tests unit
  unit/hfp_test.cpp
  unit/ebcdic_test.cpp
  unit/cost_model_test.cpp
  unit/core_storage_test.cpp
  unit/scheduler_test.cpp
  unit/state_archive_test.cpp
  unit/time_text_test.cpp
  unit/hex_text_test.cpp)
target_link_libraries(unit_tests PRIVATE m44_hfp m44_text m44_cpu m44_channel)

m44_gtest(channel_tests channel
  channel/ccw_chain_test.cpp
  channel/io_instructions_test.cpp)
target_link_libraries(channel_tests PRIVATE m44_channel)

m44_gtest(device_tests devices
  devices/card_reader_2540_test.cpp
  devices/printer_1403_test.cpp
  devices/console_1052_test.cpp)
target_link_libraries(device_tests PRIVATE m44_devices)

m44_gtest(system_tests system
  system/supervisor_test.cpp
  system/overlay_test.cpp
  system/installation_test.cpp
  system/list_job_test.cpp
  system/supervisor_waits_test.cpp)
target_link_libraries(system_tests PRIVATE m44_jobs m44_tapes)

# The command line, as a person runs it.
add_test(NAME cli.help COMMAND m44 --help)
set_tests_properties(cli.help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "run.*config.*deck")
add_test(NAME cli.main_job COMMAND m44 run --out ${CMAKE_CURRENT_BINARY_DIR}/main_job)
set_tests_properties(cli.main_job PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "RUN ONTO WOMAN.*FRAMES.*835 film: [1-9][0-9]* frames")
# The main job live on the 2250 window (CI runs it under xvfb-run).
add_test(NAME cli.main_job_window
         COMMAND m44 run --window --every 7 --no-film --out ${CMAKE_CURRENT_BINARY_DIR}/main_window)
set_tests_properties(cli.main_job_window PROPERTIES LABELS window
  PASS_REGULAR_EXPRESSION "2250 faces: 9 images")
add_test(NAME cli.list_job COMMAND m44 list)
set_tests_properties(cli.list_job PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "cards read +23.*whole job")
add_test(NAME cli.config_validates COMMAND m44 config)
set_tests_properties(cli.config_validates PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "validate: the wiring is good")
# `m44 lib` (tests/animsys/cmd_lib_test.cpp runs it on packs; these check the binary's wiring).
add_test(NAME cli.lib_in_help COMMAND m44 --help)
set_tests_properties(cli.lib_in_help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "lib format PACK \\| lib ls PACK \\[LIBRARY\\]")
add_test(NAME cli.lib_missing_pack COMMAND m44 lib ls ${CMAKE_CURRENT_BINARY_DIR}/no_such.2314)
set_tests_properties(cli.lib_missing_pack PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "m44 lib ls: 2314 pack '.*no_such.2314': no such file")
# R-I6, R-F3: format, load (with the core map), list and dump a pack through the binary.
add_test(NAME cli.lib_load_flow
         COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44>
                 -DDECK=${PROJECT_SOURCE_DIR}/tapes/decks/manwoman.deck
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/lib_load_flow -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/lib_load_flow.cmake)
set_tests_properties(cli.lib_load_flow PROPERTIES LABELS cli)
add_test(NAME cli.lib_usage_error COMMAND m44 lib ls)
set_tests_properties(cli.lib_usage_error PROPERTIES LABELS cli WILL_FAIL TRUE)
add_test(NAME cli.bad_storage_size COMMAND m44 list --storage 100K)
set_tests_properties(cli.bad_storage_size PROPERTIES LABELS cli WILL_FAIL TRUE)
add_test(NAME cli.deck_check_long_card
  COMMAND m44 deck check ${CMAKE_CURRENT_SOURCE_DIR}/data/long_card.deck)
set_tests_properties(cli.deck_check_long_card PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "long_card.deck.*card 3")
add_test(NAME tapes.demo_card_images
  COMMAND ${CMAKE_COMMAND} -DFILE=${PROJECT_BINARY_DIR}/tapes/demo.cards -DBYTES=1840
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake)
set_tests_properties(tapes.demo_card_images PROPERTIES LABELS cli)

find_package(benchmark CONFIG REQUIRED)
add_executable(m44_bench bench/channel_bench.cpp bench/scheduler_bench.cpp
  bench/list_job_bench.cpp bench/pose_bench.cpp)
target_link_libraries(m44_bench PRIVATE m44_jobs m44_tapes m44_animsys benchmark::benchmark_main)
add_test(NAME bench.smoke COMMAND m44_bench --benchmark_min_time=0.01)
set_tests_properties(bench.smoke PROPERTIES LABELS bench)

function(m44_keeps_output_test name expect)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
            -DNAME=${name} "-DARGS=${ARGN}" "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/keeps_output.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
set(long_card ${CMAKE_CURRENT_SOURCE_DIR}/data/long_card.deck)
m44_keeps_output_test(deck_punch_bad_deck_keeps_output "card 3" deck punch ${long_card} @OUT@)
m44_keeps_output_test(list_bad_deck_keeps_listing "card 3" list --deck ${long_card} --listing @OUT@)
m44_keeps_output_test(deck_punch_directory_keeps_output "not a regular file"
  deck punch ${CMAKE_CURRENT_SOURCE_DIR}/data @OUT@)

add_test(NAME cli.repeated_option_is_refused COMMAND m44 list --storage 64K --storage 32K)
set_tests_properties(cli.repeated_option_is_refused PROPERTIES LABELS cli WILL_FAIL TRUE)
add_test(NAME cli.listing_file COMMAND m44 list --listing ${CMAKE_CURRENT_BINARY_DIR}/demo.listing)
set_tests_properties(cli.listing_file PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "1403 printer output written to")

add_subdirectory(raster)
add_subdirectory(disk)
add_subdirectory(tape)
add_subdirectory(pack)
add_subdirectory(datasets)
add_subdirectory(plot)
add_subdirectory(animsys)
add_subdirectory(display)

# The 2250 from the command line: a buffer image through a channel program, its report, its
# face as an image, and the live window (run for a fixed number of frames under Xvfb).
set(square_buf ${CMAKE_CURRENT_SOURCE_DIR}/data/square.buf)
add_test(NAME cli.display_report COMMAND m44 display ${square_buf})
set_tests_properties(cli.display_report PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "regeneration 2.*refresh rate +40.000 Hz.*flicker +no")
add_test(NAME cli.display_png COMMAND m44 display ${square_buf}
  --png ${CMAKE_CURRENT_BINARY_DIR}/square.png)
set_tests_properties(cli.display_png PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "face written to")
add_test(NAME cli.display_window COMMAND m44 display ${square_buf} --window --frames 20
  --overlay ${CMAKE_CURRENT_SOURCE_DIR}/data/fmt1.overlay)
set_tests_properties(cli.display_window PROPERTIES LABELS window)
