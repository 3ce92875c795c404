# Detection + pose per frame against bare libapriltag and OpenCV ArUco's
# AprilTag 36h11 dictionary, on frames of the fixtures' exact renderer.
cp_add_bench(perception_bench
  SOURCES bench_detection.cpp
  LIBS perception fixtures apriltag::apriltag ${OpenCV_LIBS})

# The tracker against bare libapriltag (decimate 1 and 2) and ArUco on
# rendered 720p / 1080p pushes through a cheap IP camera (fixtures/push_sequence).
cp_add_bench(perception_sequence_bench
  SOURCES bench_sequences.cpp
  LIBS perception sim fixtures apriltag::apriltag ${OpenCV_LIBS})
