# robot_io: robot drivers behind one interface (Robotino REST, in-process
# callbacks), the safety layer between controller and driver, the stop
# guard that zeros every driver on exit and on SIGINT/SIGTERM, and the
# dead-man switch whose supervisor process zeros the robot when we crash.
# Depends on core, cpp-httplib and nlohmann-json only (docs/architecture.md).

# The wire: URL rules, payloads and the bounded HTTP client. Shared by the
# library and the supervisor executable, which must not link the library
# (the library depends on the supervisor being built, see below).
add_library(robot_io_wire OBJECT
  src/robotino_url.cpp
  src/robotino_protocol.cpp
  src/robotino_client.cpp
  src/request_deadline.cpp
  src/socket_bytes.cpp)
target_include_directories(robot_io_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(robot_io_wire
  PUBLIC core
  PRIVATE cp_httplib nlohmann_json::nlohmann_json cp_warnings)

add_library(robot_io
  src/connection_state.cpp
  $<TARGET_OBJECTS:robot_io_wire>
  src/robotino_rest.cpp
  src/sim_driver.cpp
  src/safety_layer.cpp
  src/collision_monitor.cpp
  src/collision_monitor_params.cpp
  src/wall_slide.cpp
  src/odometry_plausibility.cpp
  src/stop_guard.cpp
  src/robot_config.cpp
  src/dead_man_switch.cpp
  src/jog_loop.cpp
  src/jog.cpp)
target_include_directories(robot_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

target_link_libraries(robot_io
  PUBLIC core
  PRIVATE cp_httplib nlohmann_json::nlohmann_json cp_warnings)
# The libraries robot_io_wire's objects need, for robot_io's consumers.
target_link_libraries(robot_io INTERFACE cp_httplib nlohmann_json::nlohmann_json)

# The dead-man switch's supervisor: a small process of its own, placed next
# to the corridor_push executable, where DeadManSwitch looks for it. Every
# program that links robot_io gets it built first.
add_executable(corridor_push_deadman tools/deadman_main.cpp $<TARGET_OBJECTS:robot_io_wire>)
target_include_directories(corridor_push_deadman PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(corridor_push_deadman PRIVATE
  core cp_httplib nlohmann_json::nlohmann_json CLI11::CLI11 cp_warnings)
set_target_properties(corridor_push_deadman PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/apps)
add_dependencies(robot_io corridor_push_deadman)
