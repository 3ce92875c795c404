# The synthetic camera and its scenes, shared by the two programs below:
# compiled once (14 CPU-s at -O3, measured) instead of once for each.
add_library(calib_test_scenes STATIC synthetic_camera.cpp board_scenes.cpp floor_scene.cpp on_robot_scene.cpp)
target_link_libraries(calib_test_scenes PUBLIC calib perception PRIVATE cp_warnings)
target_compile_definitions(calib_test_scenes PRIVATE CP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

cp_add_test(calib_tests
  SOURCES test_intrinsics.cpp test_tag_sheet.cpp test_tag_pdf.cpp test_floor.cpp test_on_robot.cpp test_live_views.cpp
  LIBS calib_test_scenes calib perception)

# The commands end to end through the corridor_push binary (exit codes, files
# written or not): a separate executable so the library tests never wait for
# the whole application to build.
cp_add_test(calib_cli_tests
  SOURCES test_cli.cpp
  LIBS calib_test_scenes calib perception)
add_dependencies(calib_cli_tests corridor_push)

# The command on the simulator's onboard view (sim::OnboardRenderer in the
# embedded room; live from sim's Robotino server): its own executable, as it
# links sim and planning.
cp_add_test(calib_onboard_sim_tests
  SOURCES test_on_robot_sim.cpp
  LIBS calib perception sim planning)
add_dependencies(calib_onboard_sim_tests corridor_push)
