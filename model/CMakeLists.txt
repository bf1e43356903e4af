file(GLOB HUYGENS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(model SOURCES ${HUYGENS_MODEL_SOURCES} PUBLIC_DEPS Eigen3::Eigen)
# huygens/config.hpp (generated): the version and the optional components of this build (HUYGENS_HAS_OMPL,
# HUYGENS_HAS_IPOPT, HUYGENS_HAS_PLOTS, HUYGENS_HAS_DDS from the HUYGENS_WITH_* options), visible to every target through model.
foreach(component OMPL IPOPT PLOTS DDS)
  set(HUYGENS_HAS_${component} ${HUYGENS_WITH_${component}})
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/config.hpp.in ${PROJECT_BINARY_DIR}/include/huygens/config.hpp)
target_include_directories(huygens_model PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
install(FILES ${PROJECT_BINARY_DIR}/include/huygens/config.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/huygens)
