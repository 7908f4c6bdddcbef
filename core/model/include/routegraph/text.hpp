#pragma once
// Small text helpers shared by the readers (CSV drives, OSM tags, YAML maps, SVG attributes,
// check-id patterns): ASCII whitespace only, no locale.
#include <string_view>
#include <vector>

namespace routegraph::text {

/// `text` without leading and trailing spaces, tabs, CR and LF. A view into `text`.
inline std::string_view trim(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

/// The pieces of `text` between `separator`s, each trimmed; views into `text`. An empty text
/// gives one empty piece, "a,,b" three.
inline std::vector<std::string_view> split_trimmed(std::string_view text, char separator) {
  std::vector<std::string_view> pieces;
  for (;;) {
    const std::size_t at = text.find(separator);
    pieces.push_back(trim(text.substr(0, at)));
    if (at == std::string_view::npos) return pieces;
    text.remove_prefix(at + 1);
  }
}

}  // namespace routegraph::text
