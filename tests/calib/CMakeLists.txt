cp_add_test(calib_tests
  SOURCES synthetic_camera.cpp board_scenes.cpp floor_scene.cpp on_robot_scene.cpp
          test_intrinsics.cpp test_tag_sheet.cpp test_tag_pdf.cpp test_floor.cpp test_on_robot.cpp test_live_views.cpp
  LIBS calib perception)

# The commands end to end through the corridor_push binary (exit codes, files
# written or not): a separate executable so the library tests never wait for
# the whole application to build.
cp_add_test(calib_cli_tests
  SOURCES synthetic_camera.cpp board_scenes.cpp floor_scene.cpp on_robot_scene.cpp test_cli.cpp
  LIBS calib perception)
add_dependencies(calib_cli_tests corridor_push)

# The command on the simulator's onboard view (sim::OnboardRenderer in the
# embedded room; live from sim's Robotino server): its own executable, as it
# links sim and planning.
cp_add_test(calib_onboard_sim_tests
  SOURCES test_on_robot_sim.cpp
  LIBS calib perception sim planning)
add_dependencies(calib_onboard_sim_tests corridor_push)
