# One tick of the skill (target point + controller) against a naive full search.
cp_add_bench(bench_control SOURCES bench_tick.cpp LIBS control)

# Task-level run of the paper's Table I protocol in control's test Box2D world.
add_executable(control_table control_table.cpp ${PROJECT_SOURCE_DIR}/tests/control/support/box2d_push_world.cpp)
target_include_directories(control_table PRIVATE ${PROJECT_SOURCE_DIR}/tests/control/support)
target_link_libraries(control_table PRIVATE control box2d::box2d cp_warnings)
