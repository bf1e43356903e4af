# solvers/: thin adapters over Ipopt and NLopt (and shared Ceres options), no robot knowledge.
# Their headers are private to the .cpp files: users of huygens::solvers never compile NLopt or Ipopt headers.
file(GLOB HUYGENS_SOLVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(solvers SOURCES ${HUYGENS_SOLVERS_SOURCES} PUBLIC_DEPS huygens::model PRIVATE_DEPS NLopt::nlopt_cxx PkgConfig::IPOPT)
