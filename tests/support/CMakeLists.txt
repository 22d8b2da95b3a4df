# The test-support library, in three targets by what they need:
# - veer_test_scenes: scenes, voxel obstacle sets and dense ground truth, without GoogleTest, so that
#   benchmarks link it too (bench/CMakeLists.txt adds this directory when the tests are not built).
#   The FCL conversion (fcl_convex.hpp) is header-only: only its users include and link FCL.
# - veer_test_support: shared test data paths (GoogleTest).
# - veer_allocation_counter: the counting operator new / delete and the ExpectNoAllocation guard; an
#   object library, linked only into allocation test programs (it replaces the program's allocator).
add_library(veer_test_scenes STATIC forearm_scene.cpp voxel_boxes.cpp dense_truth.cpp)
target_include_directories(veer_test_scenes PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(veer_test_scenes PUBLIC veer::geometry veer::perception veer::robot)
veer_target_defaults(veer_test_scenes)

if(VEER_BUILD_TESTS)
  add_library(veer_test_support STATIC test_data.cpp)
  target_include_directories(veer_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(veer_test_support PRIVATE VEER_SHARED_DATA_DIR="${VEER_SHARED_DATA_DIR}"
                                                       VEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(veer_test_support PUBLIC GTest::gtest)
  veer_target_defaults(veer_test_support)

  add_library(veer_allocation_counter OBJECT allocation_counter.cpp)
  target_include_directories(veer_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(veer_allocation_counter PUBLIC GTest::gtest)
  veer_target_defaults(veer_allocation_counter)
endif()
