# tests/nodes: huygens::nodes (docs/ros2.md). One GoogleTest binary (test_nodes) and the two programs that the
# two-process tests start: nodes_test_peer (huygens::nodes) and nodes_test_wrong_writer (raw Cyclone, writers of wrong
# types from idl/wrong_types.idl, compiled without type information as ROS 2 Humble's writers carry none).
if(NOT TARGET huygens::nodes)
  return()
endif()
find_package(CycloneDDS REQUIRED CONFIG)  # its imported targets are local to the directory that finds them
enable_language(C)                        # the generated wrong types are C (as nodes/ does)

# The ROS 2 .msg files of ../shared/ros2/msg (the conformance test skips when none is found).
set(huygens_ros2_msg_default "")
foreach(candidate ${PROJECT_SOURCE_DIR}/../shared/ros2/msg ${PROJECT_SOURCE_DIR}/../../shared/ros2/msg)
  if(NOT huygens_ros2_msg_default AND IS_DIRECTORY ${candidate})
    get_filename_component(huygens_ros2_msg_default ${candidate} ABSOLUTE)
  endif()
endforeach()
set(HUYGENS_ROS2_MSG_DIR "${huygens_ros2_msg_default}" CACHE PATH
    "ROS 2 .msg definitions for tests/nodes/test_idl_conformance (default: ../shared/ros2/msg, or ../../shared from a worktree)")

idlc_generate(TARGET huygens_test_wrong_types_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/wrong_types.idl
              DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)
add_executable(nodes_test_wrong_writer peer/wrong_writer_main.cpp)
target_link_libraries(nodes_test_wrong_writer PRIVATE huygens_test_wrong_types_gen CycloneDDS::ddsc)
target_compile_definitions(nodes_test_wrong_writer PRIVATE
                           HUYGENS_NODES_CONFIG="${PROJECT_SOURCE_DIR}/nodes/config/cyclonedds.xml")

add_executable(nodes_test_peer peer/peer_main.cpp)
target_link_libraries(nodes_test_peer PRIVATE huygens::nodes)
target_include_directories(nodes_test_peer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
huygens_target_options(nodes_test_peer)

file(GLOB huygens_nodes_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
huygens_test(test_nodes SOURCES ${huygens_nodes_test_sources} DEPS huygens::nodes)
target_compile_definitions(test_nodes PRIVATE
                           HUYGENS_NODES_PEER="$<TARGET_FILE:nodes_test_peer>"
                           HUYGENS_NODES_WRONG_WRITER="$<TARGET_FILE:nodes_test_wrong_writer>"
                           HUYGENS_ROS2_MSG_DIR="${HUYGENS_ROS2_MSG_DIR}")
add_dependencies(test_nodes nodes_test_peer nodes_test_wrong_writer)
# test_node_launch runs the `huygens` executable's node and launch commands.
target_compile_definitions(test_nodes PRIVATE HUYGENS_EXE="$<TARGET_FILE:huygens>")
add_dependencies(test_nodes huygens)
# test_wire_format reads the serialised samples with a raw Cyclone reader of the generated types.
target_link_libraries(test_nodes PRIVATE huygens_nodes_idl CycloneDDS::ddsc)

# Fleet members as processes (`huygens node fleet-member`, docs/ros2.md): the `huygens` executable started by pid.
if(TARGET huygens)
  huygens_test(test_node_fleet SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fleet/test_node_fleet.cpp
               DEPS huygens::nodes huygens::scenario huygens::tracking nlohmann_json::nlohmann_json)
  target_compile_definitions(test_node_fleet PRIVATE HUYGENS_EXE="$<TARGET_FILE:huygens>")
  add_dependencies(test_node_fleet huygens)
endif()
