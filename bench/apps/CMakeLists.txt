# Latency of one control tick of the live loop, per stage, at 1280x720:
# frame arrival -> detect -> estimate -> skill -> send (issue 7).
cp_add_bench(loop_latency_bench
  SOURCES bench_loop_latency.cpp
  LIBS perception control robot_io sim planning)
