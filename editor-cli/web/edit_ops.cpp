#include "web/edit_ops.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>

#include "routegraph/model/edit.hpp"
#include "web/session.hpp"

namespace routegraph::cli::web {
namespace {

// One request's arguments, read with the CLI's rules: required or optional, typed, and no key
// that the command does not know.
class Arguments {
 public:
  Arguments(const Json& edit, const std::string& op, std::initializer_list<const char*> keys) : edit_(edit), op_(op) {
    for (const auto& item : edit.items()) {
      const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture those
      if (key == "op") continue;
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
        throw EditError(op + ": unknown argument '" + key + "'");
    }
  }

  bool has(const char* key) const { return edit_.contains(key) && !edit_.at(key).is_null(); }

  std::string text(const char* key) const {
    if (!has(key)) throw EditError(op_ + ": '" + key + "' is required");
    const Json& value = edit_.at(key);
    if (!value.is_string()) throw EditError(op_ + ": '" + key + "' must be a string");
    return value.get<std::string>();
  }
  std::optional<std::string> optional_text(const char* key) const {
    return has(key) ? std::optional<std::string>(text(key)) : std::nullopt;
  }

  double number(const char* key) const {
    if (!has(key)) throw EditError(op_ + ": '" + key + "' is required");
    const Json& value = edit_.at(key);
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      throw EditError(op_ + ": '" + key + "' must be a finite number");
    return value.get<double>();
  }
  double metres(const char* key) const {
    const double value = number(key);
    if (!(value > 0.0)) throw EditError(op_ + ": '" + key + "' must be a positive number of metres");
    return value;
  }
  std::optional<double> optional_metres(const char* key) const {
    return has(key) ? std::optional<double>(metres(key)) : std::nullopt;
  }

  bool flag(const char* key) const {
    if (!has(key)) return false;
    if (!edit_.at(key).is_boolean()) throw EditError(op_ + ": '" + key + "' must be true or false");
    return edit_.at(key).get<bool>();
  }

  /// --via: a list of points, each [X, Y] or the CLI's "X,Y".
  std::vector<model::Vec2> points(const char* key) const {
    std::vector<model::Vec2> points;
    if (!has(key)) return points;
    const Json& list = edit_.at(key);
    if (!list.is_array()) throw EditError(op_ + ": '" + key + "' must be a list of points");
    for (const Json& point : list) {
      if (point.is_string()) {
        points.push_back(parse_xy(point.get<std::string>(), key));  // UsageError: a bad value
      } else if (point.is_array() && point.size() == 2 && point[0].is_number() && point[1].is_number() &&
                 std::isfinite(point[0].get<double>()) && std::isfinite(point[1].get<double>())) {
        points.emplace_back(point[0].get<double>(), point[1].get<double>());
      } else {
        throw EditError(op_ + ": '" + key + "' points must be [X, Y] or \"X,Y\"");
      }
    }
    return points;
  }

 private:
  const Json& edit_;
  std::string op_;
};

std::string add_node(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "add-node", {"id", "x", "y", "name", "level"});
  const std::string id = a.text("id");
  model::add_node(graph, {id, a.optional_text("name"), {a.number("x"), a.number("y")}, a.optional_text("level")});
  return "added node " + id;
}

std::string add_corridor(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "add-corridor", {"from", "to", "id", "width", "length", "oneway", "name", "via"});
  model::Corridor corridor;
  corridor.from = a.text("from");
  corridor.to = a.text("to");
  corridor.id = a.optional_text("id").value_or("");
  corridor.width = a.optional_metres("width");
  corridor.measured_length = a.optional_metres("length");
  corridor.oneway = a.flag("oneway");
  corridor.name = a.optional_text("name");
  return "added corridor " + model::add_corridor(graph, std::move(corridor), a.points("via"));
}

std::string remove(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "remove", {"id"});
  const std::string id = a.text("id");
  model::remove_element(graph, id);
  return "removed " + id;
}

std::string move_node(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "move-node", {"id", "x", "y"});
  const std::string id = a.text("id");
  model::move_node(graph, id, {a.number("x"), a.number("y")});
  return "moved node " + id;
}

std::string rename(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "rename", {"old", "new"});
  model::rename_element(graph, a.text("old"), a.text("new"));
  return "renamed " + a.text("old") + " to " + a.text("new");
}

// set GRAPH [ID] PROPERTY VALUE: without "id", a graph property.
std::string set(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "set", {"id", "property", "value"});
  return a.has("id") ? model::set_element_property(graph, a.text("id"), a.text("property"), a.text("value"))
                     : model::set_graph_property(graph, a.text("property"), a.text("value"));
}

std::string split(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "split", {"corridor", "at", "node", "secondid"});
  const std::string second =
      model::split_corridor(graph, a.text("corridor"), a.metres("at"), a.text("node"), a.optional_text("secondid"));
  return "split " + a.text("corridor") + " into " + a.text("corridor") + " and " + second;
}

std::string merge_nodes(model::Graph& graph, const Json& edit) {
  const Arguments a(edit, "merge-nodes", {"keep", "remove"});
  model::merge_nodes(graph, a.text("keep"), a.text("remove"));
  return "merged node " + a.text("remove") + " into " + a.text("keep");
}

using Op = std::function<std::string(model::Graph&, const Json&)>;
const std::map<std::string, Op>& ops() {
  static const std::map<std::string, Op> table = {
      {"add-node", add_node}, {"add-corridor", add_corridor}, {"remove", remove},
      {"move-node", move_node}, {"rename", rename},           {"set", set},
      {"split", split},       {"merge-nodes", merge_nodes}};
  return table;
}

}  // namespace

std::string apply_edit(model::Graph& graph, const Json& edit) {
  if (!edit.is_object() || !edit.contains("op") || !edit.at("op").is_string())
    throw EditError("an edit is an object with a string \"op\"");
  const std::string op = edit.at("op").get<std::string>();
  const auto found = ops().find(op);
  if (found == ops().end())
    throw EditError("unknown op '" + op + "' (add-node, add-corridor, remove, move-node, rename, set, split, "
                    "merge-nodes)");
  return found->second(graph, edit);
}

}  // namespace routegraph::cli::web
