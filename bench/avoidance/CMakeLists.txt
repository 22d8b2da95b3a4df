find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 ompl_library)

# The re-plan's baseline calls OMPL and FCL directly, in the same binary; the dense ground truth of the
# collision tests checks every path either side produces.
veer_add_benchmark(avoidance_bench SOURCES avoidance_bench.cpp fcl_ompl_replan.cpp
  DEPS veer::avoidance veer::sim veer::io veer_test_scenes fcl ${ompl_library})
target_include_directories(avoidance_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
