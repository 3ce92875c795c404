cp_add_test(core_tests
  SOURCES test_angles.cpp test_path.cpp test_corridor.cpp test_config.cpp test_camera_info.cpp test_tag_mount.cpp
          test_atomic_file.cpp test_declared_params.cpp
  LIBS core)
