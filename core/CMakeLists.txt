add_library(core
  src/angles.cpp
  src/path.cpp
  src/corridor.cpp
  src/config.cpp
  src/camera_info.cpp
  src/atomic_file.cpp
  src/logging.cpp
  src/telemetry.cpp
  src/tag_mount.cpp)
target_include_directories(core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(core PUBLIC Eigen3::Eigen yaml-cpp spdlog::spdlog PRIVATE cp_warnings)
