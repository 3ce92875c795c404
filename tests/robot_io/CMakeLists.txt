# robot_io tests: pure protocol and safety logic, and the REST driver against
# the simulated Robotino server over real loopback HTTP.
find_library(CP_TEST_HTTPLIB_LIBRARY NAMES cpp-httplib REQUIRED)
if(TARGET sim)
  set(ROBOT_IO_TEST_SERVER sim)
else()
  # sim is not in the build yet: compile the server on its own.
  add_library(robot_io_test_server STATIC ${PROJECT_SOURCE_DIR}/sim/src/robotino_server.cpp)
  target_include_directories(robot_io_test_server PUBLIC ${PROJECT_SOURCE_DIR}/sim/include)
  target_link_libraries(robot_io_test_server PUBLIC core cp_httplib ${CP_TEST_HTTPLIB_LIBRARY}
                        PRIVATE nlohmann_json::nlohmann_json cp_warnings)
  set(ROBOT_IO_TEST_SERVER robot_io_test_server)
endif()

cp_add_test(test_robot_io
  SOURCES test_protocol.cpp test_safety_layer.cpp test_sim_driver.cpp test_stop_guard.cpp
          test_rest_driver.cpp test_rest_faults.cpp test_sim_server.cpp
  LIBS robot_io ${ROBOT_IO_TEST_SERVER} ${CP_TEST_HTTPLIB_LIBRARY} nlohmann_json::nlohmann_json)

# The robot subcommands as processes (needs the corridor_push executable).
cp_add_test(test_robot_io_cli
  SOURCES test_robot_cli.cpp
  LIBS robot_io ${ROBOT_IO_TEST_SERVER} ${CP_TEST_HTTPLIB_LIBRARY} nlohmann_json::nlohmann_json)
add_dependencies(test_robot_io_cli corridor_push)

# The physics world behind the server (only once sim is in the build).
if(TARGET sim)
  cp_add_test(test_robot_io_world
    SOURCES test_world_backend.cpp
    LIBS robot_io sim ${CP_TEST_HTTPLIB_LIBRARY})
endif()
