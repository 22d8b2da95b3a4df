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
add_test(NAME ros.baxter_output
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/baxter_output.sh $<TARGET_FILE_DIR:veer_node>
          $<TARGET_FILE:veer_ros_fault_driver> ${ros_out}/closed_loop/loop.bag ${ros_out}/baxter)
set_tests_properties(ros.baxter_output PROPERTIES LABELS ros TIMEOUT 60 FIXTURES_REQUIRED ros_bag RESOURCE_LOCK ros_cpu)
