#pragma once
// RouteLoc: absolute self-localization in a route graph from odometry and two side ranges
// (Lankenau, Röfer, Krieg-Brückner, ICRA 2002, section IV). See docs/localization.md for the
// method, every parameter, and where this implementation deviates from the paper and why.
//
// Streaming use: feed samples in time order with add(); query estimate() / alternatives()
// at any time. Frames: samples are in the robot's odometry frame; estimates are on the
// graph (directed corridor + offset) and in the graph's local metric frame.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/corners/generalizer.hpp"
#include "routegraph/localization/view.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::localization {

/// s(x) = 1 / (1 + exp((x - centre) / slope)): close to 1 for small deviations x, falling
/// smoothly through 0.5 at `centre`, never exactly 0.
struct Sigmoid {
  double centre = 1.0;
  double slope = 0.1;
  double operator()(double x) const { return 1.0 / (1.0 + std::exp((x - centre) / slope)); }
};

struct LocalizerOptions {
  GeneralizerOptions generalizer;
  /// The coarser view of the graph that corners are matched against (view.hpp): door spurs,
  /// pillar bubbles, knots and straight-through nodes removed. Estimates are always on the
  /// graph given to the localizer.
  ViewOptions view;
  /// On delta d = max(0, |d - l| - length_slack_m) / l (relative length error of a corridor).
  Sigmoid length{0.30, 0.06};
  /// Metres subtracted from |d - l| first: where the generalizer places a corner is uncertain by
  /// about half a corridor's width, which matters on 3 m corridors and not on 100 m ones. (2 m
  /// let the short corridors of graphs made from real drives all match any short segment.)
  double length_slack_m = 1.0;
  /// On delta alpha in degrees (turn angle of the corner vs the junction's).
  Sigmoid angle{40.0, 7.0};
  /// How far a hypothesis may overshoot its corridor's end before it is punished: a corner is
  /// only known once the generalizer has seen a stretch of the next segment, which takes about
  /// a multiple of its acceptance half-width w. Allowance = max(corner_delay_min_m,
  /// corner_delay_per_half_width * w), metres.
  double corner_delay_min_m = 2.0;
  double corner_delay_per_half_width = 2.5;
  /// On the metres a hypothesis is beyond its corridor's end (after the allowances above): a
  /// robot cannot be there, it must have passed the junction.
  Sigmoid overshoot{3.0, 1.0};
  /// Degrees: junctions this close to straight on can be passed without a detected corner
  /// (the paper's "missed junction").
  double straight_tolerance_deg = 60.0;
  /// Factor per junction passed without a corner.
  double missed_junction_factor = 0.9;
  /// Factor for "this corner does not exist" (the paper's phantom detection).
  double phantom_factor = 0.1;
  /// Factor for "these two corners do not exist" when two corners closer than short_corridor_m
  /// together turn by less than the generalizer's min_corner_angle_deg (opposite turns that
  /// cancel, or a gentle bend split in two): a wiggle (swerving around people, a corridor
  /// shifted by a door frame), less unlikely than one phantom corner (phantom_factor, which the
  /// pair cost before this option). 0.6: measured best of 0.1-1 on the Radish buildings.
  double wiggle_factor = 0.6;
  /// Metres: corridors shorter than this may be driven through inside one detected corner
  /// (chamfered corners, jogs), and two corners this close may be one junction (wide turns).
  /// 4 m: jogs are 3-4 m; 6 m chained through the knots of 4-6 m corridors of real buildings.
  double short_corridor_m = 4.0;
  /// Junctions joined into one detected corner at most.
  int max_chain = 3;
  /// Share of the belief kept uniform over all junctions, so that the belief can move when
  /// the robot is carried elsewhere (kidnapped robot) and nothing is ever exactly zero.
  double background_mass = 1e-3;
  /// Per corner, the uniform background explains a corner this well (keeps it from growing
  /// against hypotheses that keep matching).
  double background_factor = 0.1;
  /// Per corner, the "this drive is not explained by the graph" alternative explains a corner
  /// this well (a corner of a part the graph lacks, a graph drawn differently from what the
  /// robot perceives). It is one more hypothesis besides the junctions and takes part in every
  /// confidence: while the hypotheses on the graph fit the corners worse than this, it grows
  /// and none of them can become confident, so a robot on a graph that does not match its drive
  /// knows that it does not know. 0 switches it off. 0.6 (measured, docs/localization.md):
  /// higher values made the robot unsure on long halls past many side corridors, where the true
  /// hypothesis pays the missed-junction factor at every one.
  double unexplained_factor = 0.6;
  /// Its share of the belief at the start (about one junction's) and at least ever after, so
  /// that it can grow back within a few corners once the drive leaves what the graph explains.
  double unexplained_prior = 1e-3;
  double unexplained_min = 1e-3;
  /// Hypotheses below this fraction of the best one are dropped (cost after convergence).
  double prune_ratio = 1e-5;
  /// Confidence at or above which an estimate counts as localized.
  double confident = 0.5;
  /// Metres: places this close in the plane whose directions of travel agree within 60 deg are
  /// one place (on whichever corridors), and their weights add up in the confidence. 8 m: graphs
  /// made from real drives have a hallway driven twice as two legs 1-2 m apart and knots of
  /// 3-5 m corridors at a junction, whose hypotheses are one place for the robot.
  double same_place_m = 8.0;
};

