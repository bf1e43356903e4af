# Google Benchmark programs: one executable per bench/*.cpp (bench_<name>), linked with every huygens library
# (huygens::planner among them).
set(HUYGENS_BENCH_LIBS)
foreach(lib model solvers planner tracking estimation rosbag2 scenario plot cli nodes)
  if(TARGET huygens::${lib})
    list(APPEND HUYGENS_BENCH_LIBS huygens::${lib})
  endif()
endforeach()

file(GLOB HUYGENS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${HUYGENS_BENCH_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "^bench_" "" stem ${stem})  # bench/bench_profile.cpp -> bench_profile, not bench_bench_profile
  if((stem STREQUAL "dds" OR stem STREQUAL "fleet_dds") AND NOT TARGET huygens::nodes)
    continue()  # huygens::nodes (HUYGENS_WITH_DDS) is not built
  endif()
  if((stem STREQUAL "route" AND NOT HUYGENS_WITH_OMPL)
     OR (stem STREQUAL "refine" AND NOT (HUYGENS_WITH_IPOPT AND HUYGENS_WITH_OMPL)))
    continue()  # needs an optional component that is not built (bench_refine: both; docs/architecture.md)
  endif()
  add_executable(bench_${stem} ${source})
  target_link_libraries(bench_${stem} PRIVATE ${HUYGENS_BENCH_LIBS} benchmark::benchmark)
  # The seeded random paths and grid references of the tests (tests/support/*.hpp, header-only).
  target_include_directories(bench_${stem} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(bench_${stem} PRIVATE HUYGENS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  huygens_target_options(bench_${stem})
endforeach()
if(TARGET bench_rosbag2)
  target_link_libraries(bench_rosbag2 PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)  # tests/rosbag2's MCAP builder
endif()
if(TARGET bench_fleet_dds)  # starts `huygens launch fleet` (the members are `huygens` processes)
  target_compile_definitions(bench_fleet_dds PRIVATE HUYGENS_EXE="$<TARGET_FILE:huygens>")
  add_dependencies(bench_fleet_dds huygens)
endif()
