#include "routegraph/model/edit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "routegraph/error.hpp"

// Every operation validates all of its preconditions first and only then mutates, so that a
// thrown ContractError leaves the graph exactly as it was.

namespace routegraph::model {
namespace {

std::string quoted(const std::string& id) { return "'" + id + "'"; }

void require_id(const std::string& id, const char* what) {
  if (id.empty()) throw ContractError(std::string(what) + " id must not be empty");
}

const Node& require_node(const Graph& graph, const std::string& id) {
  const Node* node = graph.find_node(id);
  if (!node) throw ContractError("no node " + quoted(id));
  return *node;
}

void require_free_node_id(const Graph& graph, const std::string& id) {
  require_id(id, "node");
  if (graph.find_node(id)) throw ContractError("node id " + quoted(id) + " is already used");
}

void require_free_corridor_id(const Graph& graph, const std::string& id) {
  require_id(id, "corridor");
  if (graph.find_corridor(id)) throw ContractError("corridor id " + quoted(id) + " is already used");
}

bool touches(const Corridor& corridor, const std::string& node_id) {
  return corridor.from == node_id || corridor.to == node_id;
}

// "<base>", else "<base>-2", "<base>-3", ... : the first id no corridor uses.
std::string unique_corridor_id(const Graph& graph, const std::string& base) {
  if (!graph.find_corridor(base)) return base;
  for (std::size_t suffix = 2;; ++suffix) {
    std::string candidate = base + "-" + std::to_string(suffix);
    if (!graph.find_corridor(candidate)) return candidate;
  }
}

// Moves the geometry end points that sit on node `node_id` to `position`.
void move_geometry_ends(Corridor& corridor, const std::string& node_id, const Vec2& position) {
  if (corridor.geometry.empty()) return;
  if (corridor.from == node_id) corridor.geometry.front() = position;
  if (corridor.to == node_id) corridor.geometry.back() = position;
}

// A polyline cut in two at `distance` metres along it (0 < distance < its length).
struct PolylineCut {
  Vec2 point{0.0, 0.0};
  std::vector<Vec2> first, second;  // both include the cut point
};

PolylineCut cut_polyline(const std::vector<Vec2>& polyline, double distance) {
  PolylineCut cut;
  double walked = 0.0;
  std::size_t i = 1;
  for (; i < polyline.size(); ++i) {
    const double segment = (polyline[i] - polyline[i - 1]).norm();
    if (walked + segment >= distance && segment > 0.0) {
      cut.point = polyline[i - 1] + (polyline[i] - polyline[i - 1]) * ((distance - walked) / segment);
      break;
    }
    walked += segment;
  }
  if (i == polyline.size()) {  // rounding put the cut past the last vertex: cut at the end
    i = polyline.size() - 1;
    cut.point = polyline.back();
  }
  cut.first.assign(polyline.begin(), polyline.begin() + static_cast<std::ptrdiff_t>(i));
  if (cut.first.back() != cut.point) cut.first.push_back(cut.point);
  cut.second.push_back(cut.point);
  const auto rest = polyline.begin() + static_cast<std::ptrdiff_t>(i);
  cut.second.insert(cut.second.end(), (*rest == cut.point) ? rest + 1 : rest, polyline.end());
  if (cut.second.size() < 2) cut.second.push_back(polyline.back());
  return cut;
}

// --- set: property values as text ---------------------------------------------------------

std::optional<std::string> text_or_none(const std::string& value) {
  return value.empty() ? std::nullopt : std::optional<std::string>(value);
}

std::optional<double> metres_or_none(const std::string& value, const std::string& what) {
  if (value.empty()) return std::nullopt;
  const double metres = parse_finite(value, what);
  if (!(metres > 0.0)) throw ValueError(what + ": '" + value + "' is not a positive number of metres");
  return metres;
}

// "LAT,LON[,ALT]" in degrees and metres; "" removes the origin.
std::optional<GeoOrigin> origin_or_none(const std::string& value) {
  if (value.empty()) return std::nullopt;
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t comma; (comma = value.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(value.substr(start, comma - start));
  fields.push_back(value.substr(start));
  if (fields.size() < 2 || fields.size() > 3) throw ValueError("origin: '" + value + "' is not LAT,LON[,ALT]");
  GeoOrigin origin{parse_finite(fields[0], "origin latitude"), parse_finite(fields[1], "origin longitude"),
                   fields.size() == 3 ? parse_finite(fields[2], "origin") : 0.0};
  if (std::abs(origin.lat) > 90.0 || std::abs(origin.lon) > 180.0)
    throw ValueError("origin: latitude must be in [-90, 90] and longitude in [-180, 180], not '" + value + "'");
  return origin;
}

}  // namespace

double parse_finite(const std::string& text, const std::string& what) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || text.empty() || !std::isfinite(value))
    throw ValueError(what + ": '" + text + "' is not a finite number");
  return value;
}

