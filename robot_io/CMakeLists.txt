# robot_io: robot drivers behind one interface (Robotino REST, in-process
# callbacks), the safety layer between controller and driver, and the stop
# guard that zeros every driver on exit and on SIGINT/SIGTERM.
# Depends on core, cpp-httplib and nlohmann-json only (DESIGN.md).
add_library(robot_io
  src/connection_state.cpp
  src/robotino_url.cpp
  src/robotino_protocol.cpp
  src/robotino_client.cpp
  src/robotino_rest.cpp
  src/sim_driver.cpp
  src/safety_layer.cpp
  src/stop_guard.cpp
  src/robot_config.cpp)
target_include_directories(robot_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# Debian's cpp-httplib is not header-only: httplib.h declares, the shared
# library libcpp-httplib.so implements, built with OpenSSL, zlib and Brotli
# support. Every file including httplib.h must see the same CPPHTTPLIB_*
# macros (they change class layouts); ours set them before the include (see
# src/robotino_client.cpp), and the library is linked here.
find_library(CP_HTTPLIB_LIBRARY NAMES cpp-httplib REQUIRED)
target_link_libraries(robot_io
  PUBLIC core
  PRIVATE cp_httplib ${CP_HTTPLIB_LIBRARY} nlohmann_json::nlohmann_json cp_warnings)
