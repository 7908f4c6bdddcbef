// Nav2 route server GeoJSON (nav2_route's GeoJsonGraphFileLoader): writer, lint and reader.
// Rules and their sources: docs/interop.md, "Nav2 route server".
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "common.hpp"

namespace routegraph::interop {
namespace {

using Json = nlohmann::ordered_json;
constexpr std::size_t kMaxIds = 65536;  // nav2_msgs/RouteEdge: uint16 edgeid; ids shared by nodes and edges

std::size_t bend_count(const detail::Indexed& indexed) {
  std::size_t bends = 0;
  for (const auto& line : indexed.polylines)
    if (line.size() > 2) bends += line.size() - 2;
  return bends;
}

std::size_t directed_edge_count(const model::Graph& graph, const detail::Indexed& indexed) {
  std::size_t edges = 0;
  for (std::size_t c = 0; c < graph.corridors.size(); ++c) {
    const std::size_t segments = indexed.polylines[c].empty() ? 0 : indexed.polylines[c].size() - 1;
    edges += segments * (graph.corridors[c].oneway ? 1 : 2);
  }
  return edges;
}

Json point(const model::Vec2& p, const std::string& frame, unsigned id, Json metadata) {
  Json properties{{"id", id}, {"frame", frame}};
  if (!metadata.empty()) properties["metadata"] = std::move(metadata);
  return Json{{"type", "Feature"},
              {"geometry", {{"type", "Point"}, {"coordinates", {p.x(), p.y()}}}},
              {"properties", std::move(properties)}};
}

}  // namespace

namespace detail {

std::vector<LintIssue> lint_nav2(const model::Graph& graph, const Nav2Options& options) {
  std::vector<LintIssue> issues;
  lint_common(graph, issues);
  if (options.frame.empty()) issues.push_back({"", "the frame is empty"});
  if (!(std::isfinite(options.turn_penalty_m) && options.turn_penalty_m >= 0.0))
    issues.push_back({"", "the turn penalty must be a finite number >= 0 metres"});
  if (!(options.speed_limit_percent >= 0.0 && options.speed_limit_percent <= 100.0))
    issues.push_back({"", "speed_limit is a percentage of the maximum speed: (0, 100]"});
  if (!issues.empty()) return issues;
  const Indexed indexed = index_graph(graph);
  const std::size_t ids = graph.nodes.size() + bend_count(indexed) + directed_edge_count(graph, indexed);
  if (ids > kMaxIds)
    issues.push_back({"", std::to_string(ids) + " ids needed (nodes, bends and directed edges share one id space); "
                           "Nav2's route messages carry uint16 ids, at most 65536"});
  return issues;
}

/// Every number under a `metadata` key is a float: nav2_route stores JSON integers as int or
/// unsigned and its plugins (getValue<float>) then fail on them.
void lint_nav2_document(const Json& document, std::vector<LintIssue>& issues) {
  const std::function<void(const Json&, const std::string&)> walk = [&](const Json& value, const std::string& where) {
    if (value.is_number_integer()) issues.push_back({where, "metadata number is an integer literal; Nav2 reads floats"});
    if (value.is_structured())
      for (const auto& [key, item] : value.items()) walk(item, where + "." + key);
  };
  for (const Json& feature : document["features"])
    if (feature["properties"].contains("metadata"))
      walk(feature["properties"]["metadata"], "feature " + feature["properties"]["id"].dump() + " metadata");
}

std::string write_nav2(const model::Graph& graph, const Nav2Options& options) {
  const Indexed indexed = index_graph(graph);
  std::vector<std::size_t> degree(graph.nodes.size(), 0);
  for (const model::Corridor& corridor : graph.corridors) {
    ++degree[indexed.node_index(corridor.from)];
    ++degree[indexed.node_index(corridor.to)];
  }
  Json features = Json::array();
  unsigned next_id = 0;
  for (const model::Node& node : graph.nodes) {
    Json metadata{{"routegraph_id", node.id}};
    if (node.name) metadata["name"] = *node.name;
    if (node.level) {
      metadata["level"] = *node.level;
      const double elevation = elevation_of(graph, *node.level);
      if (std::isfinite(elevation)) metadata["elevation"] = elevation;
    }
    features.push_back(point(node.position, options.frame, next_id++, std::move(metadata)));
  }
  // Bends: Nav2 ignores edge geometry, so every interior point of a polyline is a node.
  std::vector<std::vector<unsigned>> chain_ids(graph.corridors.size());
  for (std::size_t c = 0; c < graph.corridors.size(); ++c) {
    const model::Corridor& corridor = graph.corridors[c];
    const auto& line = indexed.polylines[c];
    std::vector<unsigned>& ids = chain_ids[c];
    ids.push_back(static_cast<unsigned>(indexed.node_index(corridor.from)));
    for (std::size_t k = 1; k + 1 < line.size(); ++k) {
      ids.push_back(next_id);
      features.push_back(point(line[k], options.frame, next_id++, Json{{"routegraph_bend_of", corridor.id}}));
    }
    ids.push_back(static_cast<unsigned>(indexed.node_index(corridor.to)));
  }
  const auto edge = [&](const model::Corridor& corridor, const model::Vec2& a, const model::Vec2& b, unsigned start,
                        unsigned end, double length, bool leaves_junction) {
    Json metadata{{"routegraph_corridor", corridor.id}};
    if (corridor.width) metadata["width"] = *corridor.width;
    if (options.speed_limit_percent > 0.0) metadata["speed_limit"] = options.speed_limit_percent;
    if (corridor.measured_length) metadata["routegraph_measured_length"] = *corridor.measured_length;
    if (corridor.name) metadata["name"] = *corridor.name;
    if (corridor.vertical) {
      metadata["vertical"] = model::to_string(corridor.vertical->kind);
      if (!corridor.vertical->shaft.empty()) metadata["shaft"] = corridor.vertical->shaft;
    }
    const double cost = length + (leaves_junction ? options.turn_penalty_m : 0.0);
    Json properties{{"id", next_id++}, {"startid", start}, {"endid", end}, {"cost", cost},
                    {"overridable", true}, {"metadata", std::move(metadata)}};
    features.push_back(Json{{"type", "Feature"},
                            {"geometry", {{"type", "MultiLineString"},
                                          {"coordinates", Json::array({Json::array({{a.x(), a.y()}, {b.x(), b.y()}})})}}},
                            {"properties", std::move(properties)}});
  };
  for (std::size_t c = 0; c < graph.corridors.size(); ++c) {
    const model::Corridor& corridor = graph.corridors[c];
    const auto& line = indexed.polylines[c];
    const auto& ids = chain_ids[c];
    // The cost is the corridor's length (a measured one, a lift's travel) shared by its segments
    // in proportion to their plan length (equally if it has none).
    const double plan = model::polyline_length(line), length = model::corridor_length(indexed.nodes, corridor);
    const auto share = [&, plan, length, segments = line.size() - 1](const model::Vec2& a, const model::Vec2& b) {
      return plan > 0.0 ? (b - a).norm() * length / plan : length / static_cast<double>(segments);
    };
    const bool from_junction = degree[ids.front()] >= 3, to_junction = degree[ids.back()] >= 3;
    for (std::size_t k = 0; k + 1 < line.size(); ++k)
      edge(corridor, line[k], line[k + 1], ids[k], ids[k + 1], share(line[k], line[k + 1]), k == 0 && from_junction);
    if (!corridor.oneway)
      for (std::size_t k = line.size() - 1; k > 0; --k)
        edge(corridor, line[k], line[k - 1], ids[k], ids[k - 1], share(line[k], line[k - 1]), k == line.size() - 1 && to_junction);
  }
  Json document{{"type", "FeatureCollection"}, {"name", graph.name}};
  if (graph.origin)
    document["routegraph_origin"] = {{"lat", graph.origin->lat}, {"lon", graph.origin->lon}, {"alt", graph.origin->alt}};
  if (!graph.levels.empty()) {
    Json levels = Json::array();
    for (const model::Level& level : graph.levels) {
      Json entry{{"id", level.id}};
      if (level.elevation) entry["elevation"] = *level.elevation;
      if (level.name) entry["name"] = *level.name;
      levels.push_back(std::move(entry));
    }
    document["routegraph_levels"] = std::move(levels);
  }
  document["features"] = std::move(features);
  std::vector<LintIssue> issues;
  lint_nav2_document(document, issues);
  throw_if_issues(Target::nav2, issues);
  return document.dump(2) + "\n";
}

}  // namespace detail

// --- reader -------------------------------------------------------------------------------------

namespace {

struct Nav2Node {
  unsigned id = 0;
  model::Vec2 position{0.0, 0.0};
  Json metadata = Json::object();
  std::string feature;  // for messages
};

struct Nav2Edge {
  unsigned id = 0, start = 0, end = 0;
  double cost = 0.0;
  Json metadata = Json::object();
  bool used = false;
};

class Nav2Reader {
 public:
  Nav2Reader(std::string_view text, std::string source) : source_(std::move(source)) {
    try {
      document_ = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
      throw InputError(source_, "invalid JSON: " + std::string(e.what()));
    }
    if (!document_.is_object() || !document_.contains("features") || !document_["features"].is_array())
      throw InputError(source_, "not a Nav2 route graph: no \"features\" array");
  }

