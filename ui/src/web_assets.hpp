#pragma once
// The page's files, compiled into the library (ui/cmake/embed_web_assets.cmake
// generates the table from ui/web/), so an installed binary needs no path and
// no network to serve its console.
#include <cstddef>
#include <string_view>

namespace cp::ui {

struct WebAsset {
  std::string_view path;  ///< URL path, e.g. "/app.js"
  std::string_view mime;
  const unsigned char* data;
  std::size_t size;
};

/// The asset served at `path` ("/" is "/index.html"), or nullptr.
const WebAsset* findWebAsset(std::string_view path);

}  // namespace cp::ui
