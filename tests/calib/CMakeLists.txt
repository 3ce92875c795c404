cp_add_test(calib_tests
  SOURCES synthetic_camera.cpp board_scenes.cpp floor_scene.cpp
          test_intrinsics.cpp test_tag_sheet.cpp test_floor.cpp
  LIBS calib perception)
