find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read real data from ../shared/data beside the checkout (override with VEER_SHARED_DATA).
set(VEER_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Directory of the shared test data")

add_subdirectory(support)  # veer_test_support, veer_test_scenes, veer_allocation_counter

# The headers almost every test includes (GoogleTest, Eigen, the standard library), parsed once into a
# precompiled header that every test program reuses: parsing them was most of each test's compile time.
# Only external headers: veer's own change too often to be worth it.
add_library(veer_test_pch STATIC support/precompiled.cpp)
target_link_libraries(veer_test_pch PUBLIC GTest::gtest GTest::gmock Eigen3::Eigen)
veer_target_defaults(veer_test_pch)
target_compile_options(veer_test_pch PRIVATE $<$<CONFIG:Release>:-O1>)
target_precompile_headers(veer_test_pch PRIVATE
  <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Geometry>
  <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional> <limits> <memory> <numbers>
  <optional> <random> <set> <span> <string> <vector>)

# veer_add_test(NAME SOURCES file... DEPS target... [LABELS label...]): one GoogleTest program, its cases in CTest.
function(veer_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  veer_add_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} veer_test_support GTest::gtest_main GTest::gmock)
  # The test code itself at -O1 in the optimised build (it compiles in half the time of -O3); the library
  # under test keeps its own flags.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_precompile_headers(${name} REUSE_FROM veer_test_pch)
  veer_unity_build(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "VEER_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS "${ARG_LABELS}")
endfunction()

# veer_add_cli_test(NAME ARGS a... [EXIT code] [OUTPUT regex]): runs the veer tool and checks
# its exit code and that its output (stdout + stderr) matches the regex.
function(veer_add_cli_test name)
  cmake_parse_arguments(ARG "" "EXIT;OUTPUT" "ARGS" ${ARGN})
  if(NOT DEFINED ARG_EXIT)
    set(ARG_EXIT 0)
  endif()
  string(REPLACE ";" "|" args "${ARG_ARGS}")
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DVEER=$<TARGET_FILE:veer> "-DARGS=${args}" -DEXIT=${ARG_EXIT}
                   "-DOUTPUT=${ARG_OUTPUT}" -P ${PROJECT_SOURCE_DIR}/tests/cli/run_cli.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# The support pieces themselves: the allocation counter in a program of its own (it replaces the
# allocator), the scenes and the FCL conversion in another.
find_package(fcl REQUIRED)
veer_add_test(allocation_counter_test SOURCES support/allocation_counter_test.cpp DEPS veer_allocation_counter)
veer_add_test(test_support_test
  SOURCES support/voxel_boxes_test.cpp support/fcl_convex_test.cpp
  DEPS veer_test_scenes fcl)

foreach(layer IN LISTS VEER_LAYERS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()
if(VEER_BUILD_APPS)
  add_subdirectory(cli)
  add_subdirectory(viewer)  # HTML replay page (tests/viewer)
endif()

# Formatting is checked once per run by scripts/test (scripts/check-format), not in every test pass.

# Fails on a long paragraph or an unbacked measured figure in the documents (scripts/check-docs).
add_test(NAME docs.check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-docs WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The checks themselves fail on bad input: a fixture with a 125-word paragraph, one with a figure no table backs,
# and scripts/test without the shared data (it must refuse to run rather than let tests skip).
add_test(NAME docs.check_rejects_long_paragraph
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-docs ${CMAKE_CURRENT_SOURCE_DIR}/scripts/long_paragraph.md)
set_tests_properties(docs.check_rejects_long_paragraph PROPERTIES
                     PASS_REGULAR_EXPRESSION "long_paragraph.md:3: paragraph of 125 words")
add_test(NAME docs.check_rejects_unbacked_figure
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-docs ${CMAKE_CURRENT_SOURCE_DIR}/scripts/unbacked_figure.md)
set_tests_properties(docs.check_rejects_unbacked_figure PROPERTIES
                     PASS_REGULAR_EXPRESSION "unbacked_figure.md:9: figure '2.7 x' in prose is in no table\ncheck-docs: 1 problems")
add_test(NAME scripts.test_refuses_without_shared_data COMMAND ${PROJECT_SOURCE_DIR}/scripts/test)
set_tests_properties(scripts.test_refuses_without_shared_data PROPERTIES
                     ENVIRONMENT "VEER_SHARED_DATA=${CMAKE_CURRENT_BINARY_DIR}/no-such-data"
                     PASS_REGULAR_EXPRESSION "scripts/test: the shared test data is missing: .*no-such-data")
