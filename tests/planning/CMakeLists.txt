cp_add_test(planning_tests
  SOURCES test_map_io.cpp test_clearance_field.cpp test_planner.cpp test_planner_maps.cpp
          test_corridor_builder.cpp test_planner_params.cpp
  LIBS planning)
