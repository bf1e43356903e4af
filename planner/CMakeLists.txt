file(GLOB HUYGENS_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# OMPL (route_planner.cpp) is PRIVATE: its headers stay in planner/src. Ipopt stays behind huygens::solvers.
set(huygens_planner_private)
if(HUYGENS_WITH_OMPL)
  list(APPEND huygens_planner_private huygens_ompl)  # else plan_route says "route planning not built" (config.hpp)
endif()
huygens_library(planner SOURCES ${HUYGENS_PLANNER_SOURCES} PUBLIC_DEPS huygens::model huygens::solvers
                PRIVATE_DEPS ${huygens_planner_private})
