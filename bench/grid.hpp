#pragma once
// Synthetic benchmark graphs: a k x k grid of two-way corridors, and a staircase route across
// it that turns at every node (so that every corridor ends in a corner).
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::bench {

inline std::string grid_node_id(std::size_t row, std::size_t col) {
  return "n" + std::to_string(row) + "_" + std::to_string(col);
}

/// k x k nodes `spacing_m` metres apart (row r at y = r * spacing, column c at x = c * spacing),
/// joined by two-way corridors of width 2 m to their right and upper neighbours.
inline model::Graph make_grid(std::size_t k, double spacing_m = 10.0) {
  model::Graph graph;
  graph.name = "grid " + std::to_string(k) + "x" + std::to_string(k);
  graph.nodes.reserve(k * k);
  graph.corridors.reserve(2 * k * (k > 0 ? k - 1 : 0));
  for (std::size_t r = 0; r < k; ++r)
    for (std::size_t c = 0; c < k; ++c) {
      model::Node node;
      node.id = grid_node_id(r, c);
      node.position = model::Vec2(static_cast<double>(c) * spacing_m, static_cast<double>(r) * spacing_m);
      graph.nodes.push_back(std::move(node));
    }
  const auto add = [&](std::string id, std::string from, std::string to) {
    model::Corridor corridor;
    corridor.id = std::move(id);
    corridor.from = std::move(from);
    corridor.to = std::move(to);
    corridor.width = 2.0;
    graph.corridors.push_back(std::move(corridor));
  };
  for (std::size_t r = 0; r < k; ++r)
    for (std::size_t c = 0; c < k; ++c) {
      const std::string suffix = std::to_string(r) + "_" + std::to_string(c);
      if (c + 1 < k) add("h" + suffix, grid_node_id(r, c), grid_node_id(r, c + 1));
      if (r + 1 < k) add("v" + suffix, grid_node_id(r, c), grid_node_id(r + 1, c));
    }
  return graph;
}

/// Ordinary junctions of the k x k grid (turn-junctions not counted): a node with d corridors
/// has d * (d - 1) of them.
inline std::size_t grid_junctions(std::size_t k) {
  if (k < 2) return 0;
  const std::size_t inner = k - 2;
  return 4 * 2 + 4 * inner * 6 + inner * inner * 12;
}

/// The grid side whose junction count is nearest to `target`.
inline std::size_t grid_side_for_junctions(std::size_t target) {
  std::size_t k = 2;
  while (grid_junctions(k + 1) <= target) ++k;
  const double below = static_cast<double>(target) - static_cast<double>(grid_junctions(k));
  const double above = static_cast<double>(grid_junctions(k + 1)) - static_cast<double>(target);
  return above < below ? k + 1 : k;
}

/// Node ids of a staircase n0_0, n0_1, n1_1, n1_2, ...: a left or right turn at every node,
/// at most `corridors` corridors long (and at most 2 (k - 1)).
inline std::vector<std::string> staircase_route(std::size_t k, std::size_t corridors) {
  std::vector<std::string> ids{grid_node_id(0, 0)};
  std::size_t r = 0, c = 0;
  for (std::size_t i = 0; i < corridors && (r + 1 < k || c + 1 < k); ++i) {
    if (i % 2 == 0 ? c + 1 < k : r + 1 >= k) ++c;
    else ++r;
    ids.push_back(grid_node_id(r, c));
  }
  return ids;
}

}  // namespace routegraph::bench
