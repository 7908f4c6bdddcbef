#pragma once
// The editable route graph: nodes (decision points) and corridors, as authored or imported.
//
// Frame: positions are in a local metric frame, metres, x east, y north (ENU when the graph
// carries a geo origin). The graph is plain data: it may hold defects (dangling references,
// duplicate ids, NaN) so that validation can report them; derived structures (Topology) and
// editing functions (edit.hpp) check what they need.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace routegraph::model {

using Vec2 = Eigen::Vector2d;

/// A decision point: corner, junction, crossing or dead end.
struct Node {
  std::string id;                    ///< unique within the graph
  std::optional<std::string> name;   ///< human label
  Vec2 position{0.0, 0.0};           ///< metres, local frame
  std::optional<std::string> level;  ///< building level/floor id ("0", "UG1"); see Graph::levels
};

/// How a vertical link carries the robot between levels.
enum class VerticalKind { lift, stairs, ramp, escalator };

/// A corridor that joins two levels (its end nodes carry different `Node::level`s).
struct VerticalLink {
  VerticalKind kind = VerticalKind::lift;
  std::string shaft;  ///< id of the lift or stair (shared by every link of one lift); may be empty
};

/// "lift", "stairs", "ramp", "escalator".
const char* to_string(VerticalKind kind);
/// Inverse of to_string; std::nullopt for any other text.
std::optional<VerticalKind> parse_vertical_kind(const std::string& text);

/// A building level (floor). Nodes name it through `Node::level`.
struct Level {
  std::string id;                    ///< the id nodes refer to
  std::optional<double> elevation;   ///< metres above the building's reference, up positive
  std::optional<std::string> name;   ///< human label ("Ground floor")
};

/// A physical corridor between two nodes. Two-way unless `oneway`; each physical corridor
/// yields one or two directed corridors in the Topology (see topology.hpp).
struct Corridor {
  std::string id;                       ///< unique among corridors (nodes have their own id space)
  std::string from;                     ///< node id where the geometry starts
  std::string to;                       ///< node id where the geometry ends
  bool oneway = false;                  ///< true: only from -> to may be driven
  std::optional<double> width;          ///< metres, free width of the corridor
  std::optional<double> measured_length;///< metres; overrides the geometric length when set
  std::vector<Vec2> geometry;           ///< full polyline from..to in metres (end points included);
                                        ///< empty means the straight segment between the nodes
  std::optional<std::string> name;      ///< human label
  std::vector<std::string> provenance;  ///< source feature ids (e.g. "osm:way/123")
  std::optional<VerticalLink> vertical; ///< set: a lift, stairs, ramp or escalator between levels
};

/// WGS84 geodetic origin of the local ENU frame.
struct GeoOrigin {
  double lat = 0.0;  ///< degrees, [-90, 90]
  double lon = 0.0;  ///< degrees, [-180, 180]
  double alt = 0.0;  ///< metres above the ellipsoid
};

struct Graph {
  std::string name;                 ///< optional graph name
  /// Set: the graph is geo-referenced, positions are ENU metres about this origin (the one
  /// source of truth: native XML's `georeferenced` attribute is read and written from it).
  std::optional<GeoOrigin> origin;
  std::vector<Level> levels;        ///< declared levels, in file order (nodes may name others)
  std::vector<Node> nodes;          ///< in stable (file) order
  std::vector<Corridor> corridors;  ///< in stable (file) order

  /// Linear look-ups by id; nullptr if absent. For many look-ups use a Topology (topology.hpp),
  /// which indexes the ids once.
  const Node* find_node(const std::string& id) const;
  Node* find_node(const std::string& id);
  const Corridor* find_corridor(const std::string& id) const;
  Corridor* find_corridor(const std::string& id);
  const Level* find_level(const std::string& id) const;
};

/// Sum of segment lengths of a polyline, metres. Empty or single point: 0.
double polyline_length(const std::vector<Vec2>& polyline);

/// The corridor's full polyline from `from` to `to`: its geometry if present, else the two node
/// positions. Throws ContractError if a referenced node is missing and there is no geometry.
std::vector<Vec2> corridor_polyline(const Graph& graph, const Corridor& corridor);

/// Length in metres used by every algorithm: measured_length if set, else the polyline length.
/// Throws ContractError like corridor_polyline.
double corridor_length(const Graph& graph, const Corridor& corridor);

/// Sum of corridor_length over all corridors, metres, in O(nodes + corridors) (the node ids are
/// indexed once). Throws ContractError like corridor_polyline.
double total_length(const Graph& graph);

}  // namespace routegraph::model
