cp_add_test(perception_tests
  SOURCES synthetic_scene.cpp test_detector.cpp test_floor.cpp test_pose_accuracy.cpp test_filters.cpp test_onboard.cpp test_frame_source.cpp
  LIBS perception apriltag::apriltag cp_httplib)
