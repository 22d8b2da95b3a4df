find_package(fcl REQUIRED)

# FCL is linked directly: it is the competitor of the distance monitor, in the same binary.
veer_add_benchmark(collision_bench
  SOURCES collision_bench.cpp
  DEPS veer::collision veer_test_scenes fcl)
