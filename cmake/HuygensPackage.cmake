# The installed CMake package (cmake --install build --prefix P): P/lib/cmake/huygens/huygensConfig.cmake,
# huygensConfigVersion.cmake (SameMajorVersion) and huygensTargets.cmake, whose targets are huygens::model,
# huygens::planner, ... Consumers: find_package(huygens 0.1 CONFIG REQUIRED), then link huygens::planner
# (tests/consumer/, examples/cpp/). huygens' own targets joined the export set in huygens_library/huygens_install.
include(CMakePackageConfigHelpers)

if(TARGET huygens_ompl)  # OMPL's libraries, a private link dependency of a static huygens::planner
  set_target_properties(huygens_ompl PROPERTIES EXPORT_NAME ompl_link)
  install(TARGETS huygens_ompl EXPORT huygensTargets)
endif()

set(HUYGENS_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/huygens)
install(EXPORT huygensTargets NAMESPACE huygens:: DESTINATION ${HUYGENS_PACKAGE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/huygensConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/huygensConfig.cmake INSTALL_DESTINATION ${HUYGENS_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/huygensConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/huygensConfig.cmake ${PROJECT_BINARY_DIR}/huygensConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/HuygensFindNLoptCxx.cmake DESTINATION ${HUYGENS_PACKAGE_DIR})
