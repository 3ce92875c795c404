cp_add_test(calib_tests
  SOURCES synthetic_camera.cpp board_scenes.cpp test_intrinsics.cpp
  LIBS calib)
