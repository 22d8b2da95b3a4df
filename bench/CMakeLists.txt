find_package(benchmark REQUIRED)

# The scenes, voxel obstacle sets, dense ground truth and FCL conversion the tests use (veer_test_scenes).
if(NOT TARGET veer_test_scenes)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_BINARY_DIR}/tests/support)
endif()

# veer_add_benchmark(NAME SOURCES file... DEPS target...): a Google Benchmark program.
# Benchmarks never run as tests; scripts/bench-report runs them and writes docs/performance.md.
function(veer_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  veer_add_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE VEER_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

foreach(layer IN LISTS VEER_LAYERS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()
