# The IBM System/360 Model 44 installation and the animation system that runs on it.
cmake_minimum_required(VERSION 3.25)
project(m44 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

include(CTest)

# The project's CMake helpers. Every library, program, test binary and benchmark of m44 is made
# through these, so each gets the same settings: the tree's root as a PRIVATE include directory
# (includes are written from the top, "emulator/core/ticks.h"; the layers are checked by the
# architecture.layers test against tests/layers.txt, not by include paths), and the tests the
# same registration with CTest.

# m44_library(<name> [INTERFACE] [SOURCES <file>...] [DEPENDS <target>...]
#             [PRIVATE_DEPENDS <target>...])
# A static library (or, with INTERFACE, headers only). DEPENDS are the libraries its headers
# use (PUBLIC); PRIVATE_DEPENDS those only its sources use.
function(m44_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "INTERFACE" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "m44_library(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(arg_INTERFACE)
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${arg_DEPENDS})
    return()
  endif()
  add_library(${name} STATIC ${arg_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${arg_DEPENDS} PRIVATE ${arg_PRIVATE_DEPENDS})
endfunction()

# m44_program(<name> SOURCES <file>... DEPENDS <target>...)
function(m44_program name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "m44_program(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${arg_DEPENDS})
endfunction()

# m44_test(<name> LABEL <label> SOURCES <file>... DEPENDS <target>...)
# A GoogleTest binary; each of its cases is registered with CTest under the label.
function(m44_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LABEL" "SOURCES;DEPENDS")
  if(arg_UNPARSED_ARGUMENTS OR NOT arg_LABEL)
    message(FATAL_ERROR "m44_test(${name}): give LABEL, SOURCES and DEPENDS only")
  endif()
  m44_program(${name} SOURCES ${arg_SOURCES} DEPENDS ${arg_DEPENDS} GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${arg_LABEL} DISCOVERY_TIMEOUT 120)
endfunction()

# m44_bench(<name> SOURCES <file>... DEPENDS <target>...)
# A Google Benchmark binary (docs/performance.md records its figures); CTest runs it once,
# briefly, as a smoke test under the label bench.
function(m44_bench name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "m44_bench(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  m44_program(${name} SOURCES ${arg_SOURCES} DEPENDS ${arg_DEPENDS} benchmark::benchmark_main)
  add_test(NAME bench.${name} COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(bench.${name} PROPERTIES LABELS bench)
endfunction()


add_subdirectory(emulator)
add_subdirectory(devices)
add_subdirectory(animsys)
add_subdirectory(tapes)
add_subdirectory(frontend)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
