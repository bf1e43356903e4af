# A project outside huygens' build that uses the installed package: builds examples/cpp/ against
# find_package(huygens), naming no third-party library itself. Run by scripts/consumer-test (from scripts/test):
#   cmake -S tests/consumer -B BUILD -DCMAKE_PREFIX_PATH=PREFIX && cmake --build BUILD
cmake_minimum_required(VERSION 3.20)
project(huygens_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(huygens 0.1 CONFIG REQUIRED)
message(STATUS "huygens_consumer: huygens ${huygens_VERSION} from ${huygens_DIR}")

set(examples ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/cpp)
add_executable(plan_and_check ${examples}/plan_and_check.cpp)
target_link_libraries(plan_and_check PRIVATE huygens::planner)
add_executable(track_in_a_loop ${examples}/track_in_a_loop.cpp)
target_link_libraries(track_in_a_loop PRIVATE huygens::planner huygens::tracking)
add_executable(identify_from_log ${examples}/identify_from_log.cpp)
target_link_libraries(identify_from_log PRIVATE huygens::estimation)
get_filename_component(log ${CMAKE_CURRENT_SOURCE_DIR}/../../data/sync_wheels_multisine.csv ABSOLUTE)
target_compile_definitions(identify_from_log PRIVATE HUYGENS_EXAMPLE_LOG="${log}")
foreach(program plan_and_check track_in_a_loop identify_from_log)
  target_compile_options(${program} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endforeach()
