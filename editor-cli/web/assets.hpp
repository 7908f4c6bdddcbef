#pragma once
// The editor's page: the files of editor-cli/web/assets/, built into the binary by embed.cmake
// (no file or network access at run time).
#include <string_view>
#include <vector>

namespace routegraph::cli::web {

struct Asset {
  std::string_view name;          ///< path below assets/, e.g. "index.html", "js/view.js"
  std::string_view content_type;  ///< by extension
  std::string_view bytes;
};

/// Every embedded asset (generated: assets.cpp in the build tree).
const std::vector<Asset>& embedded_assets();

}  // namespace routegraph::cli::web
