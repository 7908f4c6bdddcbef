#include "routegraph/model/topology.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string_view>

#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"
#include "routegraph/model/polyline.hpp"
#include "routegraph/model/corridor_index.hpp"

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

// Id index (see topology.hpp): slots of indices into an id array, kNone = empty.
std::vector<std::uint32_t> make_slots(std::size_t ids) {
  return std::vector<std::uint32_t>(std::bit_ceil(std::max<std::size_t>(2 * ids, 8)), kNone);
}

// Where `id` is, or the empty slot where it would go. id_of(index) gives a stored id.
template <typename IdOf>
std::size_t probe(const std::vector<std::uint32_t>& slots, std::string_view id, const IdOf& id_of) {
  const std::size_t mask = slots.size() - 1;
  std::size_t at = std::hash<std::string_view>{}(id) & mask;
  while (slots[at] != kNone && std::string_view(id_of(slots[at])) != id) at = (at + 1) & mask;
  return at;
}

template <typename IdOf>
std::optional<std::uint32_t> find_id(const std::vector<std::uint32_t>& slots, std::string_view id, const IdOf& id_of) {
  if (slots.empty()) return std::nullopt;
  const std::uint32_t index = slots[probe(slots, id, id_of)];
  if (index == kNone) return std::nullopt;
  return index;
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

}  // namespace

