# solvers/: thin adapters over Ipopt and NLopt (and shared Ceres options), no robot knowledge.
# Their headers are private to the .cpp files: users of huygens::solvers never compile NLopt or Ipopt headers.
file(GLOB HUYGENS_SOLVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(huygens_solvers_private NLopt::nlopt_cxx)
if(HUYGENS_WITH_IPOPT)
  list(APPEND huygens_solvers_private PkgConfig::IPOPT)  # else solve_nlp says "Ipopt not built" (config.hpp)
endif()
huygens_library(solvers SOURCES ${HUYGENS_SOLVERS_SOURCES} PUBLIC_DEPS huygens::model PRIVATE_DEPS ${huygens_solvers_private})
