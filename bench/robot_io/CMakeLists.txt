# Command round trip of the Robotino REST path on loopback, against the
# simulated server of sim.
cp_add_bench(bench_robot_io
  SOURCES bench_rest_roundtrip.cpp
  LIBS robot_io sim cp_httplib)

# The safety nets: dead-man switch trip latency, commands next to camera viewers.
cp_add_bench(bench_robot_io_reliability
  SOURCES bench_reliability.cpp
  LIBS robot_io sim cp_httplib)
target_compile_definitions(bench_robot_io_reliability PRIVATE
  CP_DEADMAN_EXE="$<TARGET_FILE:corridor_push_deadman>")
