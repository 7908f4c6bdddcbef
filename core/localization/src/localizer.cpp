#include "routegraph/localization/localizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"
#include "internal.hpp"

namespace routegraph::localization {
namespace {

using model::JunctionIndex;
using model::kNone;

using model::angle_difference_deg;
using model::wrap_deg;

}  // namespace

// Collects candidate hypotheses, keeping per junction the one with the largest weight (the
// paper's history h: the maximum over the predecessors). `slot` is a per-junction scratch
// array of kNone that is restored on finish().
class RouteLocalizer::Collector {
 public:
  // storage: a dropped belief's array, reused (its contents are discarded).
  Collector(std::vector<std::uint32_t>& slot, std::vector<RouteLocalizer::Hypothesis>&& storage)
      : slot_(slot), items_(std::move(storage)) {
    items_.clear();
  }
  void offer(JunctionIndex j, double weight, double entry, bool entry_known) {
    if (!(weight > 0.0)) return;
    best_ = std::max(best_, weight);
    std::uint32_t& s = slot_[j];
    if (s == kNone) {
      s = static_cast<std::uint32_t>(items_.size());
      items_.push_back({j, weight, entry, entry_known});
    } else if (weight > items_[s].weight) {
      items_[s] = {j, weight, entry, entry_known};
    }
  }
  RouteLocalizer::Belief finish(double background) {
    for (const auto& h : items_) slot_[h.junction] = kNone;
    return {std::move(items_), background};
  }
  // The largest weight offered so far: a lower bound of the best hypothesis after finish().
  double best() const { return best_; }

 private:
  double best_ = 0.0;
  std::vector<std::uint32_t>& slot_;
  std::vector<RouteLocalizer::Hypothesis> items_;
};

RouteLocalizer::RouteLocalizer(const model::Topology& graph, const LocalizerOptions& options_in)
    : options_(options_in),
      view_(std::make_unique<LocalizationView>(graph, options_.view)),
      topology_(view_->topology()),
      generalizer_(options_.generalizer) {
  places_ = std::make_unique<Places>();
  const LocalizerOptions& options = options_;
  if (graph.junction_count() == 0) throw ContractError("the route graph has no junctions to localize against");
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(options.length.slope) || !positive(options.angle.slope) || !positive(options.short_corridor_m) ||
      !(options.background_mass > 0.0 && options.background_mass < 1.0) || options.max_chain < 1 ||
      !(options.prune_ratio >= 0.0 && options.prune_ratio < 1.0) || !(options.phantom_factor > 0.0) || !(options.wiggle_factor > 0.0) ||
      !(options.missed_junction_factor > 0.0) || !(options.background_factor > 0.0) ||
      !(options.unexplained_factor >= 0.0 && options.unexplained_factor <= 1.0) ||
      !(options.unexplained_prior >= 0.0 && options.unexplained_prior < 1.0) ||
      !(options.unexplained_min >= 0.0 && options.unexplained_min <= options.unexplained_prior))
    throw ContractError("localizer options out of range (see localizer.hpp)");
  scratch_.assign(topology_.junctions().size(), kNone);
  boxes_.reserve(topology_.corridors().size());
  for (const model::DirectedCorridor& corridor : topology_.corridors()) {
    Box box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const model::Vec2& point : corridor.polyline) {
      box.min_x = std::min(box.min_x, point.x());
      box.min_y = std::min(box.min_y, point.y());
      box.max_x = std::max(box.max_x, point.x());
      box.max_y = std::max(box.max_y, point.y());
    }
    boxes_.push_back(box);
  }
  reset();
}

RouteLocalizer::Belief RouteLocalizer::uniform() const {
  const double unexplained = options_.unexplained_factor > 0.0 ? options_.unexplained_prior : 0.0;
  return Belief{{}, (1.0 - unexplained) / static_cast<double>(topology_.junctions().size()), unexplained};
}

void RouteLocalizer::reset() {
  generalizer_ = RouteGeneralizer(options_.generalizer);
  committed_ = 0;
  last_ = uniform();
  previous_ = last_;
  ++belief_version_;
  target_corners_ = static_cast<std::size_t>(-1);
  tentative_corners_ = static_cast<std::size_t>(-1);
}

void RouteLocalizer::add(const drives::Sample& sample) {
  if (generalizer_.add(sample) > 0) commit_confirmed_corners();
  follow_volatile_corner();
}

// The volatile last corner is applied as if it were final, with the angle it had when first
// seen after the last confirmed corner, until its angle has moved by kTentativeStepDeg from that
// (a tenth of the angle tolerance: the estimate does not change visibly, and a 90 degree turn
// costs a few propagations instead of ninety). On beliefs of more than kTentativeHypotheses
// hypotheses (a city-sized graph from a uniform start, where every propagation takes a good
// part of a second and no place is near confident) the step grows in proportion, so that a
// turn costs about as much as on a building. Followed per sample, computed when asked.
void RouteLocalizer::follow_volatile_corner() {
  constexpr double kTentativeStepDeg = 4.0;
  constexpr double kTentativeHypotheses = 50'000.0;
  const auto current = generalizer_.current();
  if (committed_ < 2 || !current || current->first || generalizer_.corners().empty()) return;
  const double step =
      kTentativeStepDeg * std::max(1.0, static_cast<double>(last_.active.size()) / kTentativeHypotheses);
  if (target_corners_ == committed_ && std::abs(current->angle_deg - target_angle_) < step) return;
  target_corners_ = committed_;
  target_angle_ = current->angle_deg;
}