bool parse_flag(const std::string& text, const std::string& what) {
  if (text == "true" || text == "yes" || text == "1" || text == "on") return true;
  if (text == "false" || text == "no" || text == "0" || text == "off") return false;
  throw ValueError(what + ": '" + text + "' is not true or false");
}

std::string set_graph_property(Graph& graph, const std::string& property, const std::string& value) {
  if (property == "name") {
    graph.name = value;
  } else if (property == "origin") {
    graph.origin = origin_or_none(value);
  } else {
    throw ValueError("set: unknown graph property '" + property +
                     "' (graph: name, origin; element: set GRAPH ID PROPERTY VALUE)");
  }
  return "set graph " + property;
}

std::string set_element_property(Graph& graph, const std::string& id, const std::string& property,
                                 const std::string& value) {
  const bool node_property = property == "name" || property == "level";
  const bool corridor_property = property == "name" || property == "width" || property == "length" ||
                                 property == "oneway";
  if (!node_property && !corridor_property)
    throw ValueError("set: unknown property '" + property + "' (node: name, level; corridor: name, width, "
                     "length, oneway)");
  Node* node = node_property ? graph.find_node(id) : nullptr;
  Corridor* corridor = node ? nullptr : graph.find_corridor(id);
  if (node) {
    (property == "name" ? node->name : node->level) = text_or_none(value);
    return "set " + property + " of node " + id;
  }
  if (!corridor || !corridor_property) {
    const bool other_kind = graph.find_node(id) || graph.find_corridor(id);
    throw ContractError(other_kind ? quoted(id) + " has no property '" + property + "'"
                                   : "no node or corridor " + quoted(id));
  }
  // Parse before changing anything, so that a bad value leaves the corridor as it was.
  if (property == "name") corridor->name = text_or_none(value);
  else if (property == "width") corridor->width = metres_or_none(value, "width");
  else if (property == "length") corridor->measured_length = metres_or_none(value, "length");
  else corridor->oneway = parse_flag(value, "oneway");
  return "set " + property + " of corridor " + id;
}

void add_node(Graph& graph, Node node) {
  require_free_node_id(graph, node.id);
  graph.nodes.push_back(std::move(node));
}

std::string add_corridor(Graph& graph, Corridor corridor) {
  require_node(graph, corridor.from);
  require_node(graph, corridor.to);
  if (corridor.from == corridor.to)
    throw ContractError("corridor from " + quoted(corridor.from) + " to itself: self-loops are not allowed");
  if (corridor.id.empty())
    corridor.id = unique_corridor_id(graph, corridor.from + "-" + corridor.to);
  else
    require_free_corridor_id(graph, corridor.id);
  graph.corridors.push_back(std::move(corridor));
  return graph.corridors.back().id;
}

std::string add_corridor(Graph& graph, Corridor corridor, const std::vector<Vec2>& via) {
  const Node* from = graph.find_node(corridor.from);
  const Node* to = graph.find_node(corridor.to);
  if (!via.empty() && from && to) {  // missing nodes: add_corridor refuses, naming them
    corridor.geometry.assign(1, from->position);
    corridor.geometry.insert(corridor.geometry.end(), via.begin(), via.end());
    corridor.geometry.push_back(to->position);
  }
  return add_corridor(graph, std::move(corridor));
}

std::size_t remove_element(Graph& graph, const std::string& id) {
  if (graph.find_node(id)) {
    const auto removed = std::erase_if(graph.corridors, [&](const Corridor& c) { return touches(c, id); });
    std::erase_if(graph.nodes, [&](const Node& n) { return n.id == id; });
    return removed;
  }
  if (graph.find_corridor(id)) return std::erase_if(graph.corridors, [&](const Corridor& c) { return c.id == id; });
  throw ContractError("no node or corridor " + quoted(id));
}

void move_node(Graph& graph, const std::string& node_id, const Vec2& position) {
  require_node(graph, node_id);
  graph.find_node(node_id)->position = position;
  for (Corridor& corridor : graph.corridors) move_geometry_ends(corridor, node_id, position);
}

