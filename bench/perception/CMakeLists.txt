# Detection + pose per frame against bare libapriltag and OpenCV ArUco's
# AprilTag 36h11 dictionary, on frames from the perception tests' renderer.
cp_add_bench(perception_bench
  SOURCES bench_detection.cpp ${PROJECT_SOURCE_DIR}/tests/perception/synthetic_scene.cpp
  LIBS perception apriltag::apriltag ${OpenCV_LIBS})
target_include_directories(perception_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)

# The tracker against bare libapriltag (decimate 1 and 2) and ArUco on
# rendered 720p / 1080p pushes through a cheap IP camera.
cp_add_bench(perception_sequence_bench
  SOURCES bench_sequences.cpp ${PROJECT_SOURCE_DIR}/tests/perception/push_sequence.cpp
  LIBS perception sim apriltag::apriltag ${OpenCV_LIBS})
target_include_directories(perception_sequence_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)