void RouteLocalizer::commit_confirmed_corners() {
  const auto& corners = generalizer_.corners();
  for (; committed_ < corners.size(); ++committed_) {
    const std::size_t i = committed_;
    if (i == 0) continue;  // C_1 starts the drive: its angle is "don't care", the belief stays uniform
    const Step corner{corners[i].angle_deg, corners[i - 1].length_m};
    const bool has_previous = i >= 2;
    const Step previous_corner{corners[i - 1].angle_deg, has_previous ? corners[i - 2].length_m : 0.0};
    Belief next = step(last_, has_previous ? &previous_ : nullptr, corner, has_previous ? &previous_corner : nullptr);
    spare_ = std::move(previous_.active);
    previous_ = std::move(last_);
    last_ = std::move(next);
    ++belief_version_;
  }
  tentative_corners_ = static_cast<std::size_t>(-1);
}

RouteLocalizer::Belief RouteLocalizer::step(const Belief& last, const Belief* previous, const Step& corner,
                                            const Step* previous_corner) const {
  Collector collector(scratch_, std::move(spare_));
  spare_.clear();
  propagate(last, corner, 0.0, collector, options_.phantom_factor, 0.0);
  // One junction seen as two corners (a wide, rounded turn): the two corners together,
  // applied to the belief before the first of them.
  if (previous && previous_corner && corner.before_m < options_.short_corridor_m) {
    const Step merged{wrap_deg(previous_corner->angle_deg + corner.angle_deg), previous_corner->before_m};
    // Two opposite turns that nearly cancel: a wiggle, the robot still in its corridor (the
    // phantom offset then also covers the short piece between them).
    const bool wiggle = std::abs(merged.angle_deg) < options_.generalizer.min_corner_angle_deg;
    propagate(*previous, merged, corner.before_m / 2.0, collector, wiggle ? options_.wiggle_factor : options_.phantom_factor,
              wiggle ? corner.before_m : 0.0);
  }
  Belief result = collector.finish(last.background * options_.background_factor);
  result.unexplained = last.unexplained * options_.unexplained_factor;
  normalise(result);
  return result;
}

double RouteLocalizer::length_fit(double offset, double length) const {
  const double excess = std::max(0.0, std::abs(offset - length) - options_.length_slack_m);
  return options_.length(excess / std::max(length, 1.0));
}

double RouteLocalizer::undershoot_fit(double offset, double length) const {
  return offset <= length + options_.length_slack_m ? 1.0 : length_fit(offset, length);
}

double RouteLocalizer::corner_delay() const {
  return std::max(options_.corner_delay_min_m, options_.corner_delay_per_half_width * generalizer_.half_width());
}

double RouteLocalizer::overshoot_fit(double offset, double length, double allowance) const {
  const double beyond = offset - length - allowance;
  return beyond <= 0.0 ? 1.0 : options_.overshoot(beyond);
}

