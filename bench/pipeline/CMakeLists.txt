# Latency of the push loop per stage (detect, estimate, skill, send), measured
# on the pipeline's own session and tick: the code the robot runs.
cp_add_bench(loop_latency_bench
  SOURCES bench_loop_latency.cpp
  LIBS pipeline)
