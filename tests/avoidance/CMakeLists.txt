veer_add_test(avoidance_test
  SOURCES
    static_obstacles_test.cpp
    obstacle_checker_test.cpp
    obstacle_motion_test.cpp
    controller_test.cpp
    global_path_test.cpp
  DEPS veer::avoidance veer::io veer_test_scenes)

# Its own program: it links the counting operator new to count the allocations of Controller::step.
veer_add_test(avoidance_allocation_test
  SOURCES controller_allocation_test.cpp
  DEPS veer::avoidance veer_test_scenes veer_allocation_counter)
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  controller_test.cpp obstacle_motion_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
