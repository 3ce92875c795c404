# ui tests: the console's HTTP contract over loopback (gtest), and the page
# driven in headless Chromium by browser/console_check.mjs (playwright-core,
# installed by scripts/setup.sh; skipped with a message when absent).
add_library(ui_fake_session STATIC fake_session.cpp)
target_link_libraries(ui_fake_session PUBLIC ui PRIVATE cp_warnings)

cp_add_test(test_ui
  SOURCES test_console_api.cpp test_console_hostile.cpp test_console_limits.cpp test_console_content.cpp
  LIBS ui cp_httplib nlohmann_json::nlohmann_json)

cp_add_test(test_ui_browser
  SOURCES test_console_browser.cpp
  LIBS ui ui_fake_session)

# The fake session served by hand: ui_fake_console [PORT] [TOKEN] [SECONDS].
add_executable(ui_fake_console fake_console_main.cpp)
target_link_libraries(ui_fake_console PRIVATE ui_fake_session cp_warnings)

# The console after the end, on the real app (corridor_push sim --ui) in
# headless Chromium (browser/console_end_check.mjs).
cp_add_test(test_ui_end
  SOURCES test_console_end.cpp
  LIBS core nlohmann_json::nlohmann_json)
add_dependencies(test_ui_end corridor_push)
target_compile_definitions(test_ui_end PRIVATE CP_APP="$<TARGET_FILE:corridor_push>")
