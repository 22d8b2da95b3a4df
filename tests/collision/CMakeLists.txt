veer_add_test(collision_test
  SOURCES
    distance_monitor_test.cpp
    safe_distance_test.cpp
    octree_checker_test.cpp
    path_checker_test.cpp
  DEPS veer::collision veer_test_scenes)

# Its own program: it links the allocation counter, which replaces the global operator new.
veer_add_test(collision_allocation_test
  SOURCES allocation_test.cpp
  DEPS veer::collision veer_allocation_counter)
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  path_checker_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
