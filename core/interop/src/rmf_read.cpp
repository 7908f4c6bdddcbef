// Open-RMF nav graph YAML -> graph (read_rmf_nav_graph), read with yaml-cpp as the fleet
// adapter's parse_graph reads it (docs/dependencies.md says why yaml-cpp).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "common.hpp"

namespace routegraph::interop {
namespace {

struct RmfVertex {
  std::string level;
  std::size_t index = 0;
  model::Vec2 position{0.0, 0.0};
  std::string name, lift, lift_corridor;
  std::string id;      ///< node id when it is a node
  bool bend = false;
};

struct RmfLane {
  std::size_t from = 0, to = 0;  ///< indices into the reader's vertex list
  std::string corridor;          ///< `corridor` option ("" if none)
  std::optional<double> width;
  bool used = false;
};

class RmfReader {
 public:
  RmfReader(std::string_view text, std::string source) : source_(std::move(source)) {
    try {
      root_ = YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      throw InputError(source_, e.mark.line + 1, "", "YAML: " + e.msg);
    }
  }

  model::Graph read() {
    try {
      return read_graph();
    } catch (const YAML::Exception& e) {
      throw InputError(source_, e.mark.is_null() ? std::nullopt : std::optional<int>(e.mark.line + 1), "",
                       "unexpected YAML value: " + e.msg);
    }
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& element, const std::string& message) const {
    const YAML::Mark mark = node.Mark();
    throw InputError(source_, mark.is_null() ? std::nullopt : std::optional<int>(mark.line + 1), element, message);
  }

  double number(const YAML::Node& node, const std::string& element) const {
    if (!node || !node.IsScalar()) fail(node, element, "expected a number");
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, element, "'" + node.Scalar() + "' is not a number");
    }
  }

  static std::string text(const YAML::Node& options, const char* key) {
    if (!options || !options.IsMap() || !options[key] || !options[key].IsScalar()) return "";
    return options[key].as<std::string>();
  }

  model::Graph read_graph() {
    model::Graph graph;
    if (root_.IsMap() && root_["building_name"] && root_["building_name"].IsScalar())
      graph.name = root_["building_name"].as<std::string>();
    const YAML::Node levels = root_.IsMap() ? root_["levels"] : YAML::Node();
    if (!levels) throw InputError(source_, "not an RMF nav graph: the [levels] key is missing");
    if (!levels.IsMap()) fail(levels, "levels", "the [levels] key does not point to a map");
    for (const auto& entry : levels) read_level(graph, entry.first.as<std::string>(), entry.second);
    classify_vertices();
    std::set<std::string> ids;
    for (RmfVertex& v : vertices_) {
      if (v.bend) continue;
      if (!ids.insert(v.id).second) throw InputError(source_, std::nullopt, "vertex '" + v.id + "'", "duplicated waypoint name");
      graph.nodes.push_back(model::Node{v.id, std::nullopt, v.position, v.level});
    }
    read_corridors(graph);
    read_lifts(graph);
    return graph;
  }

  void read_level(model::Graph& graph, const std::string& id, const YAML::Node& level) {
    if (!level.IsMap()) fail(level, "level '" + id + "'", "expected a map with vertices and lanes");
    model::Level out{id, std::nullopt, std::nullopt};
    if (level["elevation"]) out.elevation = number(level["elevation"], "level '" + id + "' elevation");
    graph.levels.push_back(out);
    const std::size_t first = vertices_.size();
    if (const YAML::Node vertices = level["vertices"]) {
      if (!vertices.IsSequence()) fail(vertices, "level '" + id + "'", "vertices is not a list");
      for (std::size_t i = 0; i < vertices.size(); ++i) {
        const YAML::Node v = vertices[i];
        const std::string element = "level '" + id + "' vertex " + std::to_string(i);
        if (!v.IsSequence() || v.size() < 2) fail(v, element, "expected [x, y, {options}]");
        RmfVertex vertex;
        vertex.level = id;
        vertex.index = i;
        vertex.position = {number(v[0], element + " x"), number(v[1], element + " y")};
        if (v.size() > 2) {
          vertex.name = text(v[2], "name");
          vertex.lift = text(v[2], "lift");
          vertex.lift_corridor = text(v[2], "routegraph_lift_corridor");
        }
        vertices_.push_back(std::move(vertex));
      }
    }
    if (const YAML::Node lanes = level["lanes"]) {
      if (!lanes.IsSequence()) fail(lanes, "level '" + id + "'", "lanes is not a list");
      const std::size_t count = vertices_.size() - first;
      for (std::size_t k = 0; k < lanes.size(); ++k) {
        const YAML::Node l = lanes[k];
        const std::string element = "level '" + id + "' lane " + std::to_string(k);
        if (!l.IsSequence() || l.size() < 2) fail(l, element, "expected [from, to, {options}]");
        const double a = number(l[0], element), b = number(l[1], element);
        if (!(a >= 0 && b >= 0 && a < static_cast<double>(count) && b < static_cast<double>(count) &&
              a == std::floor(a) && b == std::floor(b)))
          fail(l, element, "vertex index out of range (the level has " + std::to_string(count) + " vertices)");
        RmfLane lane;
        lane.from = first + static_cast<std::size_t>(a);
        lane.to = first + static_cast<std::size_t>(b);
        if (l.size() > 2) {
          lane.corridor = text(l[2], "corridor");
          if (l[2].IsMap() && l[2]["width"]) lane.width = number(l[2]["width"], element + " width");
        }
        lanes_.push_back(std::move(lane));
      }
    }
  }

