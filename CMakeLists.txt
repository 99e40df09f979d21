cmake_minimum_required(VERSION 3.25)
project(o4a VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(O4A_BUILD_TESTS "Build the GoogleTest suite" ON)
option(O4A_BUILD_BENCH "Build the Google Benchmark programs" ON)
# tests/fuzz/run_fuzz.sh and ./run sanitize configure separate build folders with these.
option(O4A_FUZZ "Build only the file readers and their libFuzzer targets (clang), instrumented" OFF)
option(O4A_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(O4aSanitizers)
include(O4aDependencies)
include(O4aWarnings)

# The source tree's root, so the CLI finds maps/ and configs/ when run from build/.
set(O4A_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

if(O4A_FUZZ)
  # The readers live in core, sim and learn's torch-free bundle/options library.
  add_subdirectory(core)
  add_subdirectory(sim)
  add_subdirectory(learn)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(learn)
add_subdirectory(navigator)
add_subdirectory(analysis)
add_subdirectory(viz)
# ros/ before apps/: the CLI's `import rosbag` is built when ros/ found rosbag_storage.
option(O4A_BUILD_ROS "Build the ROS 1 nodes in ros/ when ROS is found" ON)
if(O4A_BUILD_ROS)
  add_subdirectory(ros)
endif()
add_subdirectory(apps)
add_subdirectory(examples)

if(O4A_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(O4A_BUILD_BENCH)
  add_subdirectory(bench)
endif()
