# scenario/: the scenario schema (docs/scenario.md) as a library: scenario files, robot files and gains files.
# yaml-cpp is PRIVATE: its headers stay in scenario/src, so users of huygens::scenario never compile them.
file(GLOB HUYGENS_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(scenario SOURCES ${HUYGENS_SCENARIO_SOURCES}
                PUBLIC_DEPS huygens::model huygens::planner huygens::tracking
                PRIVATE_DEPS yaml-cpp)
