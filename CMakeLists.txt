cmake_minimum_required(VERSION 3.20)
# Release is the default build type of a single-config generator: a cache default set before project() only when
# the user gave none (no FORCE), so -DCMAKE_BUILD_TYPE=... (even empty) wins; multi-config generators choose per build.
get_property(huygens_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT huygens_multi_config AND NOT DEFINED CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (default Release)")
endif()
project(huygens VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(HUYGENS_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HUYGENS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HUYGENS_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(BUILD_SHARED_LIBS "Build huygens' libraries as shared libraries (default: static)" OFF)
# Optional components (docs/architecture.md, "Optional components"): OFF compiles them out, with their tests;
# huygens/config.hpp (generated) says which are built (HUYGENS_HAS_OMPL, HUYGENS_HAS_IPOPT, HUYGENS_HAS_PLOTS,
# HUYGENS_HAS_DDS).
option(HUYGENS_WITH_OMPL "Route search among obstacles (planner/route_planner.hpp) with OMPL" ON)
option(HUYGENS_WITH_IPOPT "Minimum-time refinement (planner/min_time_refine.hpp) with Ipopt" ON)
option(HUYGENS_WITH_PLOTS "Figures (huygens::plot, the CLI's PNG and SVG files) with PLplot" ON)
# huygens::nodes (nodes/) and the CLI's node/launch commands: ON when Cyclone DDS (cyclonedds-dev) and idlc
# (cyclonedds-tools) are found. Decided here, before model/ generates huygens/config.hpp (HUYGENS_HAS_DDS).
find_package(CycloneDDS QUIET CONFIG)
find_program(HUYGENS_IDLC idlc)
if(CycloneDDS_FOUND AND HUYGENS_IDLC)
  set(huygens_dds_default ON)
else()
  set(huygens_dds_default OFF)
endif()
option(HUYGENS_WITH_DDS "Build huygens::nodes (Cyclone DDS, ROS 2 wire-compatible messages)" ${huygens_dds_default})
# The libFuzzer targets of fuzz/ (scripts/fuzz): a configuration of its own, with clang++, that builds only the
# libraries the targets read with, instrumented (-fsanitize=fuzzer-no-link,address,undefined).
option(HUYGENS_FUZZ "Build only the libFuzzer targets of fuzz/ and the libraries they need (clang++)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HuygensDependencies)
include(HuygensTargets)

if(HUYGENS_FUZZ)
  foreach(folder model solvers planner estimation tracking scenario rosbag2)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
      add_subdirectory(${folder})
    endif()
  endforeach()
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(model)
add_subdirectory(solvers)
add_subdirectory(planner)
add_subdirectory(estimation)
add_subdirectory(rosbag2)
add_subdirectory(tracking)
add_subdirectory(scenario)
add_subdirectory(plot)
add_subdirectory(cli)
add_subdirectory(nodes)

include(HuygensPackage)  # cmake --install: libraries, headers, `huygens`, huygensConfig.cmake

if(HUYGENS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HUYGENS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HUYGENS_WITH_PYTHON)
  add_subdirectory(python)  # the Python module `huygens` (docs/python.md); after enable_testing(): its pytest test
endif()
