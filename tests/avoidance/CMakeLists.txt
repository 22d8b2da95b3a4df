veer_add_test(avoidance_test
  SOURCES
    static_obstacles_test.cpp
    obstacle_checker_test.cpp
    obstacle_motion_test.cpp
    controller_test.cpp
    global_path_test.cpp
  DEPS veer::avoidance veer::io)
# Reuses the collision tests' voxel boxes and dense ground truth.
target_include_directories(avoidance_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/collision)
