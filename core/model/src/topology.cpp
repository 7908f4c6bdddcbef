#include "routegraph/model/topology.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "routegraph/error.hpp"

namespace routegraph::model {
namespace {

// Heading of the first segment of non-zero length, scanning from the front or the back.
double heading(const std::vector<Vec2>& line, bool from_start) {
  const std::size_t n = line.size();
  for (std::size_t k = 1; k < n; ++k) {
    const Vec2& a = from_start ? line[k - 1] : line[n - 1 - k];
    const Vec2& b = from_start ? line[k] : line[n - k];
    const Vec2 d = b - a;
    if (d.squaredNorm() > 0.0) return std::atan2(d.y(), d.x());
  }
  return 0.0;
}

// Builds CSR adjacency: for each key in [0, keys) the list of items i with key_of(i) == key.
template <typename KeyOf>
void build_csr(std::size_t keys, std::size_t items, KeyOf key_of, std::vector<std::uint32_t>& offsets,
               std::vector<std::uint32_t>& list) {
  offsets.assign(keys + 1, 0);
  for (std::size_t i = 0; i < items; ++i) ++offsets[key_of(i) + 1];
  for (std::size_t k = 0; k < keys; ++k) offsets[k + 1] += offsets[k];
  list.resize(items);
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t i = 0; i < items; ++i) list[fill[key_of(i)]++] = static_cast<std::uint32_t>(i);
}

std::span<const std::uint32_t> csr_row(const std::vector<std::uint32_t>& offsets,
                                       const std::vector<std::uint32_t>& list, std::size_t key) {
  if (key + 1 >= offsets.size()) throw ContractError("index " + std::to_string(key) + " out of range");
  return {list.data() + offsets[key], list.data() + offsets[key + 1]};
}

// Closest point to p on segment ab; returns parameter t in [0, 1].
double project(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return 0.0;
  return std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
}

}  // namespace

