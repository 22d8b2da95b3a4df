find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)

veer_add_layer(io
  SOURCES
    lzf.cpp
    point_cloud_file.cpp
    pcd_file.cpp
    ply_file.cpp
    depth_png.cpp
    fields.cpp
    builtin_robot.cpp
    robot_reader.cpp
    shape_reader.cpp
    shape_file.cpp
    controller_config_file.cpp
    collision_override_file.cpp
    scenario_file.cpp
    path_check_file.cpp
  PUBLIC_DEPS veer::perception veer::sim
  PRIVATE_DEPS PNG::PNG yaml-cpp)
