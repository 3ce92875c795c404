cp_add_test(eval_tests
  SOURCES test_protocol.cpp test_report.cpp test_closed_loop.cpp test_figures.cpp test_world_config.cpp test_vision_rig.cpp test_overhead_occlusion.cpp test_streaming.cpp
          test_random_object_sweep.cpp test_merge.cpp test_oracle.cpp test_oracle_search.cpp test_object_figures.cpp test_movers.cpp test_vision_movers.cpp test_sweep_scene.cpp
          test_rail_push.cpp test_corridor_ends.cpp
          ../plots/svg_text.cpp
  LIBS eval)
