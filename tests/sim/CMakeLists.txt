veer_add_test(sim_test
  SOURCES
    depth_camera_sim_test.cpp
    motion_test.cpp
    ray_cast_test.cpp
    scene_test.cpp
  DEPS veer::sim)

# Links the allocation counter, which replaces the global operator new: a program of its own, so no other test
# is affected.
veer_add_test(sim_no_allocation_test
  SOURCES no_allocation_test.cpp
  DEPS veer::sim veer_allocation_counter)

# Scenario files, ground truth, the learned empty cell, the closed loop and its stages, and the scenario suite.
veer_add_test(sim_closed_loop_test
  SOURCES ground_truth_test.cpp closed_loop_test.cpp scenario_suite_test.cpp
          avoidance_policy_test.cpp empty_cell_test.cpp arm_executor_test.cpp frame_scheduler_test.cpp
          ground_truth_recorder_test.cpp stage_statistics_test.cpp report_header_test.cpp replay_recorder_test.cpp
          joint_plant_test.cpp reproducible_run_test.cpp
          report_productivity_test.cpp baseline_policies_test.cpp escalation_test.cpp
  DEPS veer::io veer::sim)
# The closed loop's stages are private to the layer (src/sim), tested through their headers.
target_include_directories(sim_closed_loop_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)

# The scenario suite run in closed loop at the cameras' full resolution, one case per scenario (about 3 s each in
# the optimised build): label `suite`, which the sanitizer pass leaves out (CMakePresets.json, README).
# Not built in the sanitizer build, whose test pass leaves it out.
if(NOT VEER_SANITIZE)
  veer_add_test(sim_suite_test
    SOURCES suite_outcome_test.cpp
    DEPS veer::io veer::sim
    LABELS suite)
endif()
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  baseline_policies_test.cpp report_productivity_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