  model::Graph read() {
    std::size_t index = 0;
    for (const Json& feature : document_["features"]) read_feature(feature, index++);
    model::Graph graph;
    if (document_.contains("name") && document_["name"].is_string()) graph.name = document_["name"];
    read_header(graph);
    const bool ours = std::any_of(nodes_.begin(), nodes_.end(), [](const Nav2Node& n) { return n.metadata.contains("routegraph_id"); });
    for (const Nav2Node& node : nodes_) {
      if (ours && !node.metadata.contains("routegraph_id")) continue;  // a bend
      model::Node out;
      out.id = ours ? text_of(node.metadata, "routegraph_id", node.feature) : "n" + std::to_string(node.id);
      out.position = node.position;
      if (node.metadata.contains("name")) out.name = text_of(node.metadata, "name", node.feature);
      if (node.metadata.contains("level")) {
        out.level = text_of(node.metadata, "level", node.feature);
        if (!graph.find_level(*out.level)) {
          model::Level level{*out.level, std::nullopt, std::nullopt};
          if (node.metadata.contains("elevation") && node.metadata["elevation"].is_number())
            level.elevation = node.metadata["elevation"].get<double>();
          graph.levels.push_back(level);
        }
      }
      real_[node.id] = out.id;
      graph.nodes.push_back(std::move(out));
    }
    if (ours) read_our_corridors(graph);
    else read_foreign_corridors(graph);
    return graph;
  }

