// Room collapsing on the medial axis: a room is wide free space that the corridor network
// reaches only through doors (narrow passages); its skeleton becomes one node joined to each
// of its doors.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "internal.hpp"
#include "routegraph/model/disjoint_sets.hpp"

namespace routegraph::importers::occupancy_detail {

namespace {

// Splits every edge between two wide vertices that passes a narrow point (a door in a thin wall
// is crossed by one Voronoi edge between its jambs, whose ends lie in the corridor and the
// room) at its narrowest sample, so that every door has a narrow vertex.
void mark_narrow_crossings(geometry::MedialAxis& axis, double door_half, const ClearanceAt& line_clearance,
                           double step) {
  const std::size_t edge_count = axis.edges.size();
  for (std::size_t e = 0; e < edge_count; ++e) {
    const auto [a, b] = axis.edges[e];
    if (axis.clearance[a] <= door_half || axis.clearance[b] <= door_half) continue;
    const model::Vec2 from = axis.vertices[a], to = axis.vertices[b];
    const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / step)));
    double narrowest = door_half;
    int at = -1;
    for (int k = 1; k < steps; ++k) {
      const double c = line_clearance(from + (to - from) * (double(k) / steps));
      if (c <= narrowest) narrowest = c, at = k;
    }
    if (at < 0) continue;
    const std::size_t middle = axis.vertices.size();
    axis.vertices.push_back(from + (to - from) * (double(at) / steps));
    axis.clearance.push_back(narrowest);
    axis.edges[e] = {a, middle};
    axis.edges.push_back({middle, b});
  }
}

}  // namespace

std::size_t collapse_rooms(geometry::MedialAxis& axis, const OccupancyOptions& options, const SegmentTest& segment_free,
                           const ClearanceAt& line_clearance, double sample_step_m) {
  const double door_half = options.door_max_width_m / 2.0;
  mark_narrow_crossings(axis, door_half, line_clearance, sample_step_m);
  const std::size_t n = axis.vertices.size();
  auto wide = [&](std::size_t v) { return axis.clearance[v] > door_half; };
  // Wide regions and narrow pieces: the axis without its narrow vertices, and its narrow
  // vertices alone, fall apart into connected parts.
  model::DisjointSets regions(n), narrow(n);
  for (const auto& [a, b] : axis.edges) {
    if (wide(a) && wide(b)) regions.unite(a, b);
    if (!wide(a) && !wide(b)) narrow.unite(a, b);
  }
  std::map<std::size_t, double> length;       // region -> skeleton length inside it
  std::map<std::size_t, std::size_t> centre;  // region -> its vertex of largest clearance
  for (const auto& [a, b] : axis.edges)
    if (wide(a) && wide(b)) length[regions.find(a)] += (axis.vertices[a] - axis.vertices[b]).norm();
  for (std::size_t v = 0; v < n; ++v) {
    if (!wide(v)) continue;
    auto [it, fresh] = centre.try_emplace(regions.find(v), v);
    if (!fresh && axis.clearance[v] > axis.clearance[it->second]) it->second = v;
  }
  std::map<std::size_t, std::vector<std::size_t>> touches;  // narrow piece -> the regions it touches
  for (const auto& [a, b] : axis.edges)
    for (const auto& [inside, outside] : {std::pair{a, b}, std::pair{b, a}})
      if (wide(inside) && !wide(outside)) touches[narrow.find(outside)].push_back(regions.find(inside));
  std::map<std::size_t, std::size_t> doors;  // region -> doors (narrow pieces touching 2+ regions)
  for (auto& [piece, touched] : touches) {
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    if (touched.size() >= 2)
      for (std::size_t region : touched) ++doors[region];
  }
  if (doors.empty()) return 0;
  // The corridor network: the region with the most doors (then the longest skeleton); never
  // collapsed. Rooms: the other regions at least room_min_width_m wide that have a door.
  const auto network = std::max_element(doors.begin(), doors.end(), [&](const auto& a, const auto& b) {
                         return std::pair(a.second, length[a.first]) < std::pair(b.second, length[b.first]);
                       })->first;
  std::map<std::size_t, bool> is_room;  // region -> collapse it
  for (const auto& [region, count] : doors)
    if (region != network && 2.0 * axis.clearance[centre[region]] >= options.room_min_width_m) is_room[region] = true;
  // A room's centre must see the room-side vertex of each of its doors through free space.
  for (const auto& [a, b] : axis.edges)
    for (const auto& [inside, outside] : {std::pair{a, b}, std::pair{b, a}})
      if (wide(inside) && !wide(outside) && touches[narrow.find(outside)].size() >= 2) {
        const auto room = is_room.find(regions.find(inside));
        if (room != is_room.end() && !segment_free(axis.vertices[centre[room->first]], axis.vertices[outside]))
          room->second = false;
      }
  std::size_t collapsed = 0;
  for (const auto& [region, collapse] : is_room) collapsed += collapse;
  if (collapsed == 0) return 0;

  // Narrow pieces that touch one collapsed room and nothing else (the gaps around a table, a
  // closet) go with it.
  std::map<std::size_t, std::size_t> absorbed;  // narrow piece -> its room
  for (const auto& [piece, touched] : touches)
    if (touched.size() == 1)
      if (const auto room = is_room.find(touched.front()); room != is_room.end() && room->second)
        absorbed[piece] = room->first;
  auto room_of = [&](std::size_t v) -> std::size_t {
    if (!wide(v)) {
      const auto piece = absorbed.find(narrow.find(v));
      return piece == absorbed.end() ? n : piece->second;
    }
    const auto room = is_room.find(regions.find(v));
    return room != is_room.end() && room->second ? room->first : n;
  };
  std::vector<std::array<std::size_t, 2>> edges;
  edges.reserve(axis.edges.size());
  for (const auto& [a, b] : axis.edges) {
    const std::size_t room_a = room_of(a), room_b = room_of(b);
    if (room_a == n && room_b == n) {
      edges.push_back({a, b});
    } else if (room_a != n && room_b == n) {
      edges.push_back({centre[room_a], b});  // a door: joined to the room's node
    } else if (room_a == n && room_b != n) {
      edges.push_back({a, centre[room_b]});
    }  // inside a room: dropped
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  axis.edges = std::move(edges);
  return collapsed;
}

}  // namespace routegraph::importers::occupancy_detail
