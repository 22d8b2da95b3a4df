veer_add_layer(avoidance
  SOURCES
    controller_config.cpp
    joint_bounds.cpp
    static_obstacles.cpp
    obstacle_checker.cpp
    obstacle_motion.cpp
    controller.cpp
    global_path.cpp
  PUBLIC_DEPS veer::collision veer::planning veer::perception veer::robot veer::geometry)
