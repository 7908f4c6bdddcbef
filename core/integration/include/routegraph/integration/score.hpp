#pragma once
// Scoring a grown graph against the ground truth (`routegraph check-integration`, the metrics
// of docs/evaluation.md, section "Place integration").
//
// Frames: the truth positions are in any one metric frame (the truth's); the grown graph's
// own positions are not used, only its ids, its corridor lengths and the trace.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "routegraph/integration/integrator.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::integration {

struct ScoreOptions {
  double wrong_closure_m = 5.0;   ///< metres: visits of one place further apart in truth merge real places
  double missed_closure_m = 3.0;  ///< metres: two places closer in truth are one real place
  /// Metres of true travel between two visits near each other (within missed_closure_m) for
  /// the later one to be a return to a real place (a loop to close), not the same visit.
  double return_travel_m = 10.0;
};

/// One grown place against the truth.
struct PlaceScore {
  std::string id;
  model::Vec2 position{0.0, 0.0};  ///< metres, the grown graph's frame
  std::size_t visits = 0;          ///< visits in the trace with a known true position
  model::Vec2 truth{NAN, NAN};     ///< metres, mean true position of the visits (NaN: none)
  double spread_m = 0.0;           ///< metres, largest distance between two visits in truth
};

struct IntegrationScore {
  std::vector<PlaceScore> per_place;  ///< in the graph's node order
  std::size_t places = 0, corridors = 0, components = 0;
  long cycle_rank = 0;                ///< corridors - places + components
  std::size_t visited_places = 0;     ///< places with at least one visit in the trace
  std::size_t wrong_closures = 0;     ///< places whose visits lie more than wrong_closure_m apart in truth
  std::size_t missed_closures = 0;    ///< pairs of places within missed_closure_m of each other in truth
  std::size_t real_returns = 0;       ///< visits that return to a real place visited before
  std::size_t closed_returns = 0;     ///< of those, the ones made at the same grown place
  std::size_t traversals = 0;         ///< corridor traversals with a length error
  double length_error_median_m = std::numeric_limits<double>::quiet_NaN();  ///< |corridor - true path|
  double length_error_p95_m = std::numeric_limits<double>::quiet_NaN();
  double length_error_median_ratio = std::numeric_limits<double>::quiet_NaN();  ///< of the true path
};

/// Reads a trace CSV written by `routegraph integrate` (header exactly
/// `t,node,corridor_from,corridor_to,offset`). Throws InputError naming the file and line.
std::vector<TraceRow> read_trace(const std::filesystem::path& path);

/// Scores `graph` and `trace` given the true position of every trace row (metres, truth frame;
/// NaN = unknown, the row is skipped). Throws ContractError if the sizes differ, InputError if
/// the trace names a node the graph does not hold.
IntegrationScore score(const model::Graph& graph, const std::vector<TraceRow>& trace,
                       const std::vector<model::Vec2>& truth, const ScoreOptions& options = {});

}  // namespace routegraph::integration
