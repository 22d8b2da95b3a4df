# ROS tests (label ros): each starts its own roscore on 127.0.0.1 on a free port (roscore.sh).
veer_add_executable(veer_ros_fault_driver SOURCES fault_driver.cpp DEPS veer_rosbag veer_baxter_msgs_headers)
set_source_files_properties(fault_driver.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")

set(ros_out ${CMAKE_CURRENT_BINARY_DIR}/out)
add_test(NAME ros.closed_loop
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop.sh $<TARGET_FILE_DIR:veer_node>
          $<$<BOOL:${VEER_BUILD_APPS}>:$<TARGET_FILE:veer>> ${ros_out}/closed_loop)
# Alone: its latency check compares wall-clock times, which other tests on the same cores would distort.
set_tests_properties(ros.closed_loop PROPERTIES LABELS ros TIMEOUT 90 FIXTURES_SETUP ros_bag RUN_SERIAL ON)
add_test(NAME ros.faults
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults.sh $<TARGET_FILE_DIR:veer_node> $<TARGET_FILE:veer_ros_fault_driver>
          ${ros_out}/closed_loop/loop.bag ${ros_out}/faults)
set_tests_properties(ros.faults PROPERTIES LABELS ros TIMEOUT 60 FIXTURES_REQUIRED ros_bag RESOURCE_LOCK ros_cpu)
add_test(NAME ros.outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh $<TARGET_FILE_DIR:veer_node>
          $<TARGET_FILE:veer_ros_fault_driver> ${ros_out}/closed_loop/loop.bag ${ros_out}/outputs)
set_tests_properties(ros.outputs PROPERTIES LABELS ros TIMEOUT 60 FIXTURES_REQUIRED ros_bag RESOURCE_LOCK ros_cpu)

# veer replay-bag's command-line contract: unreadable bags are one-line errors naming the file (exit 2).
if(VEER_BUILD_APPS)
  set(bad_bags ${CMAKE_CURRENT_BINARY_DIR}/bad_bags)
  file(MAKE_DIRECTORY ${bad_bags})
  file(WRITE ${bad_bags}/not_a_bag.bag "#ROSBAG V2.0\ntruncated")
  veer_add_cli_test(replay_bag_missing ARGS replay-bag ${bad_bags}/missing.bag EXIT 2
                    OUTPUT "veer: error: .*missing\\.bag")
  veer_add_cli_test(replay_bag_corrupt ARGS replay-bag ${bad_bags}/not_a_bag.bag EXIT 2
                    OUTPUT "veer: error: .*not_a_bag\\.bag")
  veer_add_cli_test(replay_bag_help ARGS replay-bag --help OUTPUT "same decisions|recorded live")
  set_tests_properties(cli.replay_bag_missing cli.replay_bag_corrupt cli.replay_bag_help PROPERTIES LABELS ros)
endif()

# The message readers, without ROS (plain structs).
find_package(GTest REQUIRED)
include(GoogleTest)
veer_add_test(veer_ros_messages_test SOURCES messages_test.cpp DEPS veer_ros_node_core)

# demo.launch's RViz: started with its configuration when there is a display.
add_test(NAME ros.launch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/launch.sh ${PROJECT_SOURCE_DIR}/ros)
set_tests_properties(ros.launch PROPERTIES LABELS ros TIMEOUT 30)
