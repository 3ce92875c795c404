# calib: camera intrinsics (chessboard / ChArUco), camera pose over the floor
# from anchor tags, an onboard camera's pose on the robot, printable tag images.
add_library(calib
  src/atomic_image.cpp
  src/board.cpp
  src/coverage.cpp
  src/view_collector.cpp
  src/intrinsics.cpp
  src/tag_sheet.cpp
  src/tag_pdf.cpp
  src/png_dpi.cpp
  src/floor_calibration.cpp
  src/on_robot_calibration.cpp
  src/frame_feed.cpp
  src/robot_pose_text.cpp
  src/live_views.cpp)
target_include_directories(calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# cairo draws the tag PDFs (vector, true to scale on A4).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(calib PUBLIC core perception ${OpenCV_LIBS} PRIVATE PkgConfig::CAIRO cp_warnings)
