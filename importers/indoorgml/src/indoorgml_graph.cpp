// IndoorNetwork -> the graph as authored: States are nodes, Transitions corridors with their
// curves as geometry, reverse pairs merged, vertical links between levels; crossings noded
// per level only when asked (IndoorGmlOptions::node_crossings).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "common.hpp"
#include "routegraph/error.hpp"
#include "routegraph/geometry/intersect.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"
#include "routegraph/model/disjoint_sets.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::importers {
namespace {

using detail::Vec2;

constexpr double kLiftAlignment = 0.1;  // metres: States this close in the plan are one lift's landings
constexpr double kOnNode = 1e-7;        // metres: a crossing this close to a corridor end is at that node

std::optional<model::VerticalKind> kind_in(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  std::string lower = *text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("escalator") != std::string::npos) return model::VerticalKind::escalator;
  if (lower.find("elevator") != std::string::npos || lower.find("lift") != std::string::npos) return model::VerticalKind::lift;
  if (lower.find("stair") != std::string::npos) return model::VerticalKind::stairs;
  if (lower.find("ramp") != std::string::npos) return model::VerticalKind::ramp;
  return std::nullopt;
}

/// Splits corridors of one level where they cross (never across levels, never vertical
/// links); returns the nodes made.
std::size_t node_crossings_per_level(model::Graph& graph) {
  std::map<std::string, const model::Node*> nodes;
  for (const model::Node& n : graph.nodes) nodes.emplace(n.id, &n);
  std::map<std::string, std::vector<std::size_t>> by_level;  // "" : no level
  for (std::size_t i = 0; i < graph.corridors.size(); ++i) {
    const model::Corridor& c = graph.corridors[i];
    const auto& a = nodes.at(c.from)->level;
    const auto& b = nodes.at(c.to)->level;
    if (c.vertical || a != b) continue;
    by_level[a.value_or("")].push_back(i);
  }
  struct Split {
    std::string node;
    Vec2 point;
  };
  std::map<std::size_t, std::vector<Split>> splits;
  std::map<std::tuple<std::string, double, double>, std::string> made;
  std::vector<model::Node> added;
  for (const auto& [level, members] : by_level) {
    std::vector<geometry::TaggedPolyline> polylines;
    for (std::size_t i : members) polylines.push_back({i, model::corridor_polyline(graph, graph.corridors[i])});
    geometry::IntersectOptions options;
    options.endpoint_tolerance_m = 1e-9;
    for (const geometry::Crossing& crossing : geometry::intersect(polylines, options)) {
      std::optional<std::string> node;
      for (std::size_t tag : {crossing.tag_a, crossing.tag_b})
        for (const std::string* end : {&graph.corridors[tag].from, &graph.corridors[tag].to})
          if (!node && (nodes.at(*end)->position - crossing.point).norm() <= kOnNode) node = *end;
      if (!node) {
        auto [it, fresh] = made.try_emplace({level, crossing.point.x(), crossing.point.y()}, "");
        if (fresh) {
          it->second = "x" + std::to_string(made.size());
          added.push_back({it->second, std::nullopt, crossing.point, level.empty() ? std::nullopt : std::optional(level)});
        }
        node = it->second;
      }
      for (std::size_t tag : {crossing.tag_a, crossing.tag_b}) {
        const model::Corridor& c = graph.corridors[tag];
        if (*node == c.from || *node == c.to) continue;
        auto& list = splits[tag];
        if (std::none_of(list.begin(), list.end(), [&](const Split& s) { return s.node == *node; }))
          list.push_back({*node, crossing.point});
      }
    }
  }
  for (model::Node& n : added) graph.nodes.push_back(std::move(n));
  std::vector<model::Corridor> out;
  for (std::size_t i = 0; i < graph.corridors.size(); ++i) {
    const model::Corridor& c = graph.corridors[i];
    const auto it = splits.find(i);
    if (it == splits.end()) {
      out.push_back(c);
      continue;
    }
    // Arc position of each split point along the polyline (nearest point of a segment).
    const std::vector<Vec2> line = model::corridor_polyline(graph, c);
    struct Cut {
      double s;
      std::size_t segment;
      Split split;
    };
    std::vector<Cut> cuts;
    for (const Split& split : it->second) {
      const model::PolylinePoint nearest = model::nearest_on_polyline(split.point, line);
      cuts.push_back({nearest.offset, nearest.segment, split});
    }
    std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.s < b.s; });
    std::string start = c.from;
    std::vector<Vec2> points{line.front()};
    std::size_t next_vertex = 1, piece = 0;
    auto emit = [&](const std::string& end, const Vec2& end_point) {
      model::Corridor part = c;
      part.id = c.id + "/" + std::to_string(++piece);
      part.from = start;
      part.to = end;
      points.push_back(end_point);
      part.geometry = points.size() > 2 ? points : std::vector<Vec2>{};
      part.measured_length.reset();
      out.push_back(std::move(part));
      start = end;
      points = {end_point};
    };
    auto add = [&](const Vec2& p) {
      if ((p - points.back()).norm() > 1e-9) points.push_back(p);
    };
    for (const Cut& cut : cuts) {
      for (; next_vertex <= cut.segment; ++next_vertex) add(line[next_vertex]);
      if ((cut.split.point - points.back()).norm() <= 1e-9 && points.size() > 1) points.pop_back();
      emit(cut.split.node, cut.split.point);
    }
    for (; next_vertex + 1 < line.size(); ++next_vertex) add(line[next_vertex]);
    if ((line.back() - points.back()).norm() <= 1e-9 && points.size() > 1) points.pop_back();
    emit(c.to, line.back());
  }
  graph.corridors = std::move(out);
  return made.size();
}

}  // namespace

