#pragma once
// Two observation models that check each other: RouteLoc's corner matching (localizer.hpp) and
// the path-shape filter (shape_localizer.hpp) run side by side on the same odometry, and the
// robot counts as localized only where both put it at one place. Each model alone is confident
// but wrong on graphs that were not made from the drive, in different ways: corner matching
// where the graph's junctions are not where the robot perceives corners (a look-alike corner
// sequence elsewhere fits better), the shape filter where some stretch of corridor happens to
// follow the last metres of heading. Where they agree, both explanations hold at once; where
// they do not, at most one of them is right, and the robot is told it does not know.
// docs/localization.md ("Cross-checked estimate") gives the measurements behind the rule.
//
// Streaming use like RouteLocalizer: add() samples in time order, estimate() at any time.
// Frames: samples in the odometry frame; estimates on the graph given, in its local frame.
#include <cstddef>
#include <optional>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/localization/shape_localizer.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::localization {

struct CrossCheckOptions {
  LocalizerOptions corners;  ///< the corner-matching engine's options (its `confident` is not used)
  ShapeOptions shape;        ///< the path-shape engine's options (its `confident` is not used)
  /// Metres: the two engines' estimates agree when their positions are at most this far apart.
  /// 3 m: what a robot means by "here" (and the evaluation's position tolerance); agreement
  /// within 6 m let near misses through (docs/localization.md).
  double agree_m = 3.0;
  /// Confidence at or above which an estimate counts as localized.
  double confident = 0.5;
};

/// The combination of two estimates, each possibly missing, as CrossCheckLocalizer::estimate()
/// makes it; public for tests. Agreeing (both present, positions at most agree_m apart): the
/// corner engine's estimate (its position, corridor and junction)
/// with the higher of the two confidences. Otherwise
/// the more confident estimate with confidence min(c_corners, c_shape, 1 - max(c_corners,
/// c_shape)), which is at most 0.5: when the engines point to different places, or one of them
/// has no estimate yet, at most one can be right and neither is confirmed. nullopt when both
/// are missing.
std::optional<Estimate> cross_check(const std::optional<Estimate>& by_corners, const std::optional<Estimate>& by_shape,
                                    double agree_m);

class CrossCheckLocalizer {
 public:
  /// The topology must outlive the localizer. Throws ContractError on invalid options (either
  /// engine's, or agree_m not positive and finite) or a topology without junctions.
  explicit CrossCheckLocalizer(const model::Topology& topology, const CrossCheckOptions& options = {});

  /// Feeds the next odometry sample to both engines (time order). Cost: the two engines'.
  void add(const drives::Sample& sample);
  /// cross_check() of the two engines' estimates now; nullopt before either has one.
  std::optional<Estimate> estimate() const;
  /// estimate() first, then the places either engine's alternatives() hold more than agree_m
  /// from the places already listed, each with confidence min(c, 1 - max(c, c_best)) (not
  /// confirmed by the other engine, so at most 0.5), best first; at most k (0 gives none).
  std::vector<Estimate> alternatives(std::size_t k) const;
  /// Both engines back to the uniform belief.
  void reset();

  /// The corner engine's generalizer (the trace's corners).
  const RouteGeneralizer& generalizer() const { return corners_.generalizer(); }
  const RouteLocalizer& by_corners() const { return corners_; }
  const ShapeLocalizer& by_shape() const { return shape_; }
  const CrossCheckOptions& options() const { return options_; }

 private:
  CrossCheckOptions options_;
  RouteLocalizer corners_;
  ShapeLocalizer shape_;
};

}  // namespace routegraph::localization
