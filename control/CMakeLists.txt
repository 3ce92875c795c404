# The pushing skill: target point (Sec. IV), reactive controller with online
# adaptation (Sec. V), push state machine, baselines. Depends on core only.
add_library(control
  src/skill_param_table.cpp
  src/params.cpp
  src/skill_presets.cpp
  src/target_point.cpp
  src/adaptation.cpp
  src/object_response.cpp
  src/motion_law.cpp
  src/push_controller.cpp
  src/skill_watchdog.cpp
  src/stall_latch.cpp
  src/start_room.cpp
  src/reactive_controller.cpp
  src/authors_law.cpp
  src/authors_target.cpp
  src/authors_controller.cpp
  src/controller_factory.cpp)
target_include_directories(control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(control PUBLIC core PRIVATE cp_warnings)
