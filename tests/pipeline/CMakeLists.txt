cp_add_test(pipeline_tests
  SOURCES test_scene.cpp test_judge.cpp test_session.cpp test_scene_cameras.cpp test_onboard_push.cpp test_fused_push.cpp test_three_cameras.cpp test_live_fixed_cameras.cpp vision_push_harness.cpp
          test_embedded_scene.cpp test_sim_latency.cpp test_push_outputs.cpp test_scene_ranges.cpp
          test_odometry_watch.cpp test_battery_watch.cpp test_wall_clock_pacer.cpp test_sim_server_room.cpp
          test_vision_yaw.cpp
  LIBS pipeline)

# People in the way: the collision monitor in the tick, the wait, the
# replan around a person, on the simulated world in lockstep; the live state
# source seeing a person through its camera.
cp_add_test(pipeline_mover_tests
  SOURCES test_mover_push.cpp test_camera_movers.cpp
  LIBS pipeline)

# A room to tidy: several objects delivered one after another (lockstep,
# noisy sensing), the receptacle's slots, the Box-Delivery generator.
cp_add_test(pipeline_tidy_tests
  SOURCES test_tidy_session.cpp test_box_delivery.cpp test_room_objects.cpp test_robot_travel.cpp test_tidy_tracks.cpp test_tidy_console.cpp
          test_static_contact.cpp test_room_sighting.cpp test_tidy_vision.cpp test_tidy_keep_off.cpp test_tidy_staging_leg.cpp test_unseen_object.cpp test_tidy_taken_away.cpp
  LIBS pipeline)

# sim-server on a room scene: every object served, its truth (/sim/objects),
# its tags on the overhead frame, the receptacle taking delivered ones away.
cp_add_test(pipeline_served_room_tests
  SOURCES test_served_room.cpp
  LIBS pipeline cp_httplib nlohmann_json::nlohmann_json)
