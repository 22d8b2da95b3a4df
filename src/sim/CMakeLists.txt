find_package(nlohmann_json REQUIRED)

# The default demo scenario is compiled in, so that `veer simulate` finds it from any build or install.
set(default_scenario ${PROJECT_SOURCE_DIR}/data/scenarios/crossing.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_scenario})
file(READ ${default_scenario} VEER_DEFAULT_SCENARIO)
configure_file(default_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp @ONLY)

veer_add_layer(sim
  SOURCES
    depth_camera_sim.cpp
    empty_cell.cpp
    motion.cpp
    ray_cast.cpp
    scene.cpp
    scenario.cpp
    prepare_scenario.cpp
    ground_truth.cpp
    follow_path_policy.cpp
    avoidance_policy.cpp
    ssm_stop_policy.cpp
    replan_global_policy.cpp
    policy_registry.cpp
    arm_executor.cpp
    joint_plant.cpp
    frame_scheduler.cpp
    ground_truth_recorder.cpp
    path_length_recorder.cpp
    stage_statistics.cpp
    report_header.cpp
    replay_recorder.cpp
    closed_loop.cpp
    report.cpp
    replay.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cpp
  PUBLIC_DEPS veer::avoidance veer::perception veer::geometry veer::robot veer::planning
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
