find_package(PNG REQUIRED)

veer_add_test(io_test
  SOURCES
    lzf_test.cpp
    point_cloud_file_test.cpp
    depth_png_test.cpp
    fields_test.cpp
    shape_file_test.cpp
    path_check_file_test.cpp
    scenario_file_test.cpp
    controller_config_file_test.cpp
    collision_override_file_test.cpp
    prepare_scenario_test.cpp
  DEPS veer::io PNG::PNG)
# Compiled on their own in the unity build (cmake/VeerTargets.cmake): each defines a name that another file of
# its program defines too.
set_source_files_properties(
  collision_override_file_test.cpp controller_config_file_test.cpp depth_png_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
