cp_add_bench(planning_bench SOURCES bench_planners.cpp LIBS planning)