/// Where the robot is believed to be.
struct Estimate {
  model::DirectedIndex corridor = model::kNone;  ///< directed corridor of the localizer's graph
  /// How it was entered: a junction of view() (kNone when the view is not the graph itself).
  model::JunctionIndex junction = model::kNone;
  double offset = 0.0;       ///< metres from the corridor's start, clamped to [0, length]
  bool offset_known = true;  ///< false: the corridor is believed but not where on it
  /// Metres, graph's local frame: the belief-weighted mean position of the hypotheses that make
  /// up this place (within same_place_m, same direction), so in a hall driven along several
  /// parallel legs it lies between them; point_at(corridor, offset) is the strongest one's.
  model::Vec2 position{0.0, 0.0};
  double confidence = 0.0;   ///< [0, 1]: share of the belief at this place
};

class RouteLocalizer {
 public:
  /// The topology must outlive the localizer. Throws ContractError on invalid options or a
  /// topology without junctions.
  explicit RouteLocalizer(const model::Topology& topology, const LocalizerOptions& options = {});
  ~RouteLocalizer();
  RouteLocalizer(const RouteLocalizer&) = delete;
  RouteLocalizer& operator=(const RouteLocalizer&) = delete;

  /// Feeds the next odometry sample (time order). Cost: the generalizer's (constant) plus, when
  /// a corner is confirmed, one propagation, linear in the number of junctions.
  void add(const drives::Sample& sample);

  /// Best estimate now; nullopt before the first corner gives the belief any shape. Cost: after
  /// a corner or when a hypothesis reaches its corridor's end, linear in the hypotheses; else
  /// linear in the hypotheses already past their corridor's end plus those near the best one
  /// (constant once the belief has converged).
  std::optional<Estimate> estimate() const;
  /// Up to k estimates at distinct places (see LocalizerOptions::same_place_m), best first.
  /// Cost for k > 1: k passes over the hypotheses.
  std::vector<Estimate> alternatives(std::size_t k) const;
  /// Back to the uniform belief (global localization).
  void reset();
  /// Restarts where the robot leaves `position` (graph frame, metres) along any corridor of
  /// view() that passes within radius_m, all such corridors equally likely (out of a lift onto
  /// this level: levels.hpp); the corner detection starts afresh there. No corridor that near:
  /// as reset(). Defined in levels.cpp.
  void restart_at(const model::Vec2& position, double radius_m = 1.0);

  const RouteGeneralizer& generalizer() const { return generalizer_; }
  /// The topology that corners are matched against: LocalizerOptions::view of the graph given
  /// (that graph itself when the view changes nothing). belief() indexes its junctions.
  const model::Topology& view() const { return topology_; }
  /// Corners taken into the belief so far.
  std::size_t corners_used() const { return committed_; }
  /// Explicit hypotheses in the last committed belief (the rest is the uniform background).
  std::size_t active_hypotheses() const { return last_.active.size(); }
  const LocalizerOptions& options() const { return options_; }
  /// Belief in junction j of view() after the last confirmed corner (explicit hypothesis or the uniform
  /// background): > 0 for every junction; the junctions' beliefs and unexplained() sum to 1.
  /// Linear in the number of explicit hypotheses.
  double belief(model::JunctionIndex j) const;
  /// Share of the belief (after the last confirmed corner) on "the graph does not explain the
  /// drive", in [0, 1); 0 with unexplained_factor 0.
  double unexplained() const { return last_.unexplained; }

