# The corridor_push executable: one file per subcommand (apps/src/cmd_*.cpp),
# each registering itself with the command registry, so adding a command never
# touches another command's file. apps/ only wires modules together.
file(GLOB CP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(corridor_push ${CP_APP_SOURCES})
target_include_directories(corridor_push PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(corridor_push PRIVATE CLI11::CLI11 cp_warnings)
target_link_libraries(corridor_push PRIVATE core control planning perception robot_io sim calib plots pipeline eval)
target_compile_definitions(corridor_push PRIVATE CP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
