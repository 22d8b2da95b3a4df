find_package(Qhull REQUIRED)
find_package(octomap REQUIRED)

veer_add_layer(perception
  SOURCES
    camera_model.cpp
    convex_hull.cpp
    inner_voxel_deletion.cpp
    lattice_hull.cpp
    voxel_clustering.cpp
    voxel_hull.cpp
    voxel_octree.cpp
    obstacle_set.cpp
    obstacle_pipeline.cpp
    voxel_obstacles.cpp
  PUBLIC_DEPS veer::geometry
  PRIVATE_DEPS Qhull::qhull_r octomap)
