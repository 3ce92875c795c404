# The figures of a push and of the evaluation, drawn on an OpenCV canvas
# (to be replaced by a plotting library); pipeline and eval both draw them.
add_library(figures_legacy src/canvas.cpp src/line_plot.cpp src/figures.cpp)
target_include_directories(figures_legacy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(figures_legacy PUBLIC core ${OpenCV_LIBS} PRIVATE cp_warnings)

# eval: the batch evaluation harness (paper's Table I protocol) — runs the
# skill and its baselines in the simulated world, many trials in parallel,
# each through the pipeline's session, tick and safety layer.
add_library(eval
  src/protocol.cpp
  src/trial_runner.cpp
  src/batch.cpp
  src/report.cpp)
target_include_directories(eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(eval PUBLIC core control sim pipeline figures_legacy ${OpenCV_LIBS} PRIVATE Threads::Threads cp_warnings)
