#pragma once
// Inside RouteLocalizer (localizer.hpp), shared by the corner update (localizer.cpp) and the
// estimate (estimate.cpp): the missed-junction walk and the walked belief. Not a public header.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "routegraph/localization/localizer.hpp"

namespace routegraph::localization {

inline constexpr std::size_t kNoItem = static_cast<std::size_t>(-1);

// One hypothesis walked to the current driven distance: the hypothesis itself and, past its
// corridor's end, its continuations straight through junctions (walk()).
struct RouteLocalizer::Place {
  model::JunctionIndex junction;
  model::DirectedIndex corridor;  // the junction's out
  std::uint32_t hypothesis;       // index into the belief's active hypotheses
  std::uint32_t sequence;         // order within the hypothesis's walk
  double base;                    // offset = base + driven (when known)
  double length;                  // the corridor's
  double weight0;                 // before the overshoot punishment
  double weight;                  // now
  bool known;                     // offset known (else: offset = driven, clamped)
  bool past_end;                  // beyond the corridor's end plus the corner delay: weight falls
  bool alive;                     // false: replaced by a newer walk of its hypothesis
  // Ties between equal weights go to the first in the order of the walk, however the items
  // came to be (walked all at once or hypothesis by hypothesis), so that the estimate does not
  // depend on when it was asked.
  bool before(const Place& other) const {
    return weight > other.weight ||
           (weight == other.weight && (hypothesis < other.hypothesis ||
                                       (hypothesis == other.hypothesis && sequence < other.sequence)));
  }
};

// The belief walked forward by the metres driven since its last corner. Kept between samples:
// rebuilt when the belief changes (a corner, the volatile corner's angle); else, per sample, only
// the hypotheses of which a place reached its corridor's end are walked again (a min-heap of
// those distances), and only the places already past their end are re-weighted. The best
// estimate is found among the places whose corridor passes near the strongest one's.
struct RouteLocalizer::Places {
  const Belief* belief = nullptr;  // what they were walked from, and its version
  std::uint64_t version = 0;
  double driven = -1.0, delay = 0.0;
  std::vector<Place> items;
  struct Walked { std::uint32_t first = 0, count = 0; double change = 0.0; };
  std::vector<Walked> walked;  // per hypothesis: its items and the driven at which they change
  std::vector<std::pair<double, std::uint32_t>> changes;  // min-heap of (change, hypothesis)
  std::vector<std::uint32_t> past_end;                     // items past their end (some dead)
  long double settled_total = 0.0;  // weights of the live items not past their end, background, unexplained
  double total = 0.0;
  std::size_t best = kNoItem;          // strongest live item
  std::size_t best_settled = kNoItem;  // strongest live item not past its end
  bool best_settled_known = true;
  std::size_t near_of = kNoItem;       // item that `near` was made for
  std::vector<std::uint32_t> near;  // items whose corridor passes within same_place_m of its corridor
  std::size_t dead = 0;
};

template <typename Emit>
void RouteLocalizer::walk(model::JunctionIndex j, double offset, double weight, bool known, double slack, int depth,
                          const Emit& emit) const {
  emit(j, offset, weight, known);
  if (!known || depth <= 0) return;
  const model::Junction& junction = topology_.junction(j);
  const double length = topology_.corridor(junction.out).length;
  if (offset <= length + slack) return;
  // Driven past the corridor's end without a corner: straight on through the next junction
  // (the paper's "missed junction"), carrying the offset across.
  for (model::JunctionIndex k : topology_.junctions_out_of(junction.out)) {
    const model::Junction& next = topology_.junction(k);
    if (next.turn || std::abs(next.angle_deg) > options_.straight_tolerance_deg) continue;
    const double w = weight * options_.missed_junction_factor * options_.angle(std::abs(next.angle_deg));
    walk(k, offset - length, w, true, slack, depth - 1, emit);
  }
}

}  // namespace routegraph::localization
