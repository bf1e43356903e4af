# plot/: a small figure facade over PLplot (C++ binding, cairo drivers). PLplot is PRIVATE: nothing of it shows
# outside plot/src.
file(GLOB HUYGENS_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(plot SOURCES ${HUYGENS_PLOT_SOURCES} PUBLIC_DEPS huygens::model PRIVATE_DEPS PkgConfig::PLPLOT)
