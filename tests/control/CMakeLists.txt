cp_add_test(control_tests
  SOURCES test_params.cpp test_param_docs.cpp test_target_point.cpp test_motion_law.cpp test_adaptation.cpp
          test_controller.cpp test_closed_loop.cpp test_authors_law.cpp test_skill_watchdog.cpp
          test_object_response.cpp test_response_frame.cpp test_corridor_room.cpp
          test_narrow_room.cpp test_object_room.cpp test_corridor_ends.cpp
  LIBS control checkworld)
