cp_add_bench(sim_bench SOURCES bench_sim.cpp LIBS sim planning)
