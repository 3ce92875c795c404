# plots: every figure of the project (a push's trajectory, signals and
# activation; the paper's Fig. 6-9; the Table I bar charts; plan.png),
# drawn by PLplot and written as PNG (pngcairo) with an SVG (svg) beside it.
# It takes plain data (telemetry rows, map, corridor) and knows nothing of
# eval or the pipeline, which call it. PLplot stays a private dependency.
find_package(PkgConfig REQUIRED)
# Debian's plplotConfig.cmake lists bindings that are not installed (Tcl,
# Octave, ...) and fails; its pkg-config file is complete.
pkg_check_modules(PLPLOTCXX REQUIRED IMPORTED_TARGET plplot-c++)

add_library(plots
  src/figure_stream.cpp
  src/panel.cpp
  src/legend.cpp
  src/series.cpp
  src/trace_columns.cpp
  src/world_layers.cpp
  src/trajectory_panel.cpp
  src/trajectory_figure.cpp
  src/signals_figure.cpp
  src/activation_figure.cpp
  src/learned_response_figure.cpp
  src/compensation_figure.cpp
  src/bars.cpp
  src/success_rate_chart.cpp
  src/efficiency_chart.cpp
  src/heat_map.cpp
  src/binned_rate_chart.cpp
  src/room_figure.cpp)
target_include_directories(plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(plots PUBLIC core PRIVATE control PkgConfig::PLPLOTCXX Threads::Threads cp_warnings)
