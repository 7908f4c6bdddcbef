// Checks of positions in the plane: coordinates, coincident nodes, crossings without a node.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <tuple>

#include "checks.hpp"
#include "routegraph/geometry/intersect.hpp"

namespace routegraph::validation::checks {

void coordinate_invalid(const CheckContext& context) {
  const double limit = context.options.max_abs_coordinate_m;
  for (const model::Node& node : context.graph.nodes) {
    const model::Vec2& p = node.position;
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      context.report(Severity::error, node.id, "position " + format_point(p) + " is not finite");
    else if (std::fabs(p.x()) > limit || std::fabs(p.y()) > limit)
      context.report(Severity::error, node.id,
                     "position " + format_point(p) + " is farther than " + format_number(limit) +
                         " m from the origin along x or y");
  }
}

void coincident_nodes(const CheckContext& context) {
  const double distance = context.options.coincident_node_distance_m;
  if (!(distance > 0.0)) return;
  const auto& nodes = context.graph.nodes;
  // Square cells as large as the distance: a close pair lies in the same or adjacent cells.
  using Cell = std::tuple<std::int64_t, std::int64_t, std::size_t>;  // cell x, cell y, node
  constexpr double kMaxCell = 1e15;  // beyond this the cell index loses meaning
  // Bounds the output (and time) when an importer put thousands of nodes on one spot.
  constexpr std::size_t kMaxPartnersReported = 10;
  std::vector<std::optional<Cell>> cell_of(nodes.size());
  std::vector<Cell> cells;
  cells.reserve(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double cx = std::floor(nodes[i].position.x() / distance), cy = std::floor(nodes[i].position.y() / distance);
    if (!(std::fabs(cx) < kMaxCell && std::fabs(cy) < kMaxCell)) continue;  // node.coordinate_invalid
    cell_of[i] = Cell{static_cast<std::int64_t>(cx), static_cast<std::int64_t>(cy), i};
    cells.push_back(*cell_of[i]);
  }
  std::sort(cells.begin(), cells.end());  // each cell's nodes together, by index
  // The run of each occupied cell in `cells`, found through an open-addressing table (a power
  // of two of slots, linear probing) instead of a binary search per neighbouring cell.
  struct Run {
    std::int64_t x = 0, y = 0;
    std::size_t begin = 0, end = 0;
  };
  std::vector<Run> runs;
  for (std::size_t k = 0; k < cells.size();) {
    std::size_t end = k + 1;
    while (end < cells.size() && std::get<0>(cells[end]) == std::get<0>(cells[k]) && std::get<1>(cells[end]) == std::get<1>(cells[k])) ++end;
    runs.push_back({std::get<0>(cells[k]), std::get<1>(cells[k]), k, end});
    k = end;
  }
  constexpr std::size_t kEmpty = static_cast<std::size_t>(-1);
  std::size_t size = 16;
  while (size < 2 * runs.size()) size *= 2;
  const auto slot_of = [&](std::int64_t x, std::int64_t y) {
    const std::uint64_t h = (static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^ (static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full);
    return static_cast<std::size_t>(h ^ (h >> 29)) & (size - 1);
  };
  std::vector<std::size_t> table(size, kEmpty);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::size_t slot = slot_of(runs[r].x, runs[r].y);
    while (table[slot] != kEmpty) slot = (slot + 1) & (size - 1);
    table[slot] = r;
  }
  const auto find_run = [&](std::int64_t x, std::int64_t y) -> const Run* {
    for (std::size_t slot = slot_of(x, y); table[slot] != kEmpty; slot = (slot + 1) & (size - 1))
      if (runs[table[slot]].x == x && runs[table[slot]].y == y) return &runs[table[slot]];
    return nullptr;
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {  // node order: issues in element order
    if (!cell_of[i]) continue;
    const std::int64_t cx = std::get<0>(*cell_of[i]), cy = std::get<1>(*cell_of[i]);
    std::size_t reported = 0;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const Run* run = find_run(cx + dx, cy + dy);
        if (!run) continue;
        // Partners j > i only (each pair once), members of a cell are sorted by index.
        auto it = std::upper_bound(cells.begin() + static_cast<std::ptrdiff_t>(run->begin),
                                   cells.begin() + static_cast<std::ptrdiff_t>(run->end), Cell{cx + dx, cy + dy, i});
        for (; it != cells.begin() + static_cast<std::ptrdiff_t>(run->end); ++it) {
          if (reported == kMaxPartnersReported) break;
          const std::size_t j = std::get<2>(*it);
          if (nodes[i].id == nodes[j].id) continue;  // id.duplicate_node
          // Floors on top of each other (a lift's landings): not coincident.
          if (nodes[i].level && nodes[j].level && *nodes[i].level != *nodes[j].level) continue;
          const double apart = (nodes[i].position - nodes[j].position).norm();
          if (apart >= distance) continue;
          ++reported;
          context.report(Severity::warning, nodes[i].id,
                         "nodes '" + nodes[i].id + "' and '" + nodes[j].id + "' are " + format_number(apart) +
                             " m apart (closer than " + format_number(distance) + " m)");
        }
      }
    }
  }
}

namespace {

// The levels of a corridor's end nodes; empty if either end has no level (then it may meet
// anything).
std::set<std::string> levels_of(const CheckContext& context, const model::Corridor& corridor) {
  std::set<std::string> levels;
  const auto& ends = nodes_of(context, corridor);
  for (const auto& end : {ends.from, ends.to}) {
    if (!end || !context.graph.nodes[*end].level) return {};
    levels.insert(*context.graph.nodes[*end].level);
  }
  return levels;
}

bool on_different_levels(const std::set<std::string>& a, const std::set<std::string>& b) {
  if (a.empty() || b.empty()) return false;
  return std::none_of(a.begin(), a.end(), [&](const std::string& level) { return b.count(level) > 0; });
}

}  // namespace

void crossing_without_node(const CheckContext& context) {
  const auto& corridors = context.graph.corridors;
  std::vector<geometry::TaggedPolyline> lines;
  lines.reserve(corridors.size());
  for (std::size_t i = 0; i < corridors.size(); ++i)
    if (auto line = polyline_of(context, corridors[i])) lines.push_back({i, std::move(*line)});
  // Geometry ends within the end point tolerance of each other count as meeting at the node.
  geometry::IntersectOptions intersect_options;
  intersect_options.endpoint_tolerance_m = std::max(context.options.endpoint_tolerance_m, 1e-9);
  const auto crossings = geometry::intersect(lines, intersect_options);

  for (std::size_t k = 0; k < crossings.size();) {
    // Crossings come sorted by corridor pair: one issue per pair, naming the first point.
    std::size_t end = k;
    while (end < crossings.size() && crossings[end].tag_a == crossings[k].tag_a &&
           crossings[end].tag_b == crossings[k].tag_b)
      ++end;
    const model::Corridor& a = corridors[crossings[k].tag_a];
    const model::Corridor& b = corridors[crossings[k].tag_b];
    if (!on_different_levels(levels_of(context, a), levels_of(context, b))) {  // a bridge is no crossing
      std::string message = "corridors '" + a.id + "' and '" + b.id + "' cross at " +
                            format_point(crossings[k].point) + " where there is no node";
      if (end - k > 1) message += " (" + std::to_string(end - k) + " meeting points)";
      context.report(Severity::warning, a.id + "," + b.id, std::move(message));
    }
    k = end;
  }
}

}  // namespace routegraph::validation::checks
