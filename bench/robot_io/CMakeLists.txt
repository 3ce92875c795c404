# Command round trip of the Robotino REST path on loopback, against the
# simulated server of sim.
cp_add_bench(bench_robot_io
  SOURCES bench_rest_roundtrip.cpp
  LIBS robot_io sim cp_httplib)
