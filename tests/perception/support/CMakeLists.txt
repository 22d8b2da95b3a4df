# The synthetic depth frames of the perception tests, without GoogleTest, so that the perception benchmark links
# them too (bench/perception/CMakeLists.txt adds this directory when the tests are not built).
add_library(veer_perception_test_support STATIC synthetic_scene.cpp)
target_include_directories(veer_perception_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/perception)
target_link_libraries(veer_perception_test_support PUBLIC veer::perception)
veer_target_defaults(veer_perception_test_support)
