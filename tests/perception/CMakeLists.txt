cp_add_test(perception_tests
  SOURCES synthetic_scene.cpp test_detector.cpp test_floor.cpp test_pose_accuracy.cpp
  LIBS perception apriltag::apriltag)
