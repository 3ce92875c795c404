cp_add_test(perception_tests
  SOURCES test_detector.cpp test_floor.cpp test_pose_accuracy.cpp test_filters.cpp
          test_onboard.cpp test_onboard_faces.cpp test_frame_source.cpp test_frame_check.cpp test_frame_mjpeg_parser.cpp test_config.cpp test_perception_params.cpp test_on_sim_renderer.cpp
          test_tag_tracker.cpp test_real_photo.cpp test_mover_vision.cpp test_room_tags.cpp
  LIBS perception sim fixtures apriltag::apriltag cp_httplib)
