# One tick of the skill (target point + controller) against a naive full search.
cp_add_bench(bench_control SOURCES bench_tick.cpp LIBS control)

# Task-level run of the paper's Table I protocol in control's Box2D check world.
add_executable(control_table control_table.cpp)
target_link_libraries(control_table PRIVATE checkworld cp_warnings)
