#pragma once
// How localizable a graph is from its geometry alone: for each junction the number of corners a
// robot must drive through before its signature sequence is unique (analyse_ambiguity), and
// from that, per directed corridor, how soon a robot entering it can know where it is. The
// answer to "where will the robot be confused in this building?" before anyone drives there.
#include <cstddef>
#include <vector>

#include "routegraph/model/topology.hpp"
#include "routegraph/validation/ambiguity.hpp"

namespace routegraph::validation {

struct Localizability {
  AmbiguityResult ambiguity;  ///< per ordinary junction: corners_needed (0: not within max_corners)
  /// Per directed corridor (Topology order): the fewest corners needed over the ordinary
  /// junctions that enter it, 0 if none of them becomes unique within max_corners, -1 if no
  /// ordinary junction enters it (reached only by a U-turn or from a dead end).
  std::vector<int> corridor_corners_needed;
  std::size_t never_unique = 0;       ///< ordinary junctions not unique within max_corners
  double never_unique_share = 0.0;    ///< [0, 1] of the ordinary junctions; 0 without any
  /// [0, 1]: metres of directed corridors with corridor_corners_needed == 0, over the metres of
  /// all directed corridors that some ordinary junction enters; 0 without any.
  double never_unique_length_share = 0.0;
  double mean_corners_needed = 0.0;   ///< over the junctions that become unique; 0 without any
};

/// Runs analyse_ambiguity(topology, options) and summarises it per corridor and for the graph.
/// "Never" means: not within options.max_corners corners (symmetric buildings stay ambiguous for
/// any number). Cost: that of analyse_ambiguity plus O(junctions). Throws ContractError for
/// options analyse_ambiguity rejects.
Localizability assess_localizability(const model::Topology& topology, const AmbiguityOptions& options = {});

}  // namespace routegraph::validation
