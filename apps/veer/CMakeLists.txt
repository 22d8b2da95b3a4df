find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# Every file in commands/ is one subcommand that defines
# veer::cli::register_<file stem>(CLI::App&, veer::cli::Context&).
# The registration list is generated, so adding a command touches no shared file.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
list(SORT command_sources)
if(NOT VEER_BUILD_ROS)
  list(FILTER command_sources EXCLUDE REGEX "/replay_bag\\.cpp$")  # needs the rosbag API
endif()
set(declarations "")
set(calls "")
foreach(source IN LISTS command_sources)
  get_filename_component(stem ${source} NAME_WE)
  string(APPEND declarations "void register_${stem}(CLI::App& app, Context& context);\n")
  string(APPEND calls "  register_${stem}(app, context);\n")
endforeach()
configure_file(command_list.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/command_list.hpp @ONLY)

veer_add_executable(veer
  SOURCES main.cpp shape_obstacles.cpp ${command_sources}
  DEPS veer::veer CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(veer PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
veer_unity_build(veer)  # the subcommands share CLI11 and JSON code: compiled once per batch
add_subdirectory(replay)  # veer_replay_html: self-contained HTML replays, linked into veer
if(VEER_BUILD_ROS)
  target_link_libraries(veer PRIVATE veer_ros_bag_reader)  # veer replay-bag
endif()
install(TARGETS veer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
