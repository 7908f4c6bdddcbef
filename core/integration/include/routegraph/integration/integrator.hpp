#pragma once
// Place integration (experimental): grows a route graph online from a drive, closing loops,
// while localizing on what it has grown so far (RouteLoc paper, section VII, future work).
// Design, parameters and the prior work it draws on: docs/place-integration.md.
//
// The drive is generalized into corners (corners::RouteGeneralizer, after Röfer). Every
// confirmed corner is either a new place or a revisit of a place the map already holds (a loop
// closure); a corner that turns the robot around may also be no place at all (a U-turn in a
// corridor). A small set of map hypotheses, each a complete graph with its own assignment of
// corners to places, is kept and ranked by likelihood (after Ranganathan & Dellaert's
// probabilistic topological maps and Tully et al.'s multi-hypothesis topological SLAM); a
// closure that later evidence contradicts disappears when its hypothesis falls behind another.
//
// Frames and units: samples in the drive's odometry frame (metres, radians); the grown graph
// is in that same frame (the first hypothesis' frame is the odometry frame; closures re-anchor
// a hypothesis' odometry-to-map transform so that drift does not accumulate across them).
// A seed graph must be in the drive's odometry frame too (not geo-referenced).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::integration {

struct IntegratorOptions {
  /// The generalizer and the junction probabilities (Sigmoid fits of length and angle, the
  /// missed-junction factor) are the localizer's own: a corridor driven again is judged exactly
  /// as the localizer judges a corner against a junction.
  localization::LocalizerOptions localizer;
  /// Prior factor for "this corner is a place the map does not hold yet" (the counterpart of the
  /// localizer's phantom factor: an explanation that needs new structure). 0.03: of 0.01-0.1, the
  /// fewest wrong and missed closures on the simulated office and campus drives.
  double new_place_factor = 0.03;
  /// Factor for a new corridor between two places the map already holds.
  double new_corridor_factor = 0.3;
  /// Factor for a new place on a known corridor's interior (the corridor is split there): a
  /// junction passed straight before, or a sign that the hypothesis' map frame is off.
  double on_corridor_factor = 0.3;
  /// Metres: where the robot is in a hypothesis' map frame is known to max(min_radius_m,
  /// drift_per_m * metres driven since its last closure); a place that far away fits with 0.5.
  double min_radius_m = 3.0;
  double drift_per_m = 0.12;
  /// Shape of the position fit: Sigmoid{1, position_slope} of distance / radius.
  double position_slope = 0.2;
  /// Metres: how far the position counts beyond the tolerance's minimum. A new place is made
  /// unlikely by the known places within min(tolerance, crowding_radius_m) of it (not within the
  /// whole tolerance), and a single-corner closure at a tolerance r above closure_radius_m is
  /// weighed by closure_radius_m / r. After a long unknown stretch the tolerance is 20-70 m and
  /// holds several places; the odometry's heading is then 15-50 deg off (simulated campus), and
  /// the wide tolerance alone no longer says the robot is at one of them. 6 and 12 m: on the
  /// simulated campus drives (seeds 4-11) 61 wrong and 77 missed closures instead of 83 and 98
  /// (infinity, the behaviour before); docs/evaluation.md.
  double crowding_radius_m = 6.0;
  double closure_radius_m = 12.0;
  /// Metres: a known place this close to a straight segment (between its ends) was passed
  /// without a corner (a missed junction, costing LocalizerOptions::missed_junction_factor).
  double lateral_m = 2.0;
  /// Map hypotheses kept after each corner, and closure candidates tried per hypothesis. 30:
  /// with the sequence closure, fewer wrong closures than 12 on the simulated campus drives (seeds
  /// 4-7; 12 was the default before it).
  std::size_t max_hypotheses = 30;
  std::size_t candidates = 4;
  /// Sequence closure (docs/place-integration.md): when the last corners were new places made
  /// one after the other, their segments (lengths) and turns (angles) are matched against paths
  /// of known corridors with the localizer's fits; the new places are merged into the path's
  /// places if the product of its fits is at least sequence_min_fit (0, 1] and sequence_margin
  /// (>= 1) times that of any other path ending within sequence_gate position tolerances of the
  /// corner. Segments matched: at most sequence_segments (<= 7; below min_sequence_segments, >= 1,
  /// switches it off). 3 segments, 0.8 and 10: of min fits 0.8, 0.9 and 0.95 the same on the
  /// simulated drives (seeds 4-7); the position gate 3 was better there than requiring the
  /// path's end within one tolerance (which avoids a look-alike merge that is later undone).
  std::size_t sequence_segments = 3;
  std::size_t min_sequence_segments = 2;
  double sequence_min_fit = 0.8;
  double sequence_margin = 10.0;
  /// Paths ending farther than this many position tolerances from the corner do not count.
  double sequence_gate = 3.0;
  /// Degrees: corners turning at least this much turn the robot around; they may be a U-turn
  /// in a corridor, which is no place.
  double uturn_deg = 150.0;
  /// Metres of travel either side of a place's visit during which the trace reports the robot
  /// at that place.
  double at_place_m = 1.0;
};

/// One map hypothesis, as reported.
struct HypothesisSummary {
  double probability = 0.0;  ///< [0, 1], normalised over the kept hypotheses
  std::size_t places = 0, corridors = 0, closures = 0;
};

/// One trace row: where in the grown graph the robot is at an odometry sample.
struct TraceRow {
  double t = 0.0;           ///< seconds, the sample's time
  std::string node;         ///< place id while the robot is at a place, else empty
  std::string from, to;     ///< node ids of the corridor being driven (to empty: not known yet)
  double offset = 0.0;      ///< metres driven since `from`, clamped to the corridor's length
};

class Integrator {
 public:
  /// `seed`: optional partly known graph in the drive's odometry frame, copied. Throws
  /// ContractError for options out of range, InputError for a geo-referenced seed or a seed
  /// whose corridors reference missing nodes.
  explicit Integrator(const IntegratorOptions& options = {}, const model::Graph* seed = nullptr);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// Feeds the next sample (time order). Cost: the generalizer's, plus for each confirmed corner
  /// O(hypotheses * (places + corridors)).
  void add(const drives::Sample& sample);
  /// Ends the drive: the last (unconfirmed) corner is integrated too. Further add() throws.
  void finish();

  /// The best hypothesis' graph: nodes (places) at their averaged positions, corridors with
  /// averaged measured lengths (metres) and widths from the side readings. Seed ids are kept;
  /// new places are "p1", "p2", ... and corridors "c1", ... (skipping ids the seed uses).
  model::Graph graph() const;
  /// Id of the place the robot is at or last left in the best hypothesis; nullopt before any.
  std::optional<std::string> current_place() const;
  /// The kept hypotheses, best first.
  std::vector<HypothesisSummary> hypotheses() const;
  /// One row per sample fed, in the best hypothesis' ids (best at the time of the call).
  std::vector<TraceRow> trace() const;

  /// Loop closures that were at some time part of the best hypothesis, and those of them that
  /// the best hypothesis no longer holds (undone by later evidence).
  std::size_t closures_made() const;
  std::size_t closures_undone() const;
  std::size_t corners() const;
  const IntegratorOptions& options() const { return options_; }

 private:
  struct State;
  IntegratorOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace routegraph::integration
