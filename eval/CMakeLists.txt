# eval: the batch evaluation harness (paper's Table I protocol) — runs the
# skill and its baselines in the simulated world, many trials in parallel,
# each through the pipeline's session, tick and safety layer. Its figures
# are drawn by plots.
add_library(eval
  src/protocol.cpp
  src/trial_runner.cpp
  src/vision_rig.cpp
  src/batch.cpp
  src/report.cpp
  src/tally.cpp
  src/figures.cpp
  src/world_config.cpp
  src/object_choice.cpp
  src/class_tally.cpp
  src/sweep.cpp
  src/sweep_cost.cpp
  src/sweep_record.cpp
  src/sweep_run.cpp
  src/sweep_scene.cpp
  src/exact_trials.cpp
  src/merge.cpp
  src/oracle_controller.cpp
  src/oracle_policies.cpp
  src/oracle_trial.cpp
  src/feasibility_tally.cpp
  src/object_figures.cpp
  src/mover_scenarios.cpp
  src/mover_tally.cpp)
target_include_directories(eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(eval PUBLIC core control sim pipeline plots ${OpenCV_LIBS} PRIVATE Threads::Threads cp_warnings)
# sweep.yaml records the program version beside the options of a sweep.
target_compile_definitions(eval PRIVATE CP_VERSION="${PROJECT_VERSION}")
