# solvers/: thin adapters over Ipopt and NLopt (and shared Ceres options), no robot knowledge.
# A placeholder until the first adapter lands.
file(GLOB HUYGENS_SOLVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(solvers SOURCES ${HUYGENS_SOLVERS_SOURCES})
