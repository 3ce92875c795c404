# robot_io tests: pure protocol and safety logic, and the REST driver against
# the simulated Robotino server (sim) over real loopback HTTP.
cp_add_test(test_robot_io
  SOURCES test_protocol.cpp test_safety_layer.cpp test_sim_driver.cpp test_stop_guard.cpp
          test_rest_driver.cpp test_rest_faults.cpp test_sim_server.cpp test_robot_config.cpp
          test_odometry_plausibility.cpp test_collision_monitor.cpp test_wall_slide.cpp test_jog_loop.cpp
  LIBS robot_io sim cp_httplib nlohmann_json::nlohmann_json)

# Hostile robots (trickled, endless and huge replies) and the dead-man
# switch's supervisor process, all on loopback servers the tests start.
cp_add_test(test_robot_io_hostile
  SOURCES test_hostile_link.cpp test_dead_man.cpp
  LIBS robot_io sim cp_httplib nlohmann_json::nlohmann_json)
target_compile_definitions(test_robot_io_hostile PRIVATE
  CP_DEADMAN_EXE="$<TARGET_FILE:corridor_push_deadman>")

# The robot subcommands as processes (needs the corridor_push executable).
cp_add_test(test_robot_io_cli
  SOURCES test_robot_cli.cpp
  LIBS robot_io sim cp_httplib nlohmann_json::nlohmann_json)
add_dependencies(test_robot_io_cli corridor_push)

# The physics world behind the server.
cp_add_test(test_robot_io_world
  SOURCES test_world_backend.cpp
  LIBS robot_io sim cp_httplib)
