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

target_link_libraries(robot_io
  PUBLIC core
  PRIVATE cp_httplib nlohmann_json::nlohmann_json cp_warnings)
