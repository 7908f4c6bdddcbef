// OSMnx GraphML (osmnx.io.load_graphml) and networkx node-link JSON (networkx.node_link_graph).
// Rules and their sources: docs/interop.md, "OSMnx / networkx".
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "routegraph/geo/local_frame.hpp"

namespace routegraph::interop::detail {
namespace {

/// Where the graph's points go: UTM of the origin's zone, or the local frame.
class Projection {
 public:
  Projection(const model::Graph& graph, bool utm) {
    if (utm && graph.origin) {
      frame_.emplace(*graph.origin);
      const geo::UtmPoint o = geo::to_utm(graph.origin->lat, graph.origin->lon);
      zone_ = o.zone;
      north_ = o.north;
    }
  }
  bool utm() const { return frame_.has_value(); }
  int zone() const { return zone_; }
  std::string crs() const {
    if (!utm()) return "local metric frame";
    return "epsg:" + std::to_string((north_ ? 32600 : 32700) + zone_);
  }
  /// UTM easting/northing (or the local point); the zone of the point in `zone_out`.
  model::Vec2 project(const model::Vec2& local, int* zone_out = nullptr) const {
    if (!utm()) return local;
    const geo::GeoPoint g = frame_->to_geo(local);
    const geo::UtmPoint u = geo::to_utm(g.lat, g.lon);
    if (zone_out) *zone_out = u.zone;
    return {u.easting, u.northing};
  }

 private:
  std::optional<geo::LocalFrame> frame_;
  int zone_ = 0;
  bool north_ = true;
};

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') out += ' ';
        else out += ch;
    }
  }
  return out;
}

std::string wkt(const std::vector<model::Vec2>& points) {
  std::string out = "LINESTRING (";
  for (std::size_t i = 0; i < points.size(); ++i)
    out += (i ? ", " : "") + number_text(points[i].x()) + " " + number_text(points[i].y());
  return out + ")";
}

/// One directed edge of the MultiDiGraph both formats write: a two-way corridor is two edges
/// (the second `reversed`), as OSMnx makes them from a two-way way.
struct DirectedEdge {
  std::size_t u = 0, v = 0, corridor = 0;
  bool reversed = false;
};

std::vector<DirectedEdge> directed_edges(const model::Graph& graph, const Indexed& indexed) {
  std::vector<DirectedEdge> edges;
  for (std::size_t c = 0; c < graph.corridors.size(); ++c) {
    const auto u = indexed.node_index(graph.corridors[c].from), v = indexed.node_index(graph.corridors[c].to);
    edges.push_back({u, v, c, false});
    if (!graph.corridors[c].oneway) edges.push_back({v, u, c, true});
  }
  return edges;
}

}  // namespace

std::vector<LintIssue> lint_graphml(const model::Graph& graph, const GraphmlOptions& options) {
  std::vector<LintIssue> issues;
  lint_common(graph, issues);
  if (!issues.empty() || !options.utm) return issues;
  if (!graph.origin) {
    issues.push_back({"", "no origin: the projected CRS (UTM) needs one (routegraph set GRAPH origin LAT,LON, or --local)"});
    return issues;
  }
  const Projection projection(graph, true);
  for (const model::Node& node : graph.nodes) {
    int zone = 0;
    projection.project(node.position, &zone);
    if (zone != projection.zone()) {
      issues.push_back({"node '" + node.id + "'", "lies in UTM zone " + std::to_string(zone) + ", not the origin's zone " +
                                                      std::to_string(projection.zone()) + " (use --local)"});
      break;
    }
  }
  return issues;
}

