# cli/: the `huygens` executable. Everything but main.cpp is the static library huygens::cli, so tests call the
# commands directly. By concern: commands/ (one cmd_NAME.cpp per subcommand and the shared flags), run/ (what a
# command does between parsing and writing), report/ (the files it writes: JSON, CSV, Markdown), figures/ (its
# figures, drawn with huygens::plot). The scenario schema is huygens::scenario (scenario/).
file(GLOB HUYGENS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/figures/*.cpp)

huygens_library(cli_core SOURCES ${HUYGENS_CLI_SOURCES}
                PUBLIC_DEPS huygens::model huygens::planner huygens::tracking huygens::scenario
                PRIVATE_DEPS huygens::estimation huygens::rosbag2 huygens::plot CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(huygens_cli_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # "run/track_run.hpp", ...
if(HUYGENS_WITH_DDS)  # the node and launch commands (cmd_node.cpp, cmd_launch.cpp; HUYGENS_HAS_DDS)
  target_link_libraries(huygens_cli_core PRIVATE huygens::nodes)
endif()
add_library(huygens::cli ALIAS huygens_cli_core)
set_target_properties(huygens_cli_core PROPERTIES EXPORT_NAME cli)  # huygens::cli in the installed package

add_executable(huygens src/main.cpp)
target_link_libraries(huygens PRIVATE huygens::cli CLI11::CLI11)
huygens_target_options(huygens)
# build/huygens, where scripts/demo and the README say it is.
set_target_properties(huygens PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(huygens PRIVATE HUYGENS_VERSION="${PROJECT_VERSION}")
huygens_install(huygens)
