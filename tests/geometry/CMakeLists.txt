veer_add_test(geometry_test
  SOURCES
    primitive_support_test.cpp
    convex_polytope_test.cpp
    simplex_test.cpp
    segment_pair_test.cpp
    cylinder_step_test.cpp
    distance_test.cpp
    epa_polytope_test.cpp
    point_containment_test.cpp
    shape_bounds_test.cpp
  DEPS veer::geometry veer::perception)

# Differential tests against FCL (test-only dependency, never linked into veer_geometry), on the
# benchmark's scene.
find_package(fcl REQUIRED)
veer_add_test(geometry_fcl_test
  SOURCES fcl_agreement_test.cpp
  DEPS veer::geometry veer::perception veer_test_scenes fcl)
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  distance_test.cpp point_containment_test.cpp shape_bounds_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
