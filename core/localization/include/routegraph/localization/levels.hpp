#pragma once
// Localization in a multi-storey building: one RouteLocalizer per level, the robot on one
// level at a time; at a vertical link (a lift) it continues on the other level's graph.
//
// Assumption (docs/localization.md "Levels"): odometry cannot see a lift ride, so the floor
// change must be told or inferred:
//   - reported: the robot says "I am now on level L" (change_level(), or a marker line in the
//     drive: CARMEN `LEVEL <id> <timestamp>`, CSV `# LEVEL <id> <t>`; read_level_marks);
//   - inferred (LevelOptions::infer_from_stops): the robot stands still for at least
//     lift_stop_s within lift_radius_m of a lift node whose lift (all links of its shaft)
//     serves exactly one other level; it then continues there. A lift serving 3 or more levels needs the report (a stop
//     does not say which floor the lift went to).
// On a change the new level's localizer restarts at the lift's node on that level (the robot
// leaves it along one of its corridors), not from a uniform belief.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::localization {

struct LevelOptions {
  LocalizerOptions localizer;   ///< for every level's localizer
  bool infer_from_stops = true; ///< infer a lift ride from a stop (see above)
  double lift_stop_s = 20.0;    ///< seconds standing still at a lift node that count as a ride
  double stop_radius_m = 0.25;  ///< metres: odometry within this of where it stopped is standing still
  double lift_radius_m = 3.0;   ///< metres: the estimate this close to a lift node is at the lift
};

/// "From time t on, the robot is on level `level`" (a marker line of a drive).
struct LevelMark {
  double t = 0.0;
  std::string level;
  int line = 0;
};

/// The marker lines of a drive file (plain or gzip): CARMEN `LEVEL <id> <timestamp> ...`, CSV
/// `# LEVEL <id> <t>`; other lines are not looked at (read_drive skips these lines as an
/// unknown message type and a comment). Throws InputError naming the file and line for a
/// marker without a level id or a finite time.
std::vector<LevelMark> read_level_marks(const std::filesystem::path& path);

/// Where the robot is believed to be, with its level.
struct LevelEstimate {
  std::string level;
  Estimate estimate;          ///< on that level's graph: level_topology(level)
  model::Vec2 position{0.0, 0.0};  ///< metres, the graph's local frame (as estimate.position)
};

/// A floor change that happened.
struct LevelChange {
  double t = 0.0;
  std::string from, to;
  bool inferred = false;       ///< from a stop (else reported)
  std::string link;            ///< the vertical link's corridor id ("" if none joined the levels)
};

class LevelLocalizer {
 public:
  /// Splits `graph` by Node::level (nodes without a level belong to every level; vertical links
  /// and corridors between levels to none) and starts on `start_level`. Levels whose graph has
  /// no junction get no localizer (estimate() is nullopt while on one). Throws ContractError if
  /// start_level names no level of the graph or has no junction, or for options out of range.
  LevelLocalizer(const model::Graph& graph, const std::string& start_level, const LevelOptions& options = {});
  ~LevelLocalizer();

  /// Feeds the next odometry sample (time order) to the current level's localizer; may infer
  /// a lift ride (see above).
  void add(const drives::Sample& sample);
  /// The robot reports that it is now on `level` (time t, seconds, for changes()). Restarts that
  /// level's localizer at the node of the vertical link between the two levels that is nearest
  /// to the current estimate (uniform if no link joins them). Throws ContractError for an
  /// unknown level. A report of the current level does nothing.
  void change_level(const std::string& level, double t = 0.0);

  const std::string& level() const { return level_; }
  std::optional<LevelEstimate> estimate() const;
  const std::vector<LevelChange>& changes() const { return changes_; }
  /// Levels in the graph's order (declared, then as nodes name them).
  const std::vector<std::string>& levels() const { return level_ids_; }
  /// The localizer of a level; nullptr if that level has none (no junction).
  const RouteLocalizer* localizer(const std::string& level) const;
  /// The topology a level's estimates refer to (its graph, before the localizer's view).
  const model::Topology* level_topology(const std::string& level) const;

 private:
  struct Level;
  struct Link {  // a vertical link as seen from its two ends
    std::string corridor, kind, shaft, from_level, to_level;
    model::Vec2 from_position, to_position;
  };
  Level* find(const std::string& level) const;
  void switch_to(const std::string& level, double t, bool inferred);

  LevelOptions options_;
  std::vector<std::unique_ptr<Level>> per_level_;
  std::vector<std::string> level_ids_;
  std::vector<Link> links_;
  std::string level_;
  std::vector<LevelChange> changes_;
  // Stop tracking for inferred rides.
  std::optional<drives::Sample> stop_start_;
  bool stop_used_ = false;
};

}  // namespace routegraph::localization
