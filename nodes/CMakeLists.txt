# nodes/: huygens over DDS, wire-compatible with ROS 2 (docs/ros2.md). The IDL of the ROS 2 messages (idl/), compiled
# by Cyclone's idlc at build time into C types (library huygens_nodes_idl, C, no huygens warnings: generated code),
# and a C++ layer over Cyclone's C API (library huygens::nodes). Cyclone is PRIVATE: its headers and the generated C
# types stay in nodes/src, so users of huygens::nodes never compile them.
# Optional: HUYGENS_WITH_DDS (the top CMakeLists.txt) is ON when Cyclone DDS and idlc are found.
if(NOT HUYGENS_WITH_DDS)
  message(STATUS "huygens: huygens::nodes not built (Cyclone DDS: apt-get install cyclonedds-dev cyclonedds-tools)")
  return()
endif()
huygens_require(CycloneDDS_FOUND "Cyclone DDS" cyclonedds-dev)
huygens_require(HUYGENS_IDLC "Cyclone DDS idlc" cyclonedds-tools)
message(STATUS "huygens: Cyclone DDS ${CycloneDDS_VERSION} (huygens::nodes)")
enable_language(C)

# One .idl per message, under idl/PKG/msg/NAME.idl; the generated headers keep that layout (PKG/msg/NAME.h).
file(GLOB_RECURSE HUYGENS_NODES_IDL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/*.idl)
idlc_generate(TARGET huygens_nodes_idl_gen FILES ${HUYGENS_NODES_IDL} BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/idl
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl DEFAULT_EXTENSIBILITY final)
add_library(huygens_nodes_idl STATIC)
# Static even with BUILD_SHARED_LIBS (then PIC, inside libhuygens_nodes.so); installed because a static
# huygens::nodes links it. The generated sources and headers belong to the build tree only.
target_link_libraries(huygens_nodes_idl PRIVATE $<BUILD_INTERFACE:huygens_nodes_idl_gen> PUBLIC CycloneDDS::ddsc)
target_include_directories(huygens_nodes_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
set_target_properties(huygens_nodes_idl PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME nodes_idl)
huygens_install(huygens_nodes_idl)

# The shipped configuration, embedded in the library (participant.hpp: shipped_cyclone_config).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/cyclonedds.xml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/config/cyclonedds.xml HUYGENS_NODES_CYCLONE_XML)
configure_file(src/shipped_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shipped_config.cpp @ONLY)

file(GLOB HUYGENS_NODES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(nodes SOURCES ${HUYGENS_NODES_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/shipped_config.cpp
                PUBLIC_DEPS huygens::model PRIVATE_DEPS huygens_nodes_idl)
target_include_directories(huygens_nodes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
