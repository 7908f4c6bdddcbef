// Localization across levels (levels.hpp): one RouteLocalizer per level, floor changes
// reported or inferred from a stop at a lift; RouteLocalizer::restart_at.
#include "routegraph/localization/levels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>

#include "routegraph/drives/line_source.hpp"
#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::localization {

void RouteLocalizer::restart_at(const model::Vec2& position, double radius_m) {
  reset();
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m)) throw ContractError("restart_at: radius_m must be finite and >= 0");
  // Directed corridors passing within the radius, with the offset of their nearest point.
  const auto corridors = topology_.corridors();
  std::vector<double> offset_of(corridors.size(), -1.0);
  for (model::DirectedIndex d = 0; d < corridors.size(); ++d) {
    const model::PolylinePoint nearest = model::nearest_on_polyline(position, corridors[d].polyline);
    if (nearest.distance <= radius_m) offset_of[d] = nearest.offset;
  }
  // One hypothesis per such corridor (entered by its first ordinary junction, else a turn).
  std::vector<char> taken(corridors.size(), 0);
  Belief belief = uniform();
  for (int pass = 0; pass < 2; ++pass)
    for (model::JunctionIndex j = 0; j < topology_.junctions().size(); ++j) {
      const model::Junction& junction = topology_.junction(j);
      if (junction.turn != (pass == 1) || offset_of[junction.out] < 0.0 || taken[junction.out]) continue;
      taken[junction.out] = 1;
      belief.active.push_back({j, 1.0, offset_of[junction.out], true});
    }
  if (belief.active.empty()) return;  // nothing near: as reset()
  const double k = static_cast<double>(belief.active.size());
  const double n = static_cast<double>(topology_.junctions().size());
  const double on_graph = 1.0 - belief.unexplained;
  for (Hypothesis& h : belief.active) h.weight = on_graph * (1.0 - options_.background_mass) / k;
  belief.background = n > k ? on_graph * options_.background_mass / (n - k) : 0.0;
  normalise(belief);
  last_ = belief;
  previous_ = belief;
  ++belief_version_;
}

std::vector<LevelMark> read_level_marks(const std::filesystem::path& path) {
  drives::LineSource source(path);
  std::vector<LevelMark> marks;
  std::string line;
  while (source.next(line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "#") words >> first;  // CSV: "# LEVEL <id> <t>"
    if (first != "LEVEL") continue;
    LevelMark mark;
    mark.line = source.line_number();
    std::string t;
    if (!(words >> mark.level >> t))
      throw InputError(source.name(), mark.line, "LEVEL", "a level marker is `LEVEL <level id> <time>`");
    char* end = nullptr;
    mark.t = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || !std::isfinite(mark.t))
      throw InputError(source.name(), mark.line, "LEVEL", "time '" + t + "' is not a finite number of seconds");
    marks.push_back(std::move(mark));
  }
  return marks;
}

struct LevelLocalizer::Level {
  std::string id;
  model::Graph graph;
  std::unique_ptr<model::Topology> topology;
  std::unique_ptr<RouteLocalizer> localizer;  // null: no junction on this level
};

namespace {

bool on_level(const model::Node& node, const std::string& level) { return !node.level || *node.level == level; }

}  // namespace

LevelLocalizer::LevelLocalizer(const model::Graph& graph, const std::string& start_level, const LevelOptions& options)
    : options_(options) {
  if (!(options.lift_stop_s > 0.0) || !(options.stop_radius_m >= 0.0) || !(options.lift_radius_m >= 0.0) ||
      !std::isfinite(options.lift_stop_s) || !std::isfinite(options.stop_radius_m) || !std::isfinite(options.lift_radius_m))
    throw ContractError("level localizer options out of range (see levels.hpp)");
  for (const model::Level& level : graph.levels) level_ids_.push_back(level.id);
  for (const model::Node& node : graph.nodes)
    if (node.level && std::find(level_ids_.begin(), level_ids_.end(), *node.level) == level_ids_.end())
      level_ids_.push_back(*node.level);
  std::unordered_map<std::string, const model::Node*> nodes;
  for (const model::Node& node : graph.nodes) nodes.emplace(node.id, &node);
  for (const std::string& id : level_ids_) {
    auto level = std::make_unique<Level>();
    level->id = id;
    level->graph.name = graph.name;
    for (const model::Node& node : graph.nodes)
      if (on_level(node, id)) level->graph.nodes.push_back(node);
    for (const model::Corridor& corridor : graph.corridors) {
      const auto a = nodes.find(corridor.from), b = nodes.find(corridor.to);
      if (corridor.vertical || a == nodes.end() || b == nodes.end()) continue;
      if (on_level(*a->second, id) && on_level(*b->second, id) && a->second->level == b->second->level)
        level->graph.corridors.push_back(corridor);
    }
    level->topology = std::make_unique<model::Topology>(level->graph);
    if (level->topology->junction_count() > 0)
      level->localizer = std::make_unique<RouteLocalizer>(*level->topology, options.localizer);
    per_level_.push_back(std::move(level));
  }
  for (const model::Corridor& corridor : graph.corridors) {
    const auto a = nodes.find(corridor.from), b = nodes.find(corridor.to);
    if (a == nodes.end() || b == nodes.end() || !a->second->level || !b->second->level) continue;
    if (*a->second->level == *b->second->level) continue;
    links_.push_back({corridor.id, corridor.vertical ? model::to_string(corridor.vertical->kind) : "",
                      corridor.vertical ? corridor.vertical->shaft : "", *a->second->level, *b->second->level, a->second->position, b->second->position});
  }
  const Level* start = find(start_level);
  if (!start) throw ContractError("start level '" + start_level + "' is not a level of the graph");
  if (!start->localizer) throw ContractError("level '" + start_level + "' has no junction to localize against");
  level_ = start_level;
}

