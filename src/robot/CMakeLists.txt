find_package(urdfdom REQUIRED)

veer_add_layer(robot
  SOURCES
    kinematic_chain.cpp
    forward_kinematics.cpp
    jacobian.cpp
    collision_model.cpp
    shape_extent.cpp
    urdf.cpp
    baxter.cpp
    motion_bound.cpp
    robot_description.cpp
  PUBLIC_DEPS veer::geometry
  PRIVATE_DEPS urdfdom::urdfdom_model)
