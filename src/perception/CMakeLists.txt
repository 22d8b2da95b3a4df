find_package(Qhull REQUIRED)
find_package(octomap REQUIRED)

veer_add_layer(perception
  SOURCES
    camera_model.cpp
    cluster_deletion.cpp
    concave_split.cpp
    convex_hull.cpp
    depth_projection.cpp
    inner_voxel_deletion.cpp
    known_pixel_table.cpp
    lattice_hull.cpp
    obstacle_clusters.cpp
    obstacle_pipeline.cpp
    obstacle_set.cpp
    pipeline_params.cpp
    shape_filter.cpp
    static_background.cpp
    voxel_clustering.cpp
    voxel_extent.cpp
    voxel_hull.cpp
    voxel_obstacles.cpp
    voxel_octree.cpp
    voxeliser.cpp
    workspace_view.cpp
  PUBLIC_DEPS veer::geometry
  PRIVATE_DEPS Qhull::qhull_r octomap)
