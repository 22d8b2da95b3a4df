veer_add_benchmark(avoidance_bench SOURCES avoidance_bench.cpp DEPS veer::avoidance veer::sim veer::io)
