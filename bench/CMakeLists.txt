# cp_add_bench(<name> SOURCES <files...> LIBS <targets...>)
# Google Benchmark programs; run them by hand (see README), never from ctest.
function(cp_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark cp_warnings)
  target_compile_definitions(${name} PRIVATE CP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(module control planning perception robot_io sim plots pipeline)
  add_subdirectory(${module})
endforeach()
