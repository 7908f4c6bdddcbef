// GraphViz DOT export: one edge per directed corridor, nodes pinned at their positions.
#include <cmath>

#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "text.hpp"

namespace routegraph::io {
namespace {

/// A DOT double-quoted string. Backslashes are doubled and newlines become \n, so that every
/// id maps to one distinct DOT id and labels show the text as it is.
std::string dot_string(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': break;
      default: out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string write_dot(const model::Graph& graph) {
  const model::Topology topology(graph);
  std::string out = "digraph " + dot_string(graph.name.empty() ? "routegraph" : graph.name) + " {\n";
  out += "  node [shape=circle, fontsize=10];\n  edge [fontsize=8];\n";
  for (const auto& node : graph.nodes) {
    out += "  " + dot_string(node.id) + " [";
    if (std::isfinite(node.position.x()) && std::isfinite(node.position.y()))
      // 1 metre = 1 point; "!" pins the node for neato -n.
      out += "pos=\"" + detail::format_trimmed(node.position.x(), 3) + "," +
             detail::format_trimmed(node.position.y(), 3) + "!\", ";
    out += "label=" + dot_string(node.name ? node.id + "\n" + *node.name : node.id) + "];\n";
  }
  for (const auto& corridor : topology.corridors()) {
    std::string label = corridor.id + "\n" + detail::format_trimmed(corridor.length, 2) + " m";
    if (corridor.width) label += ", w " + detail::format_trimmed(*corridor.width, 2) + " m";
    out += "  " + dot_string(topology.node_id(corridor.from)) + " -> " + dot_string(topology.node_id(corridor.to)) +
           " [id=" + dot_string(corridor.id) + ", label=" + dot_string(label) + "];\n";
  }
  out += "}\n";
  return out;
}

}  // namespace routegraph::io