  struct Hypothesis {
    model::JunctionIndex junction = 0;
    double weight = 0.0;
    double entry = 0.0;        ///< metres: offset on junction.out where the segment began
    bool entry_known = true;
  };
  struct Belief {
    std::vector<Hypothesis> active;
    double background = 0.0;   ///< weight of every junction not in `active`
    double unexplained = 0.0;  ///< weight of "the graph does not explain the drive"
  };

 private:
  struct Step {  // what a corner tells: its turn and the straight length driven before it
    double angle_deg;
    double before_m;
  };
  class Collector;
  Belief step(const Belief& last, const Belief* previous, const Step& corner, const Step* previous_corner) const;
  void propagate(const Belief& from, const Step& corner, double new_entry, Collector& out, double phantom,
                 double phantom_extra_m) const;
  template <typename Emit>
  void walk(model::JunctionIndex j, double offset, double weight, bool known, double slack, int depth,
            const Emit& emit) const;
  double length_fit(double offset, double length) const;
  double undershoot_fit(double offset, double length) const;
  double overshoot_fit(double offset, double length, double allowance) const;
  double corner_delay() const;
  double heading_at(model::DirectedIndex corridor, double offset) const;  // degrees, direction of travel
  void normalise(Belief& belief) const;
  Belief uniform() const;  // the start: uniform over the junctions, unexplained_prior on "not explained"
  void commit_confirmed_corners();
  const Belief& tentative() const;
  // The belief walked forward by the metres driven since its last corner: what estimate()
  // reads, kept between samples and updated instead of rebuilt (localizer.cpp).
  struct Place;
  struct Places;
  struct Box { double min_x, min_y, max_x, max_y; };
  void update_places() const;
  void rebuild_places(const Belief& belief, double driven, double delay) const;
  void walk_hypothesis(std::uint32_t hypothesis) const;
  void retire_hypothesis(std::uint32_t hypothesis) const;
  double offset_of(const Place& place) const;
  model::Vec2 position_of(const Place& place) const;
  // The estimate made of `seed` and the items of `among` (all when null, skipping `taken`) that
  // are the same place; marks them taken.
  Estimate place_estimate(std::size_t seed, const std::vector<std::uint32_t>* among, std::vector<char>* taken) const;
  double box_distance(model::DirectedIndex a, model::DirectedIndex b) const;
  std::unique_ptr<Places> places_;
  mutable std::vector<char> taken_;
  std::vector<Box> boxes_;  // per directed corridor of view()
  mutable std::uint64_t belief_version_ = 0;  // bumped whenever last_ or tentative_ changes

  LocalizerOptions options_;
  std::unique_ptr<LocalizationView> view_;  // before topology_, which refers to its topology
  const model::Topology& topology_;
  RouteGeneralizer generalizer_;
  std::size_t committed_ = 0;  // confirmed corners taken into the belief
  Belief last_, previous_;     // beliefs after the last two of them
  mutable std::vector<std::uint32_t> scratch_;
  // The array of the belief last dropped, for the next step to fill: beliefs of a large graph
  // are tens of MB, and a fresh array per corner and per tentative step page-faults afresh.
  mutable std::vector<Hypothesis> spare_;
  mutable Belief tentative_;
  mutable std::size_t tentative_corners_ = static_cast<std::size_t>(-1);
  mutable double tentative_angle_ = 0.0;
  // The angle the volatile corner is applied with, followed in add() (not when asked), so that
  // the estimate at a sample does not depend on when estimate() was called before.
  std::size_t target_corners_ = static_cast<std::size_t>(-1);
  double target_angle_ = 0.0;
  void follow_volatile_corner();
};

}  // namespace routegraph::localization