void rename_element(Graph& graph, const std::string& old_id, const std::string& new_id) {
  if (Node* node = graph.find_node(old_id)) {
    if (new_id == old_id) return;
    require_free_node_id(graph, new_id);
    node->id = new_id;
    for (Corridor& corridor : graph.corridors) {
      if (corridor.from == old_id) corridor.from = new_id;
      if (corridor.to == old_id) corridor.to = new_id;
    }
    return;
  }
  if (Corridor* corridor = graph.find_corridor(old_id)) {
    if (new_id == old_id) return;
    require_free_corridor_id(graph, new_id);
    corridor->id = new_id;
    return;
  }
  throw ContractError("no node or corridor " + quoted(old_id));
}

// `offset` is measured in the corridor's length as algorithms see it (corridor_length: the
// measured length if set); the cut lies at the same fraction of the polyline.
std::string split_corridor(Graph& graph, const std::string& corridor_id, double offset,
                           const std::string& new_node_id, const std::optional<std::string>& second_id) {
  const Corridor* original = graph.find_corridor(corridor_id);
  if (!original) throw ContractError("no corridor " + quoted(corridor_id));
  require_free_node_id(graph, new_node_id);
  const std::string second = second_id.value_or(corridor_id + "-2");
  require_free_corridor_id(graph, second);
  const std::vector<Vec2> polyline = corridor_polyline(graph, *original);
  const double geometric = polyline_length(polyline);
  const double length = original->measured_length.value_or(geometric);
  if (!std::isfinite(geometric) || !(geometric > 0.0) || !std::isfinite(length) || !(length > 0.0))
    throw ContractError("corridor " + quoted(corridor_id) + " has no usable length to split");
  if (!std::isfinite(offset) || !(offset > 0.0) || !(offset < length))
    throw ContractError("split offset " + std::to_string(offset) + " m is not inside corridor " +
                        quoted(corridor_id) + " (0 < offset < " + std::to_string(length) + ")");

  const double fraction = offset / length;
  PolylineCut cut = cut_polyline(polyline, fraction * geometric);

  Node middle;
  middle.id = new_node_id;
  middle.position = cut.point;
  const Node* from = graph.find_node(original->from);
  const Node* to = graph.find_node(original->to);
  if (from && to && from->level == to->level) middle.level = from->level;

  Corridor tail = *original;  // copies width, oneway, name, provenance
  tail.id = second;
  tail.from = new_node_id;
  Corridor head = *original;
  head.to = new_node_id;
  if (original->geometry.empty()) {
    head.geometry.clear();
    tail.geometry.clear();
  } else {
    head.geometry = std::move(cut.first);
    tail.geometry = std::move(cut.second);
  }
  if (original->measured_length) {
    head.measured_length = *original->measured_length * fraction;
    tail.measured_length = *original->measured_length - *head.measured_length;
  }

  // All checks passed: mutate. Reserve first so that no insertion can fail half-way.
  graph.nodes.reserve(graph.nodes.size() + 1);
  graph.corridors.reserve(graph.corridors.size() + 1);
  const auto position = std::find_if(graph.corridors.begin(), graph.corridors.end(),
                                     [&](const Corridor& c) { return c.id == corridor_id; });
  *position = std::move(head);
  graph.corridors.insert(position + 1, std::move(tail));
  graph.nodes.push_back(std::move(middle));
  return second;
}

std::size_t merge_nodes(Graph& graph, const std::string& keep_id, const std::string& remove_id) {
  const Vec2 keep_position = require_node(graph, keep_id).position;
  require_node(graph, remove_id);
  if (keep_id == remove_id) throw ContractError("cannot merge node " + quoted(keep_id) + " into itself");

  const auto becomes_loop = [&](const Corridor& c) {
    return (c.from == keep_id || c.from == remove_id) && (c.to == keep_id || c.to == remove_id);
  };
  const auto dropped = std::erase_if(graph.corridors, becomes_loop);
  for (Corridor& corridor : graph.corridors) {
    if (!touches(corridor, remove_id)) continue;
    move_geometry_ends(corridor, remove_id, keep_position);
    if (corridor.from == remove_id) corridor.from = keep_id;
    if (corridor.to == remove_id) corridor.to = keep_id;
  }
  std::erase_if(graph.nodes, [&](const Node& n) { return n.id == remove_id; });
  return dropped;
}

}  // namespace routegraph::model
