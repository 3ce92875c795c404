# calib: camera intrinsics (chessboard / ChArUco), camera pose over the floor
# from anchor tags, an onboard camera's pose on the robot, printable tag images.
add_library(calib
  src/atomic_image.cpp
  src/board.cpp
  src/coverage.cpp
  src/view_collector.cpp
  src/intrinsics.cpp
  src/tag_sheet.cpp
  src/floor_calibration.cpp
  src/on_robot_calibration.cpp)
target_include_directories(calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(calib PUBLIC core perception ${OpenCV_LIBS} PRIVATE cp_warnings)
