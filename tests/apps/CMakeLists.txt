# End-to-end tests of the corridor_push executable: real processes, real
# HTTP over loopback, real files. REAL_TIME: the suites whose processes run
# at the robot's pace over HTTP (both ctest slots each). TidyConsole.* is not
# among them: its `tidy --ui` drives the simulated robot in lockstep, paced
# at 5x wall time, so a busy neighbour only slows the pace, and what it
# checks (each object heads the queue while pushed, polled every 50 ms)
# stands on the page for seconds either way.
cp_add_test(apps_tests
  SOURCES test_bad_input.cpp test_sim_replay.cpp test_end_to_end.cpp test_console_e2e.cpp test_input_bounds.cpp
    test_crash_stop.cpp test_console_stop.cpp test_supervisor_loss.cpp
    test_odometry_fault.cpp test_replay_odometry.cpp test_full_disk.cpp test_camera_loss.cpp
    test_perception_summary.cpp test_onboard_replay.cpp test_eval_streaming.cpp test_option_bounds.cpp test_slurm.cpp test_eval_merge.cpp
    test_lab_guide.cpp test_cli_messages.cpp test_random_objects.cpp test_scene_keys.cpp test_tidy_cli.cpp test_tidy_console.cpp
    test_tidy_vision_cli.cpp test_tidy_live.cpp
  LIBS core nlohmann_json::nlohmann_json cp_httplib
  REAL_TIME "EndToEnd.*:LabGuide.*:ConsoleStop.*:SupervisorLoss.*:OdometryFault.*:Slurm.*:TidyLive.*")
add_dependencies(apps_tests corridor_push)
target_compile_definitions(apps_tests PRIVATE CP_APP="$<TARGET_FILE:corridor_push>")
