find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)

veer_add_layer(io
  SOURCES
    lzf.cpp
    point_cloud_file.cpp
    depth_png.cpp
    scenario_file.cpp
  PUBLIC_DEPS veer::perception veer::sim
  PRIVATE_DEPS PNG::PNG yaml-cpp)