 private:
  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw InputError(source_, std::nullopt, element, message);
  }

  std::string text_of(const Json& object, const char* key, const std::string& element) const {
    if (!object[key].is_string()) fail(element, std::string("metadata \"") + key + "\" is not a string");
    return object[key].get<std::string>();
  }

  unsigned id_of(const Json& properties, const char* key, const std::string& element) const {
    if (!properties.contains(key)) fail(element, std::string("missing property \"") + key + "\"");
    if (!properties[key].is_number_unsigned()) fail(element, std::string("property \"") + key + "\" is not an unsigned integer");
    return properties[key].get<unsigned>();
  }

  void read_feature(const Json& feature, std::size_t index) {
    const std::string element = "feature #" + std::to_string(index);
    if (!feature.is_object() || !feature.contains("geometry") || !feature["geometry"].is_object() ||
        !feature["geometry"].contains("type"))
      fail(element, "no geometry type");
    if (!feature.contains("properties") || !feature["properties"].is_object()) fail(element, "no properties");
    const Json& properties = feature["properties"];
    const Json& geometry = feature["geometry"];
    const std::string type = geometry["type"].is_string() ? geometry["type"].get<std::string>() : "";
    Json metadata = properties.contains("metadata") && properties["metadata"].is_object() ? properties["metadata"] : Json::object();
    if (type == "Point") {
      Nav2Node node;
      node.id = id_of(properties, "id", element);
      node.feature = element + " (node " + std::to_string(node.id) + ")";
      const Json& c = geometry.contains("coordinates") ? geometry["coordinates"] : Json();
      if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number())
        fail(node.feature, "coordinates are not two numbers");
      node.position = {c[0].get<double>(), c[1].get<double>()};
      node.metadata = std::move(metadata);
      if (!node_by_id_.emplace(node.id, nodes_.size()).second) fail(node.feature, "duplicate node id");
      nodes_.push_back(std::move(node));
    } else if (type == "LineString" || type == "MultiLineString") {
      Nav2Edge edge;
      edge.id = id_of(properties, "id", element);
      const std::string where = element + " (edge " + std::to_string(edge.id) + ")";
      edge.start = id_of(properties, "startid", where);
      edge.end = id_of(properties, "endid", where);
      if (!node_by_id_.count(edge.start)) fail(where, "startid " + std::to_string(edge.start) + " is not a node");
      if (!node_by_id_.count(edge.end)) fail(where, "endid " + std::to_string(edge.end) + " is not a node");
      edge.cost = properties.contains("cost") && properties["cost"].is_number() ? properties["cost"].get<double>() : 0.0;
      edge.metadata = std::move(metadata);
      edges_.push_back(std::move(edge));
    }  // other geometry types: not part of the graph (nav2_route skips them too)
  }

