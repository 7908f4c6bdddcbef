#pragma once
// Editing operations on a Graph. Each checks its preconditions and throws ContractError with a
// one-line message (naming the id) before changing anything, so a failed edit leaves the
// graph as it was.
#include <optional>
#include <string>

#include "routegraph/error.hpp"

#include "routegraph/model/graph.hpp"

namespace routegraph::model {

/// Adds a node. Throws if the id is empty or already used by a node.
void add_node(Graph& graph, Node node);

/// Adds a corridor between existing nodes. Throws if the id is empty or taken, if a node is
/// missing, or if from == to. An empty id is replaced by "<from>-<to>" (made unique with a
/// numeric suffix).
/// Returns the id used.
std::string add_corridor(Graph& graph, Corridor corridor);
/// The same, running through the inner vertices `via` (metres, in order): the geometry becomes
/// from, via..., to. An empty `via` keeps the corridor's own geometry.
std::string add_corridor(Graph& graph, Corridor corridor, const std::vector<Vec2>& via);

/// Removes a node (and every corridor touching it) or a corridor, by id. Node ids are looked up
/// first. Returns the number of corridors removed. Throws if nothing has this id.
std::size_t remove_element(Graph& graph, const std::string& id);

/// Moves a node; corridor geometries that end at it get their end vertex moved too.
void move_node(Graph& graph, const std::string& node_id, const Vec2& position);

/// Renames a node (updating corridor references) or a corridor. Throws if the new id is taken.
void rename_element(Graph& graph, const std::string& old_id, const std::string& new_id);

/// Splits corridor `corridor_id` at `offset` metres from its `from` end (0 < offset < length),
/// inserting node `new_node_id` there. The two halves are "<id>" (from -> new node) and
/// "<id>-2" unless `second_id` is given; width, oneway and name are copied; a measured length
/// is shared out in proportion. Returns the second corridor's id.
std::string split_corridor(Graph& graph, const std::string& corridor_id, double offset,
                           const std::string& new_node_id,
                           const std::optional<std::string>& second_id = std::nullopt);

/// Merges node `remove_id` into `keep_id`: corridors of the removed node are re-attached to
/// the kept one; corridors that would become self-loops are dropped. Returns how many were
/// dropped.
std::size_t merge_nodes(Graph& graph, const std::string& keep_id, const std::string& remove_id);

/// A property name or value that `set` cannot use (unknown property, malformed number or
/// flag): the caller's wording was wrong, not the graph (the CLI reports it as a usage error).
class ValueError : public ContractError {
 public:
  using ContractError::ContractError;
};

/// The whole text as a finite number (a leading '+' allowed, no locale); throws ValueError
/// "<what>: '<text>' is not a finite number" otherwise.
double parse_finite(const std::string& text, const std::string& what);
/// true/false, yes/no, 1/0, on/off; throws ValueError "<what>: '<text>' is not true or false".
bool parse_flag(const std::string& text, const std::string& what);

/// `routegraph set GRAPH ID PROPERTY VALUE`: sets a node's or a corridor's property from its
/// text. Node: name, level (text). Corridor: name (text), width, length (measured; metres > 0),
/// oneway (true/false, yes/no, 1/0, on/off). An empty value clears name, level, width and
/// length. Nodes are looked up first, but only for node properties. Throws ValueError for an
/// unknown property or a malformed value, ContractError for a missing element or a property
/// the element does not have. Returns a summary ("set width of corridor c1").
std::string set_element_property(Graph& graph, const std::string& id, const std::string& property,
                                 const std::string& value);

/// `routegraph set GRAPH PROPERTY VALUE`: the graph's name, or its origin "LAT,LON[,ALT]"
/// (degrees WGS84, metres; "" removes it and the geo-reference). Throws ValueError for an
/// unknown property or a malformed value. Returns a summary ("set graph origin").
std::string set_graph_property(Graph& graph, const std::string& property, const std::string& value);

}  // namespace routegraph::model
