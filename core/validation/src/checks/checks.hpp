#pragma once
// Internal: the built-in checks (one function per check id, registered in src/registry.cpp)
// and small helpers they share. Not installed.
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "routegraph/validation/validate.hpp"

namespace routegraph::validation::checks {

// references.cpp
void dangling_node(const CheckContext& context);
void duplicate_node_id(const CheckContext& context);
void duplicate_corridor_id(const CheckContext& context);
void empty_id(const CheckContext& context);
// geometry.cpp
void coordinate_invalid(const CheckContext& context);
void coincident_nodes(const CheckContext& context);
void crossing_without_node(const CheckContext& context);
// corridors.cpp
void length_invalid(const CheckContext& context);
void length_implausible(const CheckContext& context);
void width_invalid(const CheckContext& context);
void width_implausible(const CheckContext& context);
void geometry_endpoint_mismatch(const CheckContext& context);
void length_mismatch(const CheckContext& context);
void self_loop(const CheckContext& context);
void duplicate_parallel(const CheckContext& context);
// topology.cpp
void unreachable_node(const CheckContext& context);
void not_strongly_connected(const CheckContext& context);
// georef.cpp
void origin_invalid(const CheckContext& context);
// levels.cpp
void vertical_same_level(const CheckContext& context);
void lift_misaligned(const CheckContext& context);
void unreachable_level(const CheckContext& context);
void undeclared_level(const CheckContext& context);
// ambiguity.cpp
void ambiguity_indistinguishable(const CheckContext& context);
void ambiguity_summary(const CheckContext& context);

// --- shared helpers (common.cpp) ------------------------------------------------------------

/// A number for messages: up to 3 decimals, trailing zeros dropped ("2.5", "0.013", "nan").
std::string format_number(double value);
/// "(x, y)" with format_number.
std::string format_point(const model::Vec2& point);
/// "'a', 'b', 'c' and 7 more": the listed ids out of `total` (>= ids.size()).
std::string format_id_list(const std::vector<std::string>& ids, std::size_t total);

/// context.corridor_nodes() of `corridor`, which must be an element of context.graph.corridors
/// (ContractError otherwise).
const CheckContext::CorridorNodes& nodes_of(const CheckContext& context, const model::Corridor& corridor);
/// The corridor's polyline as algorithms see it (its geometry if it has >= 2 points, else the
/// straight segment between its nodes); nullopt if a node needed for it is missing.
std::optional<std::vector<model::Vec2>> polyline_of(const CheckContext& context, const model::Corridor& corridor);
/// Geometric length of polyline_of, metres; nullopt when polyline_of is.
std::optional<double> geometric_length(const CheckContext& context, const model::Corridor& corridor);
/// The length algorithms use: the measured length if set, else geometric_length.
std::optional<double> effective_length(const CheckContext& context, const model::Corridor& corridor);

/// For every id, the index of its first occurrence in `ids` (itself for the first one).
std::vector<std::size_t> first_occurrences(const std::vector<std::string_view>& ids);

/// True for a finite value > 0.
inline bool positive_finite(double value) { return value > 0.0 && value < std::numeric_limits<double>::infinity(); }

}  // namespace routegraph::validation::checks
