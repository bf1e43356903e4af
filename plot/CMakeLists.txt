# plot/: a small figure facade over PLplot (C++ binding, cairo drivers). PLplot is PRIVATE: nothing of it shows
# outside plot/src.
# HUYGENS_WITH_PLOTS=OFF: src/plot.cpp alone, without PLplot; render then says "figures not built" (config.hpp).
if(HUYGENS_WITH_PLOTS)
  file(GLOB HUYGENS_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  huygens_library(plot SOURCES ${HUYGENS_PLOT_SOURCES} PUBLIC_DEPS huygens::model PRIVATE_DEPS PkgConfig::PLPLOT)
else()
  huygens_library(plot SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/plot.cpp PUBLIC_DEPS huygens::model)
endif()