LevelLocalizer::~LevelLocalizer() = default;

LevelLocalizer::Level* LevelLocalizer::find(const std::string& level) const {
  for (const auto& l : per_level_)
    if (l->id == level) return l.get();
  return nullptr;
}

const RouteLocalizer* LevelLocalizer::localizer(const std::string& level) const {
  const Level* l = find(level);
  return l ? l->localizer.get() : nullptr;
}

const model::Topology* LevelLocalizer::level_topology(const std::string& level) const {
  const Level* l = find(level);
  return l ? l->topology.get() : nullptr;
}

std::optional<LevelEstimate> LevelLocalizer::estimate() const {
  const Level* l = find(level_);
  if (!l || !l->localizer) return std::nullopt;
  const auto e = l->localizer->estimate();
  if (!e) return std::nullopt;
  return LevelEstimate{level_, *e, e->position};
}

void LevelLocalizer::switch_to(const std::string& level, double t, bool inferred) {
  Level* target = find(level);
  if (!target) throw ContractError("level '" + level + "' is not a level of the graph");
  if (level == level_) return;
  // The link between the two levels nearest to where the robot is believed to be.
  const auto here = estimate();
  const Link* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  model::Vec2 landing(0.0, 0.0);
  for (const Link& link : links_) {
    for (int side = 0; side < 2; ++side) {
      const std::string& from = side == 0 ? link.from_level : link.to_level;
      const std::string& to = side == 0 ? link.to_level : link.from_level;
      if (from != level_ || to != level) continue;
      const model::Vec2& start = side == 0 ? link.from_position : link.to_position;
      const double distance = here ? (start - here->position).norm() : 0.0;
      if (!best || distance < best_distance) {
        best = &link, best_distance = distance;
        landing = side == 0 ? link.to_position : link.from_position;
      }
    }
  }
  changes_.push_back({t, level_, level, inferred, best ? best->corridor : ""});
  level_ = level;
  if (!target->localizer) return;
  if (best) target->localizer->restart_at(landing, 1.0);
  else target->localizer->reset();
}

void LevelLocalizer::change_level(const std::string& level, double t) { switch_to(level, t, false); }

void LevelLocalizer::add(const drives::Sample& sample) {
  if (Level* l = find(level_); l && l->localizer) l->localizer->add(sample);
  const bool still = stop_start_ && std::hypot(sample.x - stop_start_->x, sample.y - stop_start_->y) <= options_.stop_radius_m;
  if (!still) {
    stop_start_ = sample;
    stop_used_ = false;
    return;
  }
  if (!options_.infer_from_stops || stop_used_ || sample.t - stop_start_->t < options_.lift_stop_s) return;
  stop_used_ = true;  // one ride per stop
  const auto here = estimate();
  if (!here) return;
  // The other levels of the lifts whose node on this level is near the estimate.
  std::set<std::string> others;
  auto serve = [&](const Link& near) {  // every level of its shaft (a link without one: its own)
    for (const Link& link : links_)
      if (&link == &near || (!near.shaft.empty() && link.kind == "lift" && link.shaft == near.shaft))
        others.insert(link.from_level), others.insert(link.to_level);
  };
  for (const Link& link : links_) {
    if (link.kind != "lift") continue;
    if ((link.from_level == level_ && (link.from_position - here->position).norm() <= options_.lift_radius_m) ||
        (link.to_level == level_ && (link.to_position - here->position).norm() <= options_.lift_radius_m))
      serve(link);
  }
  others.erase(level_);
  if (others.size() == 1) switch_to(*others.begin(), sample.t, true);
}

}  // namespace routegraph::localization
