# ui: the operator's console (ui/README.md): an HTTP server with the page, a JSON
# API and the overlay as MJPEG. The page (ui/web/) is compiled into the
# library, so the binary serves it without a path or a network.
# Depends on core, GNU libmicrohttpd (the HTTP server: one epoll thread,
# connection caps, per-connection memory and timeouts, suspend/resume for
# replies that come from other threads), nlohmann-json and OpenCV (JPEG/PNG).
set(UI_WEB_FILES
  index.html
  app.js
  map_view.js
  plots.js
  style.css
  vendor/uPlot.iife.min.js
  vendor/uPlot.min.css)
set(UI_WEB_DEPENDS "")
foreach(f IN LISTS UI_WEB_FILES)
  list(APPEND UI_WEB_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/${f})
endforeach()
set(UI_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_assets_data.cpp)
# "|"-separated: a ";" list would be split into separate arguments.
string(REPLACE ";" "|" UI_WEB_FILES_ARG "${UI_WEB_FILES}")
add_custom_command(
  OUTPUT ${UI_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND}
    -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web
    -DOUTPUT=${UI_ASSETS_CPP}
    "-DFILES=${UI_WEB_FILES_ARG}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web_assets.cmake
  DEPENDS ${UI_WEB_DEPENDS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web_assets.cmake
  COMMENT "ui: embedding the console page"
  VERBATIM)

find_package(PkgConfig REQUIRED)
pkg_check_modules(MICROHTTPD REQUIRED IMPORTED_TARGET libmicrohttpd)

add_library(ui
  src/access_rules.cpp
  src/connection_guard.cpp
  src/deferred_replies.cpp
  src/mjpeg_streams.cpp
  src/serial_worker.cpp
  src/console_json.cpp
  src/console_state.cpp
  src/frame_encoder.cpp
  src/web_assets.cpp
  src/console_server.cpp
  ${UI_ASSETS_CPP})
target_include_directories(ui
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(ui SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ui
  PUBLIC core nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE PkgConfig::MICROHTTPD Threads::Threads cp_warnings)
