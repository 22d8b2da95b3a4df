find_package(octomap REQUIRED)

add_subdirectory(support)  # veer_perception_test_support

veer_add_test(perception_test
  SOURCES
    camera_model_test.cpp
    cluster_deletion_test.cpp
    concave_split_test.cpp
    convex_hull_test.cpp
    depth_image_view_test.cpp
    depth_projection_test.cpp
    inner_voxel_deletion_test.cpp
    known_pixel_table_test.cpp
    lattice_hull_test.cpp
    obstacle_clusters_test.cpp
    obstacle_pipeline_test.cpp
    partly_hidden_velocity_test.cpp
    shape_filter_test.cpp
    static_background_test.cpp
    voxel_clustering_test.cpp
    voxel_hull_test.cpp
    voxel_obstacles_test.cpp
    voxel_octree_test.cpp
    voxeliser_test.cpp
    workspace_view_test.cpp
  # veer::io reads the real clouds, veer::avoidance tracks obstacles across frames (tests may use any layer).
  DEPS veer::perception veer::io veer::avoidance veer_perception_test_support octomap)
# The exact lattice hull is internal (src/perception/lattice_hull.hpp); tested directly.
target_include_directories(perception_test PRIVATE ${PROJECT_SOURCE_DIR}/src/perception)

veer_add_test(perception_alloc_test
  SOURCES obstacle_pipeline_alloc_test.cpp
  DEPS veer::perception veer_perception_test_support veer_allocation_counter)
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  depth_image_view_test.cpp depth_projection_test.cpp known_pixel_table_test.cpp lattice_hull_test.cpp
  obstacle_pipeline_test.cpp shape_filter_test.cpp voxel_octree_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
