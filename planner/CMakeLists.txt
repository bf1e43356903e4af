file(GLOB HUYGENS_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# OMPL (route_planner.cpp) is PRIVATE: its headers stay in planner/src. Ipopt stays behind huygens::solvers.
huygens_library(planner SOURCES ${HUYGENS_PLANNER_SOURCES} PUBLIC_DEPS huygens::model huygens::solvers PRIVATE_DEPS huygens_ompl)
