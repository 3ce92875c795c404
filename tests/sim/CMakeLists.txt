cp_add_test(sim_tests
  SOURCES test_object_set.cpp test_obstacles.cpp test_world_physics.cpp test_world_robot.cpp test_sensing.cpp
          test_overhead_renderer.cpp test_sim_config.cpp test_vision_sensing.cpp test_frame_ring.cpp
          test_random_objects.cpp test_world_copy.cpp test_world_movers.cpp test_mover_rendering.cpp test_world_objects.cpp test_object_rendering.cpp
  LIBS sim)
# The onboard camera (renderer and sim-server's /cam0), checked with the
# perception's own detector and PnP: a test binary of its own, as it links perception.
cp_add_test(sim_onboard_tests
  SOURCES test_onboard_renderer.cpp test_onboard_camera_server.cpp
  LIBS sim perception cp_httplib)
# sim-server's serving loop (sim::serveRoom) over loopback HTTP, in-process.
cp_add_test(sim_server_tests
  SOURCES test_room_server.cpp
  LIBS sim cp_httplib nlohmann_json::nlohmann_json)
