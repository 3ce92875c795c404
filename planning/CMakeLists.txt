# planning: occupancy maps, clearance field, OMPL planner, path
# post-processing, pushing corridor, plan files (docs/formats.md); plan.png is
# drawn by plots.
add_library(planning
  src/map_io.cpp
  src/clearance_field.cpp
  src/grid_search.cpp
  src/path_postprocess.cpp
  src/ompl_setup.cpp
  src/planner.cpp
  src/planner_config.cpp
  src/corridor_builder.cpp
  src/plan_io.cpp)
target_include_directories(planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planning
  PUBLIC core ${OpenCV_LIBS}
  PRIVATE cp_ompl cp_warnings)
