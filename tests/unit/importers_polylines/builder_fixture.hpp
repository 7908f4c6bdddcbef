#pragma once
// Helpers shared by the builder tests: making lines, finding nodes, counting degrees and
// checking that a result validates.
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::importers::test {

/// Default options, keeping every component (not only the largest).
inline BuildOptions keep_all() {
  BuildOptions options;
  options.keep_largest_component = false;
  return options;
}

inline SourceLine make_line(std::string id, std::initializer_list<model::Vec2> points) {
  SourceLine line;
  line.id = std::move(id);
  line.points = points;
  return line;
}

/// The node within 1 cm of p, or nullptr.
inline const model::Node* node_at(const model::Graph& graph, const model::Vec2& p) {
  for (const auto& node : graph.nodes)
    if ((node.position - p).norm() < 0.01) return &node;
  return nullptr;
}

inline std::size_t degree(const model::Graph& graph, const std::string& node_id) {
  return static_cast<std::size_t>(std::count_if(graph.corridors.begin(), graph.corridors.end(), [&](const auto& c) {
    return c.from == node_id || c.to == node_id;
  }));
}

/// The corridor joining the nodes at p and q (either direction), or nullptr.
inline const model::Corridor* corridor_between(const model::Graph& graph, const model::Vec2& p, const model::Vec2& q) {
  const model::Node* a = node_at(graph, p);
  const model::Node* b = node_at(graph, q);
  if (!a || !b) return nullptr;
  for (const auto& c : graph.corridors)
    if ((c.from == a->id && c.to == b->id) || (c.from == b->id && c.to == a->id)) return &c;
  return nullptr;
}

/// Validation finds no error and no crossing without a node; corridors are straight.
inline void expect_valid(const model::Graph& graph) {
  const auto report = validation::validate(graph);
  for (const auto& issue : report.issues) {
    EXPECT_NE(issue.severity, validation::Severity::error) << issue.check_id << " " << issue.element_id << ": " << issue.message;
    EXPECT_NE(issue.check_id, "geometry.crossing_without_node") << issue.message;
  }
  for (const auto& c : graph.corridors) EXPECT_TRUE(c.geometry.empty()) << c.id;
}

}  // namespace routegraph::importers::test
