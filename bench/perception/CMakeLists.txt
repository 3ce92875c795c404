# Detection + pose per frame against bare libapriltag and OpenCV ArUco's
# AprilTag 36h11 dictionary, on frames from the perception tests' renderer.
cp_add_bench(perception_bench
  SOURCES bench_detection.cpp ${PROJECT_SOURCE_DIR}/tests/perception/synthetic_scene.cpp
  LIBS perception apriltag::apriltag ${OpenCV_LIBS})
target_include_directories(perception_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)
