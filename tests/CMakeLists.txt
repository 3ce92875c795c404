# cp_add_test(<name> SOURCES <files...> LIBS <targets...> [REAL_TIME <gtest filter>])
# One GoogleTest executable per module folder; every TEST is its own ctest
# entry (gtest_discover_tests), so a failure names the behaviour that broke.
function(cp_add_test name)
  cmake_parse_arguments(ARG "" "REAL_TIME" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main cp_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    CP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(ARG_REAL_TIME)
    # The tests matching this gtest filter run processes in real time (a
    # server and the app over HTTP): ctest gives each both slots, as a heavy
    # test beside one slowed its loop below its rate (6.5 Hz, stale estimates).
    gtest_discover_tests(${name} TEST_FILTER "-${ARG_REAL_TIME}" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    gtest_discover_tests(${name} TEST_FILTER "${ARG_REAL_TIME}" DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 PROCESSORS 2)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

foreach(module core control planning perception robot_io sim ui calib plots pipeline eval apps)
  add_subdirectory(${module})
endforeach()
