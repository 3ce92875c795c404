# Writing the figures of a push (trajectory, signals, activation: PNG + SVG
# each) for a 3500-tick trace on the demo's room map.
cp_add_bench(bench_plots SOURCES bench_push_figures.cpp LIBS plots planning)
target_include_directories(bench_plots PRIVATE ${PROJECT_SOURCE_DIR}/tests/plots)
