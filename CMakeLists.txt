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
include(cmake/m44.cmake)

add_subdirectory(emulator)
add_subdirectory(devices)
add_subdirectory(animsys)
add_subdirectory(tapes)
add_subdirectory(frontend)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