model::VerticalLink vertical_link_of(const IndoorNetwork& network, const IndoorTransition& transition, double plan_distance_m) {
  const IndoorState* ends[2] = {nullptr, nullptr};
  for (const IndoorState& s : network.states) {
    if (s.id == transition.from && !ends[0]) ends[0] = &s;
    if (s.id == transition.to && !ends[1]) ends[1] = &s;
  }
  const IndoorCell* cells[2] = {nullptr, nullptr};
  for (int k = 0; k < 2; ++k)
    if (ends[k] && ends[k]->duality)
      for (const IndoorCell& cell : network.cells)
        if (cell.id == *ends[k]->duality) {
          cells[k] = &cell;
          break;
        }
  // The dual cells' class, function, usage; their descriptions and names; then the States'.
  for (auto field : {&IndoorCell::cell_class, &IndoorCell::function, &IndoorCell::usage, &IndoorCell::description, &IndoorCell::name})
    for (const IndoorCell* cell : cells)
      if (cell)
        if (auto kind = kind_in(cell->*field)) return {*kind, cell->name.value_or("")};
  for (auto field : {&IndoorState::description, &IndoorState::name})
    for (const IndoorState* state : ends)
      if (state)
        if (auto kind = kind_in(state->*field)) return {*kind, ""};
  for (const auto* text : {&transition.description, &transition.name})
    if (auto kind = kind_in(*text)) return {*kind, ""};
  return {plan_distance_m <= kLiftAlignment ? model::VerticalKind::lift : model::VerticalKind::stairs, ""};
}

