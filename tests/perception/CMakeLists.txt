set(PERCEPTION_TEST_SOURCES
  synthetic_scene.cpp test_detector.cpp test_floor.cpp test_pose_accuracy.cpp test_filters.cpp
  test_onboard.cpp test_frame_source.cpp test_config.cpp)
set(PERCEPTION_TEST_LIBS perception apriltag::apriltag cp_httplib)
# The chain on the simulator's own renderer, when the sim module is in the build.
if(TARGET sim)
  list(APPEND PERCEPTION_TEST_SOURCES test_on_sim_renderer.cpp)
  list(APPEND PERCEPTION_TEST_LIBS sim)
endif()
cp_add_test(perception_tests SOURCES ${PERCEPTION_TEST_SOURCES} LIBS ${PERCEPTION_TEST_LIBS})
