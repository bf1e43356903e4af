file(GLOB HUYGENS_TRACKING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(tracking SOURCES ${HUYGENS_TRACKING_SOURCES} PUBLIC_DEPS huygens::model huygens::estimation huygens::solvers)
