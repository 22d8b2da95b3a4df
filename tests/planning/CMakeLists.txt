veer_add_test(planning_test
  SOURCES
    joint_path_test.cpp
    time_parameterization_test.cpp
    local_planner_test.cpp
    local_goal_test.cpp
    replan_test.cpp
  DEPS veer::planning)
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  time_parameterization_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
