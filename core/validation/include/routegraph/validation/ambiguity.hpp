#pragma once
// Which junctions can be told apart by the (turn angle, outgoing length) signatures of the
// corners a robot drives through (RouteLoc's matching, without odometry noise beyond the given
// tolerances).
//
// Definition: after k corners, junction j is *unique* if no other junction j' ends a sequence
// of k successive junctions whose signatures match, pair by pair, a sequence of k successive
// junctions ending in j. Two signatures match when their angles differ by at most
// angle_tolerance_deg and their outgoing lengths by at most length_tolerance_ratio of the
// longer one. Only ordinary junctions are compared (a U-turn is visible to the robot as such).
#include <cstddef>
#include <vector>

#include "routegraph/model/topology.hpp"

namespace routegraph::validation {

struct AmbiguityOptions {
  double angle_tolerance_deg = 20.0;   ///< degrees
  double length_tolerance_ratio = 0.15;///< relative, of the longer length
  int max_corners = 3;                 ///< k = 1 .. max_corners are evaluated (>= 1)
  /// A junction with more signature candidates than this (junctions in its own and the
  /// neighbouring signature cells, see below) is "crowded": it is counted as not unique at
  /// every k and pairs of crowded junctions are not stored (their relation is approximated by
  /// the signature match). Bounds memory and time on very regular graphs (grids).
  std::size_t max_candidates = 256;
};

/// Junctions still confused after max_corners whose own signatures fall into one signature
/// cell (turn angle x log outgoing length, cells as large as the tolerances): a class of
/// look-alike junctions, reported as one issue.
struct AmbiguityGroup {
  std::vector<model::JunctionIndex> members;  ///< in junction order (non-empty)
  double min_angle_deg = 0.0, max_angle_deg = 0.0;  ///< observed over the members
  double min_length = 0.0, max_length = 0.0;        ///< metres, observed over the members
};

struct AmbiguityResult {
  std::size_t junctions = 0;                ///< ordinary junctions compared
  std::vector<std::size_t> unique_after;    ///< [k-1]: junctions unique after k corners
  /// Per ordinary junction: the smallest k at which it is unique, 0 if not unique within
  /// max_corners.
  std::vector<int> corners_needed;
  /// Per ordinary junction: how many other junctions it is confused with after max_corners
  /// (for a crowded junction an upper bound: crowded junctions in neighbouring cells count).
  std::vector<std::size_t> confusable_with;
  std::size_t crowded = 0;  ///< junctions over max_candidates, treated conservatively
  /// Every junction with corners_needed == 0 in exactly one group; groups ordered by their
  /// first member. Their count is bounded by the number of signature cells (a few thousand
  /// at the default tolerances), whatever the size of the graph.
  std::vector<AmbiguityGroup> groups;
};

/// Matching pairs are found by sorting junctions into cells of (angle, log length) no smaller
/// than the tolerances, so only neighbouring cells are compared; the pair relation is then
/// narrowed corner by corner through predecessors (docs/validation.md).
/// Cost: O(J log J + k * P * d^2 log P) where J is the number of junctions, P <= J *
/// max_candidates the number of stored matching pairs and d the number of predecessors of a
/// junction. Throws ContractError if max_corners < 1.
AmbiguityResult analyse_ambiguity(const model::Topology& topology, const AmbiguityOptions& options = {});

}  // namespace routegraph::validation
