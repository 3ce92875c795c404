# Command round trip of the Robotino REST path on loopback (needs the
# simulated server from sim, or its source when sim is not in the build).
find_library(CP_BENCH_HTTPLIB_LIBRARY NAMES cpp-httplib REQUIRED)
if(TARGET sim)
  set(ROBOT_IO_BENCH_SERVER sim)
else()
  add_library(robot_io_bench_server STATIC ${PROJECT_SOURCE_DIR}/sim/src/robotino_server.cpp)
  target_include_directories(robot_io_bench_server PUBLIC ${PROJECT_SOURCE_DIR}/sim/include)
  target_link_libraries(robot_io_bench_server PUBLIC core cp_httplib ${CP_BENCH_HTTPLIB_LIBRARY}
                        PRIVATE nlohmann_json::nlohmann_json)
  set(ROBOT_IO_BENCH_SERVER robot_io_bench_server)
endif()
cp_add_bench(bench_robot_io
  SOURCES bench_rest_roundtrip.cpp
  LIBS robot_io ${ROBOT_IO_BENCH_SERVER} ${CP_BENCH_HTTPLIB_LIBRARY})
