# checkworld: control's Box2D check world (checkworld/README.md), a second,
# deliberately simple push world for control's closed-loop tests and
# bench/control's task-level table. Not part of the executable.
add_library(checkworld src/box2d_push_world.cpp)
target_include_directories(checkworld PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(checkworld PUBLIC control box2d::box2d PRIVATE cp_warnings)
