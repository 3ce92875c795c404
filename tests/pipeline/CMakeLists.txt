cp_add_test(pipeline_tests
  SOURCES test_scene.cpp test_judge.cpp test_session.cpp test_embedded_scene.cpp
  LIBS pipeline)
