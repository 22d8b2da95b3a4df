find_package(octomap REQUIRED)
find_package(Qhull REQUIRED)

# The synthetic frames the tests use (veer_perception_test_support), compiled once for both.
if(NOT TARGET veer_perception_test_support)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/perception/support ${PROJECT_BINARY_DIR}/tests/perception/support)
endif()

veer_add_benchmark(perception_bench
  SOURCES perception_bench.cpp
  DEPS veer::perception veer::io veer_perception_test_support octomap Qhull::qhull_r)

# PCL is a benchmark-only baseline, optional at configure time (-DVEER_WITH_PCL=ON, needs libpcl-dev).
# Debian's PCLConfig.cmake drags in VTK (and through it MPI) even for these components, so the
# few libraries needed are found directly.
if(VEER_WITH_PCL)
  find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.14 pcl-1.13 pcl-1.12 REQUIRED)
  set(pcl_libraries "")
  foreach(component common filters surface search kdtree octree)
    find_library(PCL_${component}_LIBRARY NAMES pcl_${component} REQUIRED)
    list(APPEND pcl_libraries ${PCL_${component}_LIBRARY})
  endforeach()
  target_include_directories(perception_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIR})
  target_link_libraries(perception_bench PRIVATE ${pcl_libraries})
  target_compile_definitions(perception_bench PRIVATE VEER_WITH_PCL=1)
endif()