double wrap_angle(double radians) {
  double a = std::remainder(radians, 2.0 * std::numbers::pi);  // [-pi, pi]
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

Topology::Topology(const Graph& graph) {
  node_ids_.reserve(graph.nodes.size());
  node_positions_.reserve(graph.nodes.size());
  for (const Node& node : graph.nodes) {
    if (node_index_.count(node.id)) continue;  // duplicate id: first wins
    node_index_.emplace(node.id, static_cast<NodeIndex>(node_ids_.size()));
    node_ids_.push_back(node.id);
    node_positions_.push_back(node.position);
  }

  for (std::uint32_t ci = 0; ci < graph.corridors.size(); ++ci) {
    const Corridor& c = graph.corridors[ci];
    auto from = node_index_.find(c.from);
    auto to = node_index_.find(c.to);
    if (from == node_index_.end() || to == node_index_.end()) continue;
    DirectedCorridor forward;
    forward.id = c.id;
    forward.corridor = ci;
    forward.forward = true;
    forward.from = from->second;
    forward.to = to->second;
    forward.width = c.width;
    forward.polyline = c.geometry.size() >= 2
                           ? c.geometry
                           : std::vector<Vec2>{node_positions_[forward.from], node_positions_[forward.to]};
    forward.length = c.measured_length ? *c.measured_length : polyline_length(forward.polyline);
    forward.start_heading = heading(forward.polyline, true);
    forward.end_heading = heading(forward.polyline, false);
    const auto forward_index = static_cast<DirectedIndex>(corridors_.size());
    corridors_.push_back(std::move(forward));
    if (!c.oneway) {
      DirectedCorridor backward = corridors_.back();
      backward.id = c.id + "~";
      backward.forward = false;
      std::swap(backward.from, backward.to);
      std::reverse(backward.polyline.begin(), backward.polyline.end());
      backward.start_heading = heading(backward.polyline, true);
      backward.end_heading = heading(backward.polyline, false);
      backward.reverse = forward_index;
      corridors_[forward_index].reverse = forward_index + 1;
      corridors_.push_back(std::move(backward));
    }
  }
  for (DirectedIndex d = 0; d < corridors_.size(); ++d) corridor_index_.emplace(corridors_[d].id, d);

  const std::size_t nodes = node_ids_.size();
  const std::size_t directed = corridors_.size();
  build_csr(nodes, directed, [&](std::size_t i) { return corridors_[i].from; }, out_offsets_, out_list_);
  build_csr(nodes, directed, [&](std::size_t i) { return corridors_[i].to; }, in_offsets_, in_list_);

  // Ordinary junctions, grouped by node, then turn-junctions in corridor order.
  for (NodeIndex n = 0; n < nodes; ++n) {
    for (DirectedIndex in : csr_row(in_offsets_, in_list_, n)) {
      for (DirectedIndex out : csr_row(out_offsets_, out_list_, n)) {
        if (out == corridors_[in].reverse) continue;
        if (out == in) continue;  // self-loop corridor: no turn from it into itself
        const double turn = wrap_angle(corridors_[out].start_heading - corridors_[in].end_heading);
        junctions_.push_back(Junction{in, out, n, turn * 180.0 / std::numbers::pi, corridors_[out].length, false});
      }
    }
  }
  ordinary_junctions_ = junctions_.size();
  turn_of_.assign(directed, kNone);
  for (DirectedIndex c = 0; c < directed; ++c) {
    const DirectedIndex r = corridors_[c].reverse;
    if (r == kNone) continue;
    turn_of_[c] = static_cast<JunctionIndex>(junctions_.size());
    junctions_.push_back(Junction{c, r, corridors_[c].to, 180.0, corridors_[r].length, true});
  }
  build_csr(directed, junctions_.size(), [&](std::size_t j) { return junctions_[j].in; }, jout_offsets_, jout_list_);
  build_csr(directed, junctions_.size(), [&](std::size_t j) { return junctions_[j].out; }, jin_offsets_, jin_list_);
}

std::optional<NodeIndex> Topology::find_node(const std::string& id) const {
  auto it = node_index_.find(id);
  if (it == node_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<DirectedIndex> Topology::find_corridor(const std::string& directed_id) const {
  auto it = corridor_index_.find(directed_id);
  if (it == corridor_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<DirectedIndex> Topology::find_corridor(NodeIndex from, NodeIndex to) const {
  for (DirectedIndex c : corridors_out_of(from))
    if (corridors_[c].to == to) return c;
  return std::nullopt;
}

std::span<const DirectedIndex> Topology::corridors_out_of(NodeIndex n) const { return csr_row(out_offsets_, out_list_, n); }
std::span<const DirectedIndex> Topology::corridors_into(NodeIndex n) const { return csr_row(in_offsets_, in_list_, n); }
std::span<const JunctionIndex> Topology::junctions_out_of(DirectedIndex c) const { return csr_row(jout_offsets_, jout_list_, c); }
std::span<const JunctionIndex> Topology::junctions_into(DirectedIndex c) const { return csr_row(jin_offsets_, jin_list_, c); }

std::optional<JunctionIndex> Topology::turn_junction_of(DirectedIndex c) const {
  if (c >= turn_of_.size()) throw ContractError("corridor index " + std::to_string(c) + " out of range");
  if (turn_of_[c] == kNone) return std::nullopt;
  return turn_of_[c];
}

std::string Topology::junction_label(JunctionIndex j) const {
  const Junction& junction = this->junction(j);
  return node_ids_[corridors_[junction.in].from] + ">" + node_ids_[junction.node] + ">" +
         node_ids_[corridors_[junction.out].to];
}

std::optional<CorridorPoint> Topology::nearest_corridor(const Vec2& p) const {
  std::optional<CorridorPoint> best;
  for (DirectedIndex c = 0; c < corridors_.size(); ++c) {
    const DirectedCorridor& corridor = corridors_[c];
    if (!corridor.forward && corridor.reverse != kNone) continue;  // same line as its forward twin
    double along = 0.0;
    for (std::size_t k = 1; k < corridor.polyline.size(); ++k) {
      const Vec2& a = corridor.polyline[k - 1];
      const Vec2& b = corridor.polyline[k];
      const double t = project(a, b, p);
      const Vec2 q = a + t * (b - a);
      const double distance = (q - p).norm();
      if (!best || distance < best->distance) best = CorridorPoint{c, along + t * (b - a).norm(), distance, q};
      along += (b - a).norm();
    }
  }
  return best;
}

Vec2 Topology::point_at(DirectedIndex c, double offset) const {
  if (c >= corridors_.size()) throw ContractError("corridor index " + std::to_string(c) + " out of range");
  const std::vector<Vec2>& line = corridors_[c].polyline;
  if (offset <= 0.0 || line.size() < 2) return line.front();
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double segment = (line[k] - line[k - 1]).norm();
    if (offset <= segment && segment > 0.0) return line[k - 1] + (offset / segment) * (line[k] - line[k - 1]);
    offset -= segment;
  }
  return line.back();
}

}  // namespace routegraph::model
