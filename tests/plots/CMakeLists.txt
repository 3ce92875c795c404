cp_add_test(plots_tests
  SOURCES test_figures.cpp test_learned_response_figure.cpp test_success_rate_chart.cpp test_efficiency_chart.cpp test_bad_input.cpp svg_text.cpp
          test_object_charts.cpp test_figure_titles.cpp test_palette.cpp test_room_figure.cpp
  LIBS plots fixtures)