IndoorGmlGraph indoorgml_graph(const IndoorNetwork& network, const std::string& source, const IndoorGmlOptions& options) {
  detail::check_options(options);
  IndoorGmlGraph out;
  out.states = network.states.size();
  out.transitions = network.transitions.size();
  std::map<std::string, const IndoorState*> state_by_id;
  for (const IndoorState& s : network.states) state_by_id[s.id] = &s;
  const detail::Frame frame(network, source, options);
  const detail::LevelAssignment levels = detail::assign_levels(network, options);
  auto level_of = [&](const std::string& state) -> std::optional<std::string> {
    const auto it = levels.of_state.find(state);
    if (it == levels.of_state.end()) return std::nullopt;
    return it->second;
  };
  auto kept = [&](const std::string& state) { return !options.only_level || level_of(state) == options.only_level; };
  model::Graph& graph = out.graph;
  graph.origin = frame.origin();
  for (const model::Level& level : levels.levels)
    if (!options.only_level || level.id == *options.only_level) graph.levels.push_back(level);
  out.level_heights = levels.heights();

  const std::vector<detail::Passage> passages =
      detail::merge_reverse_pairs(network, options.merge_reverse_pairs, /*by_name=*/true, out.merged_reverse);
  // Nodes: every State, at its point, else at the end of a curve that reaches it.
  std::map<std::string, std::size_t> touching;
  std::map<std::string, Vec2> curve_end;
  for (const IndoorTransition& t : network.transitions) {
    ++touching[t.from], ++touching[t.to];
    if (!t.curve.empty()) {
      curve_end.try_emplace(t.from, frame.to_local(t.curve.front()));
      curve_end.try_emplace(t.to, frame.to_local(t.curve.back()));
    }
  }
  for (const IndoorState& s : network.states) {
    if (!kept(s.id)) continue;
    model::Node node;
    node.id = s.id;
    node.name = s.name;
    node.level = level_of(s.id);
    if (s.position) {
      node.position = frame.to_local(*s.position);
    } else if (auto it = curve_end.find(s.id); it != curve_end.end()) {
      node.position = it->second;
    } else {
      throw InputError(source, s.line, "State " + s.id, "no gml:Point and no Transition curve ending at it: no position");
    }
    if (!touching.count(s.id)) ++out.isolated_states;
    graph.nodes.push_back(std::move(node));
  }
  std::map<std::string, const model::Node*> node_by_id;
  for (const model::Node& n : graph.nodes) node_by_id.emplace(n.id, &n);

  // Corridors, one per passage.
  std::vector<std::size_t> vertical;  // corridor indices
  for (const detail::Passage& p : passages) {
    const IndoorTransition& t = *p.transition;
    if (!kept(t.from) || !kept(t.to)) continue;
    model::Corridor corridor;
    corridor.id = t.id;
    corridor.from = t.from;
    corridor.to = t.to;
    const IndoorState& a = *state_by_id.at(t.from);
    const IndoorState& b = *state_by_id.at(t.to);
    if (a.name && b.name) corridor.name = *a.name + " - " + *b.name;
    for (const std::string& id : p.ids) corridor.provenance.push_back("indoorgml:" + id);
    std::vector<double> z;
    std::vector<Vec2> points = detail::passage_points(t, state_by_id, frame, source, &z);
    // States without points sit where the curve ends: put the ends on the nodes.
    points.front() = node_by_id.at(t.from)->position;
    points.back() = node_by_id.at(t.to)->position;
    const auto la = level_of(t.from), lb = level_of(t.to);
    if (la && lb && *la != *lb) {
      const Vec2 plan = node_by_id.at(t.to)->position - node_by_id.at(t.from)->position;
      corridor.vertical = vertical_link_of(network, t, plan.norm());
      if (network.three_d) {
        double length = 0.0;
        for (std::size_t k = 0; k + 1 < points.size(); ++k)
          length += std::hypot((points[k + 1] - points[k]).norm(), z[k + 1] - z[k]);
        if (length > 0.0) corridor.measured_length = length;
      }
      vertical.push_back(graph.corridors.size());
    }
    // Consecutive repeats go (a lift's curve is one point in the plan); ends stay.
    std::vector<Vec2> kept_points{points.front()};
    for (std::size_t k = 1; k + 1 < points.size(); ++k)
      if ((points[k] - kept_points.back()).norm() > 1e-9) kept_points.push_back(points[k]);
    kept_points.push_back(points.back());
    if (kept_points.size() > 2) corridor.geometry = std::move(kept_points);
    graph.corridors.push_back(std::move(corridor));
  }
  if (graph.corridors.empty())
    throw InputError(source, options.only_level ? "no transition on level " + *options.only_level
                                                : std::string("no transitions in the navigation network"));
  out.vertical_links = vertical.size();

  // Shafts: links of one kind sharing a State are one lift or stair; unnamed ones get the
  // name of a named link of their group, else "<kind>-<k>".
  std::map<std::string, std::size_t> node_index;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) node_index.emplace(graph.nodes[i].id, i);
  model::DisjointSets groups(graph.nodes.size() * 4);  // (node, kind) pairs
  auto key = [&](const std::string& node, model::VerticalKind kind) { return node_index.at(node) * 4 + static_cast<std::size_t>(kind); };
  for (std::size_t i : vertical) {
    const model::Corridor& c = graph.corridors[i];
    groups.unite(key(c.from, c.vertical->kind), key(c.to, c.vertical->kind));
  }
  std::map<std::size_t, std::string> shaft_of;
  for (std::size_t i : vertical) {
    const model::Corridor& c = graph.corridors[i];
    if (!c.vertical->shaft.empty()) shaft_of.try_emplace(groups.find(key(c.from, c.vertical->kind)), c.vertical->shaft);
  }
  std::map<model::VerticalKind, std::size_t> unnamed;
  for (std::size_t i : vertical) {
    model::Corridor& c = graph.corridors[i];
    auto [it, fresh] = shaft_of.try_emplace(groups.find(key(c.from, c.vertical->kind)), "");
    if (fresh) it->second = std::string(model::to_string(c.vertical->kind)) + "-" + std::to_string(++unnamed[c.vertical->kind]);
    c.vertical->shaft = it->second;
  }

  if (options.node_crossings) out.crossings = node_crossings_per_level(graph);
  return out;
}

IndoorGmlGraph read_indoorgml_graph(const std::filesystem::path& path, const IndoorGmlOptions& options) {
  return indoorgml_graph(read_indoorgml_network(path), path.string(), options);
}

}  // namespace routegraph::importers
