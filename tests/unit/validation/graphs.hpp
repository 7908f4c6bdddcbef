#pragma once
// Small hand-made graphs for the validation tests (built in code, no files).
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"
#include "routegraph/validation/validate.hpp"

namespace testgraphs {

using routegraph::model::Corridor;
using routegraph::model::Graph;
using routegraph::model::Node;
using routegraph::model::Vec2;
using routegraph::validation::Issue;

inline Node node(std::string id, double x, double y, std::optional<std::string> level = std::nullopt) {
  Node n;
  n.id = std::move(id);
  n.position = {x, y};
  n.level = std::move(level);
  return n;
}

inline Corridor corridor(std::string id, std::string from, std::string to, double width = 2.0) {
  Corridor c;
  c.id = std::move(id);
  c.from = std::move(from);
  c.to = std::move(to);
  c.width = width;
  return c;
}

/// An irregular loop a-b-c-d-e with a tail b-f: connected both ways, no crossings, every
/// length and width plausible, every junction unique after a few corners.
inline Graph clean_graph() {
  Graph g;
  g.name = "clean";
  g.nodes = {node("a", 0, 0), node("b", 10, 0), node("c", 16, 9), node("d", 3, 17), node("e", -7, 6),
             node("f", 30, -4)};
  g.corridors = {corridor("ab", "a", "b"), corridor("bc", "b", "c"), corridor("cd", "c", "d"),
                 corridor("de", "d", "e"), corridor("ea", "e", "a"), corridor("bf", "b", "f")};
  return g;
}

/// Issues of one check (or selection) on a graph.
inline std::vector<Issue> issues(const Graph& graph, const std::string& selection,
                                 const routegraph::validation::Options& options = {}) {
  return routegraph::validation::validate(graph, selection, options).issues;
}

inline bool has_issue_on(const std::vector<Issue>& list, const std::string& check, const std::string& element) {
  return std::any_of(list.begin(), list.end(),
                     [&](const Issue& i) { return i.check_id == check && i.element_id == element; });
}

}  // namespace testgraphs