  void read_header(model::Graph& graph) const {
    if (document_.contains("routegraph_origin")) {
      const Json& o = document_["routegraph_origin"];
      if (o.is_object() && o.value("lat", Json()).is_number() && o.value("lon", Json()).is_number()) {
        graph.origin = model::GeoOrigin{o["lat"].get<double>(), o["lon"].get<double>(),
                                        o.value("alt", Json(0.0)).is_number() ? o.value("alt", 0.0) : 0.0};
      }
    }
    if (document_.contains("routegraph_levels") && document_["routegraph_levels"].is_array())
      for (const Json& l : document_["routegraph_levels"]) {
        if (!l.is_object() || !l.value("id", Json()).is_string()) fail("routegraph_levels", "a level without a string id");
        model::Level level{l["id"].get<std::string>(), std::nullopt, std::nullopt};
        if (l.value("elevation", Json()).is_number()) level.elevation = l["elevation"].get<double>();
        if (l.value("name", Json()).is_string()) level.name = l["name"].get<std::string>();
        graph.levels.push_back(std::move(level));
      }
  }

  void apply_metadata(model::Corridor& corridor, const Json& m) const {
    if (m.value("width", Json()).is_number()) corridor.width = m["width"].get<double>();
    if (m.value("routegraph_measured_length", Json()).is_number())
      corridor.measured_length = m["routegraph_measured_length"].get<double>();
    if (m.value("name", Json()).is_string()) corridor.name = m["name"].get<std::string>();
    if (m.value("vertical", Json()).is_string())
      if (const auto kind = model::parse_vertical_kind(m["vertical"].get<std::string>()))
        corridor.vertical = model::VerticalLink{*kind, m.value("shaft", std::string())};
  }

  // Corridors of a file this writer made: the edges of one routegraph_corridor form a chain
  // from a RouteGraph node through its bends to a RouteGraph node (forward edges come first).
  void read_our_corridors(model::Graph& graph) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::size_t>> groups;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const Json& m = edges_[e].metadata;
      if (!m.value("routegraph_corridor", Json()).is_string())
        fail("edge " + std::to_string(edges_[e].id), "metadata \"routegraph_corridor\" missing in a RouteGraph export");
      const std::string id = m["routegraph_corridor"];
      if (!groups.count(id)) order.push_back(id);
      groups[id].push_back(e);
    }
    for (const std::string& id : order) {
      const std::vector<std::size_t>& group = groups[id];
      const Nav2Edge& first = edges_[group.front()];
      if (!real_.count(first.start)) fail("edge " + std::to_string(first.id), "corridor '" + id + "' does not start at a node");
      model::Corridor corridor;
      corridor.id = id;
      corridor.from = real_.at(first.start);
      std::vector<model::Vec2> line{position(first.start)};
      unsigned previous = first.start, current = first.start;
      std::size_t segments = 0;
      do {
        const auto next = std::find_if(group.begin(), group.end(), [&](std::size_t e) {
          return !edges_[e].used && edges_[e].start == current && (segments == 0 || edges_[e].end != previous);
        });
        if (next == group.end()) fail("corridor '" + id + "'", "its edges do not form a chain between two nodes");
        edges_[*next].used = true;
        previous = current;
        current = edges_[*next].end;
        line.push_back(position(current));
        ++segments;
      } while (!real_.count(current));
      corridor.to = real_.at(current);
      corridor.oneway = group.size() < 2 * segments;
      if (line.size() > 2) corridor.geometry = line;
      apply_metadata(corridor, first.metadata);
      graph.corridors.push_back(std::move(corridor));
    }
  }

  // Any other Nav2 graph: one corridor per edge, two opposite edges of equal cost as one.
  void read_foreign_corridors(model::Graph& graph) {
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      Nav2Edge& edge = edges_[e];
      if (edge.used) continue;
      edge.used = true;
      model::Corridor corridor;
      corridor.id = "e" + std::to_string(edge.id);
      corridor.from = real_.at(edge.start);
      corridor.to = real_.at(edge.end);
      const auto reverse = std::find_if(edges_.begin() + static_cast<std::ptrdiff_t>(e) + 1, edges_.end(), [&](const Nav2Edge& r) {
        return !r.used && r.start == edge.end && r.end == edge.start && std::abs(r.cost - edge.cost) <= 1e-9 * (1.0 + edge.cost);
      });
      if (reverse != edges_.end()) reverse->used = true;
      corridor.oneway = reverse == edges_.end();
      apply_metadata(corridor, edge.metadata);
      graph.corridors.push_back(std::move(corridor));
    }
  }

  model::Vec2 position(unsigned id) const { return nodes_[node_by_id_.at(id)].position; }

  std::string source_;
  Json document_;
  std::vector<Nav2Node> nodes_;
  std::map<unsigned, std::size_t> node_by_id_;
  std::vector<Nav2Edge> edges_;
  std::map<unsigned, std::string> real_;  // Nav2 id -> RouteGraph node id
};

}  // namespace

model::Graph read_nav2(std::string_view text, const std::string& source) { return Nav2Reader(text, source).read(); }

}  // namespace routegraph::interop
