# Tests: one GoogleTest binary a layer, each case registered with CTest (m44_test, in the
# top-level CMakeLists.txt); the command line run as a person runs it; the layer and
# requirement-map checks; the benchmarks built (Google Benchmark) and run once as a smoke test.
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
include(GoogleTest)

# The test binaries, one a layer: every *_test.cpp under tests/<layer>/ (the tree mirrors the
# source: tests/emulator/channel tests emulator/channel, ...). The tests that draw pictures
# (OpenImageIO, whose loading costs each test process about half a second) are kept in one
# binary, frontend_tests, with the plotting library's film tests.
set(M44_TEST_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
function(m44_tests_under out)
  set(found "")
  foreach(folder IN LISTS ARGN)
    file(GLOB_RECURSE files CONFIGURE_DEPENDS "${M44_TEST_ROOT}/${folder}/*_test.cpp")
    list(APPEND found ${files})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

m44_tests_under(emulator_sources emulator)
list(FILTER emulator_sources EXCLUDE REGEX "/emulator/plotting/")
m44_test(emulator_tests LABEL emulator SOURCES ${emulator_sources}
  DEPENDS m44_jobs m44_tapes m44_datasets m44_tape_labels m44_graphics m44_hfp m44_cli)

m44_tests_under(device_sources devices)
m44_test(device_tests LABEL devices SOURCES ${device_sources}
  DEPENDS m44_devices m44_disk_2314 m44_tape_2400 m44_display_2250 m44_plotter_835 m44_cli)

m44_tests_under(animsys_sources animsys)
m44_test(animsys_tests LABEL animsys SOURCES ${animsys_sources}
  DEPENDS m44_animsys m44_jobs m44_tapes)

m44_tests_under(frontend_sources frontend/raster frontend/image frontend/lib emulator/plotting)
file(GLOB frontend_top CONFIGURE_DEPENDS "${M44_TEST_ROOT}/frontend/*_test.cpp")
list(FILTER frontend_sources EXCLUDE REGEX "/window_test.cpp$")
m44_test(frontend_tests LABEL frontend SOURCES ${frontend_sources} ${frontend_top}
  DEPENDS m44_cli_lib m44_cli_plot m44_plotting m44_film m44_machine m44_jobs)

# The live window against the headless raster: a program of its own (it opens a GLFW window).
m44_program(window_test SOURCES frontend/window/window_test.cpp DEPENDS m44_window)
add_test(NAME window.matches_headless COMMAND window_test)
set_tests_properties(window.matches_headless PROPERTIES LABELS window)

# Where the tests find the source tree (the shipped deck, the docs, test data).
foreach(binary emulator_tests device_tests animsys_tests frontend_tests)
  target_compile_definitions(${binary} PRIVATE M44_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
foreach(binary device_tests frontend_tests)
  target_compile_definitions(${binary} PRIVATE
    M44_PLOT_TEST_DATA="${M44_TEST_ROOT}/devices/plotter_835/data")
endforeach()

# The layers (tests/layers.txt, docs/architecture.md): every #include within its layer; and the
# check itself catches a breach, naming the file, the line and the include.
add_test(NAME architecture.layers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -DLAYERS=${PROJECT_SOURCE_DIR}/tests/layers.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_check.cmake)
set_tests_properties(architecture.layers PROPERTIES LABELS architecture
  PASS_REGULAR_EXPRESSION "layers_check: [0-9]+ files, [0-9]+ includes, every one within its layer")
add_test(NAME architecture.layers_check_names_a_breach
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/layers
                 -DLAYERS=${CMAKE_CURRENT_SOURCE_DIR}/data/layers/layers.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_check.cmake)
set_tests_properties(architecture.layers_check_names_a_breach PROPERTIES LABELS architecture
  PASS_REGULAR_EXPRESSION "1 include\\(s\\) break.*low/c.cpp:2: #include \"high/b.h\": low may not include high")

# The command line, as a person runs it.
# m44_cli_test(NAME ARGS words... EXIT n [STDOUT text] [STDERR text] [USAGE SUB]): m44 answers
# the command line with exactly that exit code, stdout and stderr (\\n a newline; USAGE appends
# the usage lines of `m44 SUB --help` to the stderr, as a usage error prints them).
function(m44_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "EXIT;STDOUT;STDERR;USAGE" "ARGS")
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44> "-DARGS=${T_ARGS}" -DEXIT=${T_EXIT}
            "-DSTDOUT=${T_STDOUT}" "-DSTDERR=${T_STDERR}" "-DUSAGE=${T_USAGE}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/cli_expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
# README.md's usage block is `m44 --help`; every subcommand and verb answers --help and -h, and
# refuses an unknown option through the one usage path (tests/frontend/cli_help.cmake).
foreach(mode readme help usage)
  add_test(NAME cli.help_${mode}
    COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44> -DMODE=${mode}
            -DREADME=${PROJECT_SOURCE_DIR}/README.md -DWORK=${CMAKE_CURRENT_BINARY_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/cli_help.cmake)
  set_tests_properties(cli.help_${mode} PROPERTIES LABELS cli)
endforeach()
# The usage errors, each naming what is wrong, and the exit codes of m44 --help.
string(CONCAT unknown_subcommand "m44: unknown subcommand 'frobnicate'\\n"
  "usage: m44 SUBCOMMAND [ARGUMENTS]; m44 --help lists the subcommands\\n")
m44_cli_test(unknown_subcommand ARGS frobnicate EXIT 2 STDERR "${unknown_subcommand}")
# Issue 16: --fine 8 --raster 4096 took 5.5 GB for one frame; refused before the tape is read.
m44_cli_test(plot_image_too_large ARGS plot no_such.aws out --fine 8 --raster 4096 EXIT 2
  STDERR "m44 plot: --fine 8 --raster 4096: the frames would be 32768 pixels across; at most 8192 (--fine N times --raster R)\n"
  USAGE plot)
m44_cli_test(no_verb ARGS pack EXIT 2
  STDERR "m44 pack: give init, ls, put, get or check\\n" USAGE pack)
m44_cli_test(option_without_value ARGS run --out EXIT 2
  STDERR "m44 run: option --out needs a value\\n" USAGE run)
m44_cli_test(bad_option_value ARGS run --every 25 EXIT 2
  STDERR "m44 run: --every 25: give 1 to 24 (every nth frame)\\n" USAGE run)
m44_cli_test(step_needs_window ARGS run --step EXIT 2
  STDERR "m44 run: --step needs --window\\n" USAGE run)
m44_cli_test(extra_argument ARGS config 64K EXIT 2
  STDERR "m44 config: unexpected argument 64K\\n" USAGE config)
m44_cli_test(storage_not_a_size ARGS list --storage 64Q EXIT 2
  STDERR "m44 list: --storage 64Q: give 32K, 64K, 128K or 256K\\n" USAGE list)
m44_cli_test(bad_verb_option_value ARGS pack init x.2314 VOL001 --vtoc-tracks 20 EXIT 2
  STDERR "m44 pack init: --vtoc-tracks 20: give a number 0-19\\n" USAGE pack)
m44_cli_test(missing_argument ARGS tape get t.aws 1 EXIT 2
  STDERR "m44 tape get: needs TAPE, FILENO and HOSTFILE\\n" USAGE tape)
add_test(NAME cli.exit_codes_in_help COMMAND m44 --help)
set_tests_properties(cli.exit_codes_in_help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "exit codes:\n  0  done\n  1  understood but not done:.*\n  2  a usage error:")
add_test(NAME cli.help COMMAND m44 --help)
set_tests_properties(cli.help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "run.*config.*deck")
add_test(NAME cli.main_job COMMAND m44 run --out ${CMAKE_CURRENT_BINARY_DIR}/main_job)
set_tests_properties(cli.main_job PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "RUN ONTO WOMAN.*FRAMES.*2250 faces: 45 images.*835 film: 42 frames")
# The main job live on the 2250 window (CI runs it under xvfb-run).
add_test(NAME cli.main_job_window
         COMMAND m44 run --window --every 7 --no-film --out ${CMAKE_CURRENT_BINARY_DIR}/main_window)
set_tests_properties(cli.main_job_window PROPERTIES LABELS window
  PASS_REGULAR_EXPRESSION "2250 faces: 9 images")
# R-V2, R-V3: the main job's buffer loads played again from its pack by `m44 play`; a name not
# stored and a pack without the directory refused (tests/frontend/play_flow.cmake).
add_test(NAME cli.play_stored_loads
         COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/play_stored_loads
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/play_flow.cmake)
set_tests_properties(cli.play_stored_loads PROPERTIES LABELS cli)
# Issue 12: the core-budget study, `m44 study overlays --no-film`, over its whole default range:
# the rows, the first working size, the loads at the smallest and largest areas, the core for
# arrays, one row against `m44 run`, and its Markdown and SVG (tests/frontend/overlay_study.cmake).
find_program(XMLLINT_PROGRAM xmllint)
add_test(NAME cli.overlay_study
         COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/overlay_study
                 "-DXMLLINT=${XMLLINT_PROGRAM}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/overlay_study.cmake)
set_tests_properties(cli.overlay_study PROPERTIES LABELS cli TIMEOUT 180)
# With the FILM pass, in 8192-byte steps: the job runs at every area, the same loads and times,
# only the arrays' core falling (tests/frontend/overlay_study_film.cmake).
add_test(NAME cli.overlay_study_film
         COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/overlay_study_film
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/overlay_study_film.cmake)
set_tests_properties(cli.overlay_study_film PROPERTIES LABELS cli TIMEOUT 120)
m44_cli_test(study_step_not_a_multiple_of_8 ARGS study overlays --step 1004 EXIT 2
  STDERR "m44 study overlays: --step 1004: give the step in bytes, a multiple of 8 from 8 to 65536\\n"
  USAGE study)
m44_cli_test(play_needs_a_name ARGS play x.2314 EXIT 2
  STDERR "m44 play: needs PACK and NAME\\n" USAGE play)
add_test(NAME cli.list_job COMMAND m44 list)
set_tests_properties(cli.list_job PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "cards read +23.*whole job")
add_test(NAME cli.config_validates COMMAND m44 config)
set_tests_properties(cli.config_validates PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "validate: the wiring is good")
# `m44 lib` (tests/frontend/cmd_lib_test.cpp runs it on packs; these check the binary's wiring).
add_test(NAME cli.lib_in_help COMMAND m44 --help)
set_tests_properties(cli.lib_in_help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "m44 lib format PACK\nm44 lib ls PACK \\[LIBRARY\\]\n")
add_test(NAME cli.lib_missing_pack COMMAND m44 lib ls ${CMAKE_CURRENT_BINARY_DIR}/no_such.2314)
set_tests_properties(cli.lib_missing_pack PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "m44 lib ls: 2314 pack '.*no_such.2314': no such file")
# R-I6, R-F3: format, load (with the core map), list and dump a pack through the binary.
add_test(NAME cli.lib_load_flow
         COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44>
                 -DDECK=${PROJECT_SOURCE_DIR}/tapes/decks/manwoman.deck
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/lib_load_flow -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/frontend/lib_load_flow.cmake)
set_tests_properties(cli.lib_load_flow PROPERTIES LABELS cli)
# R-K1-R-K4, R-D1-R-D3: a scene through its camera, through the binary.
add_test(NAME cli.scene_flow
         COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44>
                 -DDECK=${PROJECT_SOURCE_DIR}/tapes/decks/manwoman.deck
                 -DSCENE_DECK=${CMAKE_CURRENT_SOURCE_DIR}/frontend/scene_street.deck
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/scene_flow -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/frontend/scene_flow.cmake)
set_tests_properties(cli.scene_flow PROPERTIES LABELS cli)
m44_cli_test(lib_usage_error ARGS lib ls EXIT 2 STDERR "m44 lib ls: needs PACK\\n" USAGE lib)
# A size the Model 44 cannot have is the installation's configuration error (exit 1); a SIZE
# that is no size at all is a usage error (exit 2).
string(CONCAT no_such_storage "m44 list: installation:\\n"
  "storage: 102400 bytes; a Model 44 has 32768, 65536, 131072 or 262144\\n")
m44_cli_test(bad_storage_size ARGS list --storage 100K EXIT 1 STDERR "${no_such_storage}")
# R-O3: an overlay area the animation system's tree cannot fit is refused when the installation
# is configured, naming the longest path.
string(CONCAT tree_too_long "m44 config: installation:\n"
  "overlay structure ANIM: the path SEQ > PLAY needs 23040 bytes; the overlay area has 16384\n")
m44_cli_test(overlay_area_too_small ARGS config --overlay 16K EXIT 1 STDERR "${tree_too_long}")
add_test(NAME cli.deck_check_long_card
  COMMAND m44 deck check ${CMAKE_CURRENT_SOURCE_DIR}/data/long_card.deck)
set_tests_properties(cli.deck_check_long_card PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "long_card.deck.*card 3")
add_test(NAME tapes.demo_card_images
  COMMAND ${CMAKE_COMMAND} -DFILE=${PROJECT_BINARY_DIR}/tapes/demo.cards -DBYTES=1840
          -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/check_size.cmake)
set_tests_properties(tapes.demo_card_images PROPERTIES LABELS cli)
# docs/requirements.md: every test and path a row names exists (the map cannot go stale).
add_test(NAME docs.requirements_map
  COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/requirements.md
          -DROOT=${PROJECT_SOURCE_DIR} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_requirements.cmake)
set_tests_properties(docs.requirements_map PROPERTIES LABELS docs)
# The checker itself: a map naming a test and a path that do not exist is refused, by row.
add_test(NAME docs.requirements_map_refuses_a_missing_test
  COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_CURRENT_SOURCE_DIR}/data/requirements_stale.md
          -DROOT=${PROJECT_SOURCE_DIR} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_requirements.cmake)
set_tests_properties(docs.requirements_map_refuses_a_missing_test PROPERTIES LABELS docs
  PASS_REGULAR_EXPRESSION "R-Z1: `NoSuchSuite.RZ1NoSuchCase` is no test CTest knows.*R-Z2: the path animsys/no_such_folder/no_such_file does not exist.*R-Z3: `Hfp.ShortOneIs41100000` is not defined in tests/emulator/text/ebcdic_test.cpp.*R-Z4: state")

# The benchmarks (docs/performance.md records their figures), in one binary: every *_bench.cpp.
file(GLOB_RECURSE bench_sources CONFIGURE_DEPENDS "${M44_TEST_ROOT}/*_bench.cpp")
m44_bench(m44_bench SOURCES ${bench_sources}
  DEPENDS m44_jobs m44_tapes m44_animsys m44_dasd m44_film m44_raster m44_disk_2314 m44_tape_2400
          m44_display_2250)
target_compile_definitions(m44_bench PRIVATE M44_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME cli.run_killed_keeps_results
  COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/killed_run
          -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/run_killed_keeps_results.cmake)
set_tests_properties(cli.run_killed_keeps_results PROPERTIES LABELS cli)

add_test(NAME cli.display_buffer_too_big
  COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/display_big
          -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/display_buffer_too_big.cmake)
set_tests_properties(cli.display_buffer_too_big PROPERTIES LABELS cli)

function(m44_keeps_output_test name expect)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DM44=$<TARGET_FILE:m44> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
            -DNAME=${name} "-DARGS=${ARGN}" "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/frontend/keeps_output.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
set(long_card ${CMAKE_CURRENT_SOURCE_DIR}/data/long_card.deck)
m44_keeps_output_test(deck_punch_bad_deck_keeps_output "card 3" deck punch ${long_card} @OUT@)
m44_keeps_output_test(list_bad_deck_keeps_listing "card 3" list --deck ${long_card} --listing @OUT@)
m44_keeps_output_test(deck_punch_directory_keeps_output "not a regular file"
  deck punch ${CMAKE_CURRENT_SOURCE_DIR}/data @OUT@)

m44_cli_test(repeated_option_is_refused ARGS list --storage 64K --storage 32K EXIT 2
  STDERR "m44 list: option --storage is given twice\\n" USAGE list)
add_test(NAME cli.listing_file COMMAND m44 list --listing ${CMAKE_CURRENT_BINARY_DIR}/demo.listing)
set_tests_properties(cli.listing_file PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "1403 printer output written to")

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

# Under the sanitizers (the preset "sanitize"): the window tests open Mesa's GL driver, which
# leaves a few allocations for the process's end in a module it has unloaded by then, so
# LeakSanitizer can name neither them nor a suppression for them. Leak checking is off for these
# three only; AddressSanitizer's other checks and UBSan stay on. The ordinary build ignores it.
set_tests_properties(window.matches_headless cli.main_job_window cli.display_window PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