Topology::Topology(const Graph& graph) {
  const auto node_id_of = [this](std::uint32_t n) -> const std::string& { return node_ids_[n]; };
  node_ids_.reserve(graph.nodes.size());
  node_positions_.reserve(graph.nodes.size());
  node_slots_ = make_slots(graph.nodes.size());
  for (const Node& node : graph.nodes) {
    std::uint32_t& slot = node_slots_[probe(node_slots_, node.id, node_id_of)];
    if (slot != kNone) continue;  // duplicate id: first wins
    slot = static_cast<NodeIndex>(node_ids_.size());
    node_ids_.push_back(node.id);
    node_positions_.push_back(node.position);
  }

  // Directed corridors. The junction loops below read headings, lengths and reverses from
  // these compact copies rather than from the (large) DirectedCorridor records.
  std::size_t two_way = 0;
  for (const Corridor& c : graph.corridors) two_way += c.oneway ? 0 : 1;
  const std::size_t capacity = graph.corridors.size() + two_way;
  corridors_.reserve(capacity);
  std::vector<double> start_heading, end_heading, length;
  std::vector<DirectedIndex> reverse;
  start_heading.reserve(capacity);
  end_heading.reserve(capacity);
  length.reserve(capacity);
  reverse.reserve(capacity);
  const auto add_corridor = [&](DirectedCorridor&& directed) {
    start_heading.push_back(directed.start_heading = heading(directed.polyline, true));
    end_heading.push_back(directed.end_heading = heading(directed.polyline, false));
    length.push_back(directed.length);
    reverse.push_back(directed.reverse);
    corridors_.push_back(std::move(directed));
  };
  for (std::uint32_t ci = 0; ci < graph.corridors.size(); ++ci) {
    const Corridor& c = graph.corridors[ci];
    const auto from = find_id(node_slots_, c.from, node_id_of);
    const auto to = find_id(node_slots_, c.to, node_id_of);
    if (!from || !to) continue;
    const auto forward_index = static_cast<DirectedIndex>(corridors_.size());
    DirectedCorridor forward;
    forward.id = c.id;
    forward.corridor = ci;
    forward.forward = true;
    forward.from = *from;
    forward.to = *to;
    forward.width = c.width;
    if (c.geometry.size() >= 2) {
      forward.polyline = c.geometry;
    } else {
      forward.polyline.reserve(2);
      forward.polyline.push_back(node_positions_[*from]);
      forward.polyline.push_back(node_positions_[*to]);
    }
    forward.length = c.measured_length ? *c.measured_length : polyline_length(forward.polyline);
    if (!c.oneway) forward.reverse = forward_index + 1;
    DirectedCorridor backward;
    if (!c.oneway) {
      backward.id.reserve(c.id.size() + 1);
      backward.id.append(c.id).push_back('~');
      backward.corridor = ci;
      backward.forward = false;
      backward.from = *to;
      backward.to = *from;
      backward.length = forward.length;
      backward.width = c.width;
      backward.reverse = forward_index;
      backward.polyline.assign(forward.polyline.rbegin(), forward.polyline.rend());
    }
    add_corridor(std::move(forward));
    if (!c.oneway) add_corridor(std::move(backward));
  }
  const std::size_t directed = corridors_.size();
  const auto corridor_id_of = [this](std::uint32_t d) -> const std::string& { return corridors_[d].id; };
  corridor_slots_ = make_slots(directed);
  for (DirectedIndex d = 0; d < directed; ++d) {
    std::uint32_t& slot = corridor_slots_[probe(corridor_slots_, corridors_[d].id, corridor_id_of)];
    if (slot == kNone) slot = d;  // duplicate id: first wins
  }

  const std::size_t nodes = node_ids_.size();
  build_csr(nodes, directed, [&](std::size_t i) { return corridors_[i].from; }, out_offsets_, out_list_);
  build_csr(nodes, directed, [&](std::size_t i) { return corridors_[i].to; }, in_offsets_, in_list_);

  // Ordinary junctions, grouped by node, then turn-junctions in corridor order. Counted first
  // so that the array is allocated once.
  const auto joins = [&](DirectedIndex in, DirectedIndex out) {
    return out != reverse[in] && out != in;  // no U-turn, no turn from a self-loop into itself
  };
  std::size_t ordinary = 0, turns = 0;
  for (NodeIndex n = 0; n < nodes; ++n)
    for (std::uint32_t i = in_offsets_[n]; i < in_offsets_[n + 1]; ++i)
      for (std::uint32_t o = out_offsets_[n]; o < out_offsets_[n + 1]; ++o) ordinary += joins(in_list_[i], out_list_[o]);
  for (DirectedIndex c = 0; c < directed; ++c) turns += reverse[c] != kNone;
  junctions_.reserve(ordinary + turns);
  for (NodeIndex n = 0; n < nodes; ++n) {
    for (std::uint32_t i = in_offsets_[n]; i < in_offsets_[n + 1]; ++i) {
      const DirectedIndex in = in_list_[i];
      for (std::uint32_t o = out_offsets_[n]; o < out_offsets_[n + 1]; ++o) {
        const DirectedIndex out = out_list_[o];
        if (!joins(in, out)) continue;
        const double turn = wrap_angle(start_heading[out] - end_heading[in]);
        junctions_.push_back(Junction{in, out, n, rad_to_deg(turn), length[out], false});
      }
    }
  }
  ordinary_junctions_ = junctions_.size();
  turn_of_.assign(directed, kNone);
  for (DirectedIndex c = 0; c < directed; ++c) {
    const DirectedIndex r = reverse[c];
    if (r == kNone) continue;
    turn_of_[c] = static_cast<JunctionIndex>(junctions_.size());
    junctions_.push_back(Junction{c, r, corridors_[c].to, 180.0, length[r], true});
  }
  build_csr(directed, junctions_.size(), [&](std::size_t j) { return junctions_[j].in; }, jout_offsets_, jout_list_);
  build_csr(directed, junctions_.size(), [&](std::size_t j) { return junctions_[j].out; }, jin_offsets_, jin_list_);
}

std::optional<NodeIndex> Topology::find_node(const std::string& id) const {
  return find_id(node_slots_, id, [this](std::uint32_t n) -> const std::string& { return node_ids_[n]; });
}

std::optional<DirectedIndex> Topology::find_corridor(const std::string& directed_id) const {
  return find_id(corridor_slots_, directed_id,
                 [this](std::uint32_t d) -> const std::string& { return corridors_[d].id; });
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
  const std::string& a = node_ids_[corridors_[junction.in].from];
  const std::string& n = node_ids_[junction.node];
  const std::string& b = node_ids_[corridors_[junction.out].to];
  std::string label;  // one allocation: validation labels every ambiguous junction
  label.reserve(a.size() + n.size() + b.size() + 2);
  label.append(a).append(1, '>').append(n).append(1, '>').append(b);
  return label;
}

std::optional<CorridorPoint> Topology::nearest_corridor(const Vec2& p) const {
  return CorridorIndex(*this).nearest(p);  // one home for nearest-corridor queries
}

Vec2 Topology::point_at(DirectedIndex c, double offset) const {
  if (c >= corridors_.size()) throw ContractError("corridor index " + std::to_string(c) + " out of range");
  return point_along(corridors_[c].polyline, offset);
}

}  // namespace routegraph::model
