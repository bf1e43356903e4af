# fuzz/: libFuzzer targets for the readers (docs/reliability.md), built only in the configuration HUYGENS_FUZZ=ON
# with clang++ (scripts/fuzz makes it in build-fuzz/). The libraries are instrumented by huygens_target_options
# (-fsanitize=fuzzer-no-link,address,undefined); the targets add libFuzzer's main (-fsanitize=fuzzer).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "huygens: HUYGENS_FUZZ needs clang++ (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++ ...")
endif()

# huygens_fuzz_target(NAME DEPS ...): fuzz/NAME.cpp as a libFuzzer program build-fuzz/fuzz/NAME.
function(huygens_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  huygens_target_options(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  # --as-needed: a shared library the linked objects do not call (OMPL, Ipopt, NLopt behind huygens::planner and
  # huygens::solvers) is left out of the program, so that what it runs is only what the readers need.
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -Wl,--as-needed)
endfunction()

huygens_fuzz_target(fuzz_scenario huygens::scenario)
huygens_fuzz_target(fuzz_wheel_log_csv huygens::estimation)
huygens_fuzz_target(fuzz_trajectory_csv huygens::model)
huygens_fuzz_target(fuzz_sysid_json huygens::estimation)
if(TARGET huygens::rosbag2)  # branch rosbag2 (rosbag2/): its CDR decoder, metadata.yaml and mcap readers
  huygens_fuzz_target(fuzz_rosbag2 huygens::rosbag2)
endif()

# Seeds that no file in the tree holds: trajectory.csv files planned from examples/ (scripts/fuzz runs it).
add_executable(fuzz_seed_trajectories seed_trajectories.cpp)
target_link_libraries(fuzz_seed_trajectories PRIVATE huygens::scenario huygens::planner)
huygens_target_options(fuzz_seed_trajectories)
target_link_options(fuzz_seed_trajectories PRIVATE -fsanitize=address,undefined)