std::string write_graphml(const model::Graph& graph, const GraphmlOptions& options) {
  const Indexed indexed = index_graph(graph);
  const Projection projection(graph, options.utm);
  std::ostringstream out;
  out << "<?xml version='1.0' encoding='utf-8'?>\n"
         "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
         "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
         "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n";
  // Every key is a string, as OSMnx's save_graphml writes them; load_graphml converts by name.
  const std::vector<std::pair<std::string, std::string>> keys{
      {"graph", "crs"},        {"graph", "name"},     {"graph", "simplified"}, {"node", "y"},
      {"node", "x"},           {"node", "osmid"},     {"node", "routegraph_id"}, {"node", "name"},
      {"node", "level"},       {"node", "elevation"}, {"node", "street_count"}, {"edge", "osmid"},
      {"edge", "routegraph_id"}, {"edge", "oneway"},  {"edge", "reversed"},    {"edge", "length"},
      {"edge", "width"},       {"edge", "name"},      {"edge", "vertical"},    {"edge", "shaft"},
      {"edge", "geometry"}};
  std::map<std::string, std::string> key_id;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string id = "d" + std::to_string(k);
    key_id[keys[k].first + "/" + keys[k].second] = id;
    out << "  <key id=\"" << id << "\" for=\"" << keys[k].first << "\" attr.name=\"" << keys[k].second
        << "\" attr.type=\"string\" />\n";
  }
  const auto data = [&](const std::string& for_what, const std::string& name, const std::string& value) {
    return "      <data key=\"" + key_id.at(for_what + "/" + name) + "\">" + xml_escaped(value) + "</data>\n";
  };
  out << "  <graph edgedefault=\"directed\">\n";
  out << data("graph", "crs", projection.crs()) << data("graph", "name", graph.name) << data("graph", "simplified", "True");
  std::vector<std::size_t> degree(graph.nodes.size(), 0);
  for (const model::Corridor& corridor : graph.corridors) {
    ++degree[indexed.node_index(corridor.from)];
    ++degree[indexed.node_index(corridor.to)];
  }
  for (std::size_t n = 0; n < graph.nodes.size(); ++n) {
    const model::Node& node = graph.nodes[n];
    const model::Vec2 p = projection.project(node.position);
    out << "    <node id=\"" << n << "\">\n"
        << data("node", "y", number_text(p.y())) << data("node", "x", number_text(p.x()))
        << data("node", "osmid", std::to_string(n)) << data("node", "routegraph_id", node.id)
        << data("node", "street_count", std::to_string(degree[n]));
    if (node.name) out << data("node", "name", *node.name);
    if (node.level) {
      out << data("node", "level", *node.level);
      const double elevation = elevation_of(graph, *node.level);
      if (std::isfinite(elevation)) out << data("node", "elevation", number_text(elevation));
    }
    out << "    </node>\n";
  }
  std::size_t id = 0;
  for (const DirectedEdge& e : directed_edges(graph, indexed)) {
    const model::Corridor& corridor = graph.corridors[e.corridor];
    std::vector<model::Vec2> line;
    for (const model::Vec2& p : indexed.polylines[e.corridor]) line.push_back(projection.project(p));
    if (e.reversed) std::reverse(line.begin(), line.end());
    out << "    <edge source=\"" << e.u << "\" target=\"" << e.v << "\" id=\"" << id++ << "\">\n"
        << data("edge", "osmid", std::to_string(e.corridor)) << data("edge", "routegraph_id", corridor.id)
        << data("edge", "oneway", corridor.oneway ? "True" : "False") << data("edge", "reversed", e.reversed ? "True" : "False")
        << data("edge", "length", number_text(model::corridor_length(indexed.nodes, corridor)));
    if (corridor.width) out << data("edge", "width", number_text(*corridor.width));
    if (corridor.name) out << data("edge", "name", *corridor.name);
    if (corridor.vertical) {
      out << data("edge", "vertical", model::to_string(corridor.vertical->kind));
      if (!corridor.vertical->shaft.empty()) out << data("edge", "shaft", corridor.vertical->shaft);
    }
    out << data("edge", "geometry", wkt(line)) << "    </edge>\n";
  }
  out << "  </graph>\n</graphml>\n";
  return out.str();
}

std::string write_node_link(const model::Graph& graph) {
  using Json = nlohmann::ordered_json;
  const Indexed indexed = index_graph(graph);
  Json nodes = Json::array();
  for (const model::Node& node : graph.nodes) {
    Json n{{"id", node.id}, {"x", node.position.x()}, {"y", node.position.y()}};
    if (node.name) n["name"] = *node.name;
    if (node.level) {
      n["level"] = *node.level;
      const double elevation = elevation_of(graph, *node.level);
      if (std::isfinite(elevation)) n["elevation"] = elevation;
    }
    nodes.push_back(std::move(n));
  }
  Json links = Json::array();
  std::size_t key = 0;  // unique, so that parallel corridors stay apart in the MultiDiGraph
  for (const DirectedEdge& e : directed_edges(graph, indexed)) {
    const model::Corridor& corridor = graph.corridors[e.corridor];
    Json link{{"source", graph.nodes[e.u].id}, {"target", graph.nodes[e.v].id}, {"key", key++},
              {"routegraph_id", corridor.id}, {"oneway", corridor.oneway}, {"reversed", e.reversed},
              {"length", model::corridor_length(indexed.nodes, corridor)}};
    if (corridor.width) link["width"] = *corridor.width;
    if (corridor.name) link["name"] = *corridor.name;
    if (corridor.vertical) {
      link["vertical"] = model::to_string(corridor.vertical->kind);
      link["shaft"] = corridor.vertical->shaft;
    }
    Json coordinates = Json::array();
    auto line = indexed.polylines[e.corridor];
    if (e.reversed) std::reverse(line.begin(), line.end());
    for (const model::Vec2& p : line) coordinates.push_back({p.x(), p.y()});
    link["geometry"] = std::move(coordinates);
    links.push_back(std::move(link));
  }
  Json graph_attributes{{"name", graph.name}, {"frame", "local metric frame (metres, x east, y north)"}};
  if (graph.origin) graph_attributes["origin"] = {{"lat", graph.origin->lat}, {"lon", graph.origin->lon}};
  // networkx < 3.4 reads "links", >= 3.4 "edges": both, with the same content.
  Json document{{"directed", true}, {"multigraph", true}, {"graph", std::move(graph_attributes)},
                {"nodes", std::move(nodes)}, {"edges", links}, {"links", links}};
  return document.dump(1) + "\n";
}

}  // namespace routegraph::interop::detail
