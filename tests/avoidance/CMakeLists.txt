veer_add_test(avoidance_test
  SOURCES
    controller_config_test.cpp
    static_obstacles_test.cpp
    obstacle_checker_test.cpp
    obstacle_motion_test.cpp
    controller_test.cpp
    global_path_test.cpp
  DEPS veer::avoidance veer::io veer_test_scenes)
