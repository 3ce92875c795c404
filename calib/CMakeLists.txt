# calib: camera intrinsics (chessboard / ChArUco), camera pose over the floor
# from anchor tags, printable tag images.
add_library(calib
  src/board.cpp
  src/coverage.cpp
  src/view_collector.cpp
  src/intrinsics.cpp)
target_include_directories(calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(calib PUBLIC core ${OpenCV_LIBS} PRIVATE apriltag::apriltag cp_warnings)
