# The ROS 1 nodes. ROS headers stay in this directory (and in apps/veer/commands/replay_bag.cpp): veer's
# library never sees them. Part of veer's build (VEER_BUILD_ROS), or on its own against an installed veer
# (`cmake -S ros -B build/ros -DCMAKE_PREFIX_PATH=PREFIX`, as scripts/test does): the nodes use only veer's
# public API.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(veer_ros LANGUAGES CXX)
  find_package(veer 0.1 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(VEER_ROS REQUIRED IMPORTED_TARGET roscpp tf2_ros)
  find_library(VEER_ROSBAG_LIBRARY rosbag_storage REQUIRED)
  include(GNUInstallDirs)
  function(veer_target_defaults target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  endfunction()
  function(veer_add_executable name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
    veer_target_defaults(${name})
  endfunction()
  set(VEER_BUILD_TESTS OFF)
endif()
find_library(VEER_ROSLZ4_LIBRARY roslz4)
# rosbag/bag.h includes pluginlib, whose Debian headers live in per-package include directories.
set(veer_rosbag_includes "")
foreach(header IN ITEMS pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
                        rcutils/types.h ament_index_cpp/get_package_prefix.hpp)
  string(REGEX REPLACE "/.*" "" package ${header})
  find_path(VEER_${package}_INCLUDE_DIR ${header} PATH_SUFFIXES ${package} REQUIRED)
  list(APPEND veer_rosbag_includes ${VEER_${package}_INCLUDE_DIR})
endforeach()
add_library(veer_rosbag INTERFACE)
target_include_directories(veer_rosbag SYSTEM INTERFACE ${veer_rosbag_includes})
target_link_libraries(veer_rosbag INTERFACE ${VEER_ROSBAG_LIBRARY} ${VEER_ROSLZ4_LIBRARY} PkgConfig::VEER_ROS)

# ROS 1's generated message headers do not compile as C++20 (std::allocator<void>::rebind is gone), veer's need
# it: the files that include ROS headers are C++17 and see veer only through plain structs (src/plain_messages.hpp).
set(VEER_ROS_CXX17_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/ros_convert.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/veer_node.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/veer_sim_node.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/bag_reader.cpp)
set_source_files_properties(${VEER_ROS_CXX17_SOURCES} PROPERTIES COMPILE_OPTIONS "-std=c++17")

# baxter_core_msgs/JointCommand from its field list (msg/JointCommand.msg) with gencpp, which needs Debian's Python
# (python3-genmsg, python3-gencpp), not another python3 earlier on PATH.
find_program(VEER_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_file(VEER_GENCPP gen_cpp.py PATHS /usr/lib/gencpp REQUIRED)
find_path(VEER_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp REQUIRED)
set(veer_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${veer_generated}/baxter_core_msgs/JointCommand.h
  COMMAND ${VEER_DEBIAN_PYTHON} ${VEER_GENCPP} ${CMAKE_CURRENT_SOURCE_DIR}/msg/JointCommand.msg -p baxter_core_msgs
          -o ${veer_generated}/baxter_core_msgs -e ${VEER_GENCPP_TEMPLATES}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msg/JointCommand.msg
  COMMENT "gencpp: baxter_core_msgs/JointCommand")
add_custom_target(veer_baxter_msgs DEPENDS ${veer_generated}/baxter_core_msgs/JointCommand.h)
add_library(veer_baxter_msgs_headers INTERFACE)
target_include_directories(veer_baxter_msgs_headers SYSTEM INTERFACE ${veer_generated})
add_dependencies(veer_baxter_msgs_headers veer_baxter_msgs)

# The node's logic and the message conversions, shared by veer_node and `veer replay-bag`.
add_library(veer_ros_node_core STATIC src/messages.cpp src/node_setup.cpp src/command_stream.cpp src/avoidance_node.cpp
                                      src/ros_convert.cpp)
target_include_directories(veer_ros_node_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(veer_ros_node_core PUBLIC veer::veer PkgConfig::VEER_ROS)
veer_target_defaults(veer_ros_node_core)

# The bag reader of `veer replay-bag` (apps/veer/commands/replay_bag.cpp).
add_library(veer_ros_bag_reader STATIC src/bag_reader.cpp)
target_link_libraries(veer_ros_bag_reader PUBLIC veer_ros_node_core veer_rosbag)
veer_target_defaults(veer_ros_bag_reader)

veer_add_executable(veer_node SOURCES src/veer_node.cpp DEPS veer_ros_node_core veer_baxter_msgs_headers)
veer_add_executable(veer_sim_node SOURCES src/veer_sim_node.cpp src/sim_cell.cpp
  DEPS veer_ros_node_core veer_rosbag)
install(TARGETS veer_node veer_sim_node RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/veer)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/veer)
install(DIRECTORY launch DESTINATION ${CMAKE_INSTALL_DATADIR}/veer)  # demo.launch, demo.rviz

if(VEER_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/ros ${PROJECT_BINARY_DIR}/tests/ros)
endif()
