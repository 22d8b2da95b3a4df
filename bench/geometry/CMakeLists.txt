# FCL is a benchmark-only dependency: the competitor runs in the same binary on the same input.
find_package(fcl REQUIRED)
veer_add_benchmark(geometry_bench
  SOURCES distance_bench.cpp
  DEPS veer::geometry veer::perception veer_test_scenes fcl)
