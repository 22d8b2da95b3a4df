find_package(urdfdom REQUIRED)

# urdfdom is linked directly: the tests compose its joint data as an independent reference.
veer_add_test(robot_test
  SOURCES
    kinematic_chain_test.cpp
    forward_kinematics_test.cpp
    jacobian_test.cpp
    collision_model_test.cpp
    urdf_test.cpp
    baxter_test.cpp
    motion_bound_test.cpp
    assert_test.cpp
  DEPS veer::robot urdfdom::urdfdom_model)

# Its own program: it links the allocation counter, which replaces the global operator new.
veer_add_test(robot_allocation_test
  SOURCES allocation_test.cpp
  DEPS veer::robot veer_allocation_counter)
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  baxter_test.cpp collision_model_test.cpp jacobian_test.cpp motion_bound_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