  // A vertex without a name whose lanes all belong to one `corridor` is a bend of it.
  void classify_vertices() {
    std::vector<std::set<std::string>> corridors(vertices_.size());
    std::vector<bool> plain(vertices_.size(), false);
    for (const RmfLane& lane : lanes_)
      for (const std::size_t v : {lane.from, lane.to}) {
        if (lane.corridor.empty()) plain[v] = true;
        else corridors[v].insert(lane.corridor);
      }
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      RmfVertex& vertex = vertices_[v];
      vertex.bend = vertex.name.empty() && vertex.lift.empty() && !plain[v] && corridors[v].size() == 1;
      vertex.id = vertex.name.empty() ? vertex.level + "-v" + std::to_string(vertex.index) : vertex.name;
    }
  }

  void read_corridors(model::Graph& graph) {
    std::vector<std::pair<std::string, std::string>> order;  // (level, corridor)
    std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> groups;
    for (std::size_t k = 0; k < lanes_.size(); ++k) {
      if (lanes_[k].corridor.empty()) continue;
      const auto key = std::make_pair(vertices_[lanes_[k].from].level, lanes_[k].corridor);
      if (!groups.count(key)) order.push_back(key);
      groups[key].push_back(k);
    }
    for (const auto& key : order) {
      const std::vector<std::size_t>& group = groups[key];
      const RmfLane& first = lanes_[group.front()];
      if (vertices_[first.from].bend)
        throw InputError(source_, std::nullopt, "corridor '" + key.second + "'", "its first lane starts at a bend");
      model::Corridor corridor;
      corridor.id = key.second;
      corridor.from = vertices_[first.from].id;
      corridor.width = first.width;
      std::vector<model::Vec2> line{vertices_[first.from].position};
      std::size_t previous = first.from, current = first.from, segments = 0;
      do {
        const auto next = std::find_if(group.begin(), group.end(), [&](std::size_t k) {
          return !lanes_[k].used && lanes_[k].from == current && (segments == 0 || lanes_[k].to != previous);
        });
        if (next == group.end())
          throw InputError(source_, std::nullopt, "corridor '" + key.second + "'", "its lanes do not form a chain");
        lanes_[*next].used = true;
        previous = current;
        current = lanes_[*next].to;
        line.push_back(vertices_[current].position);
        ++segments;
      } while (vertices_[current].bend);
      corridor.to = vertices_[current].id;
      corridor.oneway = group.size() < 2 * segments;
      if (line.size() > 2) corridor.geometry = std::move(line);
      graph.corridors.push_back(std::move(corridor));
    }
    // Lanes of other files: a lane and its reverse are one two-way corridor.
    for (std::size_t k = 0; k < lanes_.size(); ++k) {
      RmfLane& lane = lanes_[k];
      if (lane.used || !lane.corridor.empty()) continue;
      lane.used = true;
      model::Corridor corridor;
      corridor.id = vertices_[lane.from].level + "-lane" + std::to_string(k);
      corridor.from = vertices_[lane.from].id;
      corridor.to = vertices_[lane.to].id;
      corridor.width = lane.width;
      const auto reverse = std::find_if(lanes_.begin() + static_cast<std::ptrdiff_t>(k) + 1, lanes_.end(), [&](const RmfLane& r) {
        return !r.used && r.corridor.empty() && r.from == lane.to && r.to == lane.from;
      });
      if (reverse != lanes_.end()) reverse->used = true;
      corridor.oneway = reverse == lanes_.end();
      graph.corridors.push_back(std::move(corridor));
    }
  }

  // The stops of one lift, in file order, joined pairwise (as parse_graph adds LiftMove lanes).
  void read_lifts(model::Graph& graph) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::size_t>> stops;
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      if (vertices_[v].lift.empty()) continue;
      if (!stops.count(vertices_[v].lift)) order.push_back(vertices_[v].lift);
      stops[vertices_[v].lift].push_back(v);
    }
    for (const std::string& lift : order) {
      const auto& list = stops[lift];
      for (std::size_t k = 1; k < list.size(); ++k) {
        model::Corridor corridor;
        const RmfVertex& lower = vertices_[list[k - 1]];
        const RmfVertex& upper = vertices_[list[k]];
        corridor.id = upper.lift_corridor.empty() ? lift + "-" + std::to_string(k) : upper.lift_corridor;
        corridor.from = lower.id;
        corridor.to = upper.id;
        corridor.vertical = model::VerticalLink{model::VerticalKind::lift, lift};
        // The lift's travel: the levels' elevation difference, where both are given.
        const model::Level* a = graph.find_level(lower.level);
        const model::Level* b = graph.find_level(upper.level);
        if (a && b && a->elevation && b->elevation) corridor.measured_length = std::abs(*b->elevation - *a->elevation);
        graph.corridors.push_back(std::move(corridor));
      }
    }
  }

  std::string source_;
  YAML::Node root_;
  std::vector<RmfVertex> vertices_;
  std::vector<RmfLane> lanes_;
};

}  // namespace

model::Graph read_rmf_nav_graph(std::string_view text, const std::string& source) {
  return RmfReader(text, source).read();
}

}  // namespace routegraph::interop
