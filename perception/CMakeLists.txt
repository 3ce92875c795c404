# perception: frames -> tag detections -> poses on the floor -> fused, stamped
# state for the controller (docs/architecture.md). Sources are globbed so that adding a
# file never needs a CMake edit.
file(GLOB PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(perception ${PERCEPTION_SOURCES})
target_include_directories(perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(perception
  PUBLIC core Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE apriltag::apriltag cp_httplib cp_warnings)