void RouteLocalizer::propagate(const Belief& from, const Step& corner, double new_entry, Collector& out, double phantom,
                               double phantom_extra_m) const {
  constexpr int kMaxPassed = 64;
  const double alpha = corner.angle_deg;
  const auto transitions = [&](JunctionIndex j, double offset, double weight, bool known) {
    const model::Junction& junction = topology_.junction(j);
    const model::DirectedIndex corridor = junction.out;
    const double length = topology_.corridor(corridor).length;
    const double fit = known ? length_fit(offset, length) : undershoot_fit(offset, length);
    // Correct detection: the corner is the junction at the corridor's end, or a chain of up to
    // max_chain junctions joined by short corridors (chamfered corners, jogs).
    struct Link { model::DirectedIndex corridor; double angle; double passed; int depth; };
    Link stack[16];
    int top = 0;
    stack[top++] = {corridor, 0.0, 0.0, 1};
    while (top > 0) {
      const Link link = stack[--top];
      for (JunctionIndex k : topology_.junctions_out_of(link.corridor)) {
        const model::Junction& next = topology_.junction(k);
        if (next.turn) continue;
        const double turned = wrap_deg(link.angle + next.angle_deg);
        out.offer(k, weight * fit * options_.angle(angle_difference_deg(alpha, turned)), new_entry - link.passed / 2.0,
                  true);
        const double next_length = topology_.corridor(next.out).length;
        if (link.depth < options_.max_chain && next_length < options_.short_corridor_m && top < 16)
          stack[top++] = {next.out, turned, link.passed + next_length, link.depth + 1};
      }
    }
    // Turn within the corridor: into its reverse where the robot turned (undershooting accepted).
    if (auto turn = topology_.turn_junction_of(corridor)) {
      const double w = weight * overshoot_fit(offset, length, options_.length_slack_m) *
                       options_.angle(angle_difference_deg(alpha, 180.0));
      out.offer(*turn, w, known ? std::clamp(length - offset, 0.0, length) + new_entry : 0.0, known);
    }
    // Phantom detection: no such corner, the robot is still in the same corridor.
    out.offer(j, weight * phantom * overshoot_fit(offset, length, options_.length_slack_m), offset + phantom_extra_m,
              known);
  };
  for (const Hypothesis& h : from.active)
    walk(h.junction, h.entry + corner.before_m, h.weight, h.entry_known, options_.length_slack_m, kMaxPassed,
         transitions);

  // The uniform background: the robot may have been anywhere before this corner. Its candidates
  // weigh at most from.background (every fit is at most 1); normalise() prunes every weight at or
  // below prune_ratio times the best, so when the hypotheses so far already put that bound above
  // from.background none of them could survive, and the sweep, linear in the junctions, is
  // skipped (the usual case once converged). Exact: the belief is the same with or without it.
  if (from.background > 0.0 && from.background > out.best() * options_.prune_ratio) {
    const auto junctions = topology_.junctions();
    for (JunctionIndex k = 0; k < junctions.size(); ++k) {
      const model::Junction& junction = junctions[k];
      const double incoming = topology_.corridor(junction.in).length;
      const double turned = junction.turn ? 180.0 : junction.angle_deg;
      const double w = from.background * undershoot_fit(corner.before_m, incoming) *
                       options_.angle(angle_difference_deg(alpha, turned));
      out.offer(k, w, junction.turn ? 0.0 : new_entry, !junction.turn);
    }
  }
}

void RouteLocalizer::normalise(Belief& belief) const {
  const std::size_t n = topology_.junctions().size();
  // Prune first: hypotheses far below the best, or no better than the uniform background,
  // fall back into the background.
  double best = 0.0;
  for (const Hypothesis& h : belief.active) best = std::max(best, h.weight);
  const double floor = std::max(best * options_.prune_ratio, belief.background);
  std::erase_if(belief.active, [&](const Hypothesis& h) { return !(h.weight > floor); });

  double active = 0.0;
  for (const Hypothesis& h : belief.active) active += h.weight;
  const double rest = static_cast<double>(n - belief.active.size());  // junctions on the background
  const double total = active + belief.background * rest + belief.unexplained;
  if (!(total > 0.0) || !std::isfinite(total)) {  // nothing explains the drive: start over
    belief = uniform();
    return;
  }
  for (Hypothesis& h : belief.active) h.weight /= total;
  belief.background /= total;
  active /= total;
  belief.unexplained /= total;
  // "Not explained" never vanishes, so that it can grow back within a few corners.
  if (options_.unexplained_factor > 0.0 && belief.unexplained < options_.unexplained_min) {
    const double scale = (1.0 - options_.unexplained_min) / (1.0 - belief.unexplained);
    for (Hypothesis& h : belief.active) h.weight *= scale;
    belief.background *= scale;
    active *= scale;
    belief.unexplained = options_.unexplained_min;
  }
  // Keep the background's share at least background_mass, so that nothing is ever zero and
  // the belief can move (kidnapped robot).
  if (rest > 0.0 && belief.background * rest < options_.background_mass && active > 0.0) {
    belief.background = options_.background_mass / rest;
    const double keep = std::max(0.0, 1.0 - options_.background_mass - belief.unexplained);
    for (Hypothesis& h : belief.active) h.weight *= keep / active;
  } else if (rest == 0.0) {
    belief.background = options_.background_mass / static_cast<double>(n);  // not part of the sum
  }
}

const RouteLocalizer::Belief& RouteLocalizer::tentative() const {
  const auto current = generalizer_.current();
  const auto& corners = generalizer_.corners();
  if (!current || current->first || corners.empty() || target_corners_ != committed_) return last_;
  if (tentative_corners_ == committed_ && tentative_angle_ == target_angle_) return tentative_;
  const Step corner{target_angle_, corners.back().length_m};
  const bool has_previous = corners.size() >= 2;
  const Step previous_corner{corners.back().angle_deg, has_previous ? corners[corners.size() - 2].length_m : 0.0};
  Belief fresh = step(last_, has_previous ? &previous_ : nullptr, corner, has_previous ? &previous_corner : nullptr);
  spare_ = std::move(tentative_.active);
  tentative_ = std::move(fresh);
  ++belief_version_;
  tentative_corners_ = committed_;
  tentative_angle_ = target_angle_;
  return tentative_;
}

double RouteLocalizer::belief(JunctionIndex j) const {
  if (j >= topology_.junctions().size()) throw ContractError("junction index " + std::to_string(j) + " out of range");
  for (const Hypothesis& h : last_.active)
    if (h.junction == j) return h.weight;
  return last_.background;
}

}  // namespace routegraph::localization
