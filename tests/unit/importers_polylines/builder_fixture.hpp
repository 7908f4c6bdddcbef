#pragma once
// Helpers shared by the builder tests: making lines, finding nodes, counting degrees and
// checking that a result validates.
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <random>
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

/// `count` random lines of 2-6 points in 100 m x 100 m (steps up to 15 m), a fifth one-way, half
/// with a width, a tenth ending in a repeated point; ids "r0", "r1", ...
inline std::vector<SourceLine> random_lines(unsigned seed, int count) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0), step(-15.0, 15.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> points(2, 6);
  std::vector<SourceLine> lines;
  for (int i = 0; i < count; ++i) {
    SourceLine line;
    line.id = "r" + std::to_string(i);
    model::Vec2 p(coordinate(random), coordinate(random));
    const int n = points(random);
    for (int k = 0; k < n; ++k) {
      line.points.push_back(p);
      p += model::Vec2(step(random), step(random));
    }
    line.oneway = unit(random) < 0.2;
    if (unit(random) < 0.5) line.width = 1.0 + unit(random);
    if (unit(random) < 0.1) line.points.push_back(line.points.back());  // a repeated point
    lines.push_back(std::move(line));
  }
  return lines;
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
