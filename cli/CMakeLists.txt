# cli/: the `huygens` executable. Everything but main.cpp (scenario parser, atomic output writer, one
# cmd_*.cpp per subcommand) is the static library huygens::cli, so tests call the commands directly.
file(GLOB HUYGENS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM HUYGENS_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)

huygens_library(cli_core SOURCES ${HUYGENS_CLI_SOURCES}
                PUBLIC_DEPS huygens::model huygens::planner huygens::tracking
                PRIVATE_DEPS huygens::estimation yaml-cpp CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::PLPLOT)
add_library(huygens::cli ALIAS huygens_cli_core)

add_executable(huygens src/main.cpp)
target_link_libraries(huygens PRIVATE huygens::cli CLI11::CLI11)
huygens_target_options(huygens)
# build/huygens, where scripts/demo and the README say it is.
set_target_properties(huygens PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(huygens PRIVATE HUYGENS_VERSION="${PROJECT_VERSION}")
