file(GLOB HUYGENS_ESTIMATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Ceres stays private: only src/output_error.cpp includes it (DESIGN.md); libceres.a reaches users' link lines
# through CMake's LINK_ONLY propagation of static libraries.
huygens_library(estimation SOURCES ${HUYGENS_ESTIMATION_SOURCES} PUBLIC_DEPS huygens::model
                 PRIVATE_DEPS Ceres::ceres nlohmann_json::nlohmann_json)  # JSON: src/sysid_log.cpp only
