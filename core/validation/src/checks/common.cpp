#include <cmath>
#include <cstdio>

#include "checks.hpp"
#include "routegraph/error.hpp"

namespace routegraph::validation::checks {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  if (std::fabs(value) >= 1e9) {
    std::snprintf(buffer, sizeof buffer, "%.4g", value);
    return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  std::string text = buffer;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

std::string format_point(const model::Vec2& point) {
  return "(" + format_number(point.x()) + ", " + format_number(point.y()) + ")";
}

std::string format_id_list(const std::vector<std::string>& ids, std::size_t total) {
  std::string text;
  for (std::size_t i = 0; i < ids.size(); ++i) text += (i ? ", '" : "'") + ids[i] + "'";
  if (total > ids.size()) text += " and " + std::to_string(total - ids.size()) + " more";
  return text;
}

const CheckContext::CorridorNodes& nodes_of(const CheckContext& context, const model::Corridor& corridor) {
  const auto& corridors = context.graph.corridors;
  const std::size_t index = static_cast<std::size_t>(&corridor - corridors.data());
  if (index >= corridors.size()) throw ContractError("nodes_of: the corridor is not one of the graph's");
  return context.corridor_nodes()[index];
}

std::optional<std::vector<model::Vec2>> polyline_of(const CheckContext& context, const model::Corridor& corridor) {
  if (corridor.geometry.size() >= 2) return corridor.geometry;
  const auto& [from, to] = nodes_of(context, corridor);
  if (!from || !to) return std::nullopt;
  return std::vector<model::Vec2>{context.topology.node_position(*from), context.topology.node_position(*to)};
}

std::optional<double> geometric_length(const CheckContext& context, const model::Corridor& corridor) {
  if (corridor.geometry.size() >= 2) return model::polyline_length(corridor.geometry);
  const auto& [from, to] = nodes_of(context, corridor);
  if (!from || !to) return std::nullopt;
  return (context.topology.node_position(*to) - context.topology.node_position(*from)).norm();
}

std::optional<double> effective_length(const CheckContext& context, const model::Corridor& corridor) {
  if (corridor.measured_length) return corridor.measured_length;
  return geometric_length(context, corridor);
}

std::vector<std::size_t> first_occurrences(const std::vector<std::string_view>& ids) {
  // Open addressing (a power-of-two table of item indices, linear probing): no allocation per
  // id, unlike a std::unordered_map.
  constexpr std::size_t kEmpty = static_cast<std::size_t>(-1);
  std::size_t size = 16;
  while (size < 2 * ids.size()) size *= 2;
  std::vector<std::size_t> table(size, kEmpty);
  std::vector<std::size_t> first(ids.size());
  const std::hash<std::string_view> hash;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::size_t slot = hash(ids[i]) & (size - 1);
    while (table[slot] != kEmpty && ids[table[slot]] != ids[i]) slot = (slot + 1) & (size - 1);
    if (table[slot] == kEmpty) table[slot] = i;
    first[i] = table[slot];
  }
  return first;
}

}  // namespace routegraph::validation::checks
