veer_add_layer(avoidance
  SOURCES
    controller_config.cpp
    joint_bounds.cpp
    static_obstacles.cpp
    obstacle_checker.cpp
    obstacle_motion.cpp
    decision.cpp
    controller.cpp
    separation.cpp
    path_ahead.cpp
    rejoin.cpp
    evasion.cpp
    motion_forecast.cpp
    global_path.cpp
    global_replan.cpp
    escalation.cpp
  PUBLIC_DEPS veer::collision veer::planning veer::perception veer::robot veer::geometry)
