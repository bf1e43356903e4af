# GoogleTest suite: one binary per folder (tests/model, tests/planner, tests/cli), each test registered
# with CTest by gtest_discover_tests. Tests run from the build directory; HUYGENS_SOURCE_DIR names the
# source tree (examples/, data/) and, in test_cli, HUYGENS_EXE the `huygens` executable.
include(GoogleTest)

# Property-check helpers shared by every test binary (tests/support/*.cpp, included as "support/...").
file(GLOB HUYGENS_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
if(HUYGENS_TEST_SUPPORT_SOURCES)
  add_library(huygens_test_support STATIC ${HUYGENS_TEST_SUPPORT_SOURCES})
  target_include_directories(huygens_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(huygens_test_support PUBLIC huygens::model GTest::gtest)
  huygens_target_options(huygens_test_support)
else()
  add_library(huygens_test_support INTERFACE)
  target_include_directories(huygens_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# huygens_test(NAME SOURCES ... DEPS ...): a GoogleTest binary linked with gtest_main and the support library.
function(huygens_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} huygens_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HUYGENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # for examples/, data/
  huygens_target_options(${name})
  # LABELS: the binary's name, so that `ctest -L test_cli` selects one binary (scripts/test --inputs)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

# Optional components (docs/architecture.md): the test files that need one that is not built are not compiled
# (tests/cli/test_optional_components.cpp checks what the CLI says instead).
set(HUYGENS_TESTS_NEED_OMPL planner/test_route_planner.cpp planner/test_path_length_bound.cpp
    planner/test_plan_trajectory.cpp planner/test_min_time_refine_maps.cpp cli/test_plan_route.cpp
    cli/test_shipped_maps.cpp cli/test_plan_refine.cpp)
set(HUYGENS_TESTS_NEED_IPOPT solvers/test_ipopt.cpp planner/test_min_time_refine.cpp
    planner/test_min_time_refine_maps.cpp planner/test_min_time_refine_random.cpp planner/test_plan_trajectory.cpp
    cli/test_plan_refine.cpp)
# ... and those that check a command's figure files among its outputs (with their other files):
set(HUYGENS_TESTS_NEED_PLOTS cli/test_plan.cpp cli/test_plan_route.cpp cli/test_track.cpp cli/test_track_sync.cpp
    cli/test_tune.cpp cli/test_fleet_cli.cpp cli/test_identify.cpp cli/test_identify_sysid.cpp)
set(HUYGENS_TESTS_NOT_BUILT)
foreach(component OMPL IPOPT PLOTS)
  if(NOT HUYGENS_WITH_${component})
    list(TRANSFORM HUYGENS_TESTS_NEED_${component} PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
    list(APPEND HUYGENS_TESTS_NOT_BUILT ${HUYGENS_TESTS_NEED_${component}})
  endif()
endforeach()

# One binary per folder; a folder without sources yet gives no binary.
function(huygens_test_folder name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(sources AND HUYGENS_TESTS_NOT_BUILT)
    list(REMOVE_ITEM sources ${HUYGENS_TESTS_NOT_BUILT})
  endif()
  if(sources)
    huygens_test(${name} SOURCES ${sources} DEPS ${ARGN})
  endif()
endfunction()

huygens_test_folder(test_model model huygens::model)
huygens_test_folder(test_planner planner huygens::planner)
huygens_test_folder(test_solvers solvers huygens::solvers)
huygens_test_folder(test_estimation estimation huygens::estimation)
huygens_test_folder(test_tracking tracking huygens::tracking huygens::planner)
huygens_test_folder(test_rosbag2 rosbag2 huygens::rosbag2 huygens::scenario PkgConfig::SQLITE3 PkgConfig::ZSTD PkgConfig::LZ4 yaml-cpp)
huygens_test_folder(test_cli cli huygens::cli)
if(TARGET test_cli)
  target_compile_definitions(test_cli PRIVATE HUYGENS_EXE="$<TARGET_FILE:huygens>")
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)  # test_plan reads summary.json
  add_dependencies(test_cli huygens)
  target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/cli)  # "run/process_group.hpp"
endif()
add_subdirectory(nodes)  # huygens::nodes (DDS), when built

# The layering rules (tracking/ includes no planner header, model/ nothing above it, no public header a heavy
# third-party one): a CMake script over the source tree.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DHUYGENS_SOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                               ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake)
