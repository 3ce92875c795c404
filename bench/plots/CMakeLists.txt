# Writing the figures of a push (trajectory, signals, activation: PNG + SVG
# each) for a 3500-tick trace (fixtures/synthetic_trace) on the demo's room map.
cp_add_bench(bench_plots SOURCES bench_push_figures.cpp LIBS plots planning fixtures)
