cp_add_test(sim_tests
  SOURCES test_object_set.cpp test_obstacles.cpp test_world_physics.cpp test_world_robot.cpp test_sensing.cpp
          test_overhead_renderer.cpp test_sim_config.cpp test_vision_sensing.cpp
  LIBS sim)
