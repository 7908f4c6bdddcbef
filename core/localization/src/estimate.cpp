// RouteLocalizer's estimate (localizer.hpp): the belief walked forward by the metres driven
// since its last corner, kept between samples and updated instead of rebuilt, and the places
// read off it. The corner update is in localizer.cpp.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "routegraph/error.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/model/planar.hpp"
#include "internal.hpp"

namespace routegraph::localization {
namespace {

using model::JunctionIndex;
using model::kNone;
using model::angle_difference_deg;

// Places whose directions of travel differ by more than this are different estimates.
constexpr double kSameDirectionDeg = 60.0;

}  // namespace

RouteLocalizer::~RouteLocalizer() = default;

double RouteLocalizer::offset_of(const Place& place) const {
  return std::clamp(place.known ? place.base + places_->driven : places_->driven, 0.0, place.length);
}

model::Vec2 RouteLocalizer::position_of(const Place& place) const {
  return topology_.point_at(place.corridor, offset_of(place));
}

double RouteLocalizer::box_distance(model::DirectedIndex a, model::DirectedIndex b) const {
  const Box& p = boxes_[a];
  const Box& q = boxes_[b];
  const double dx = std::max({0.0, p.min_x - q.max_x, q.min_x - p.max_x});
  const double dy = std::max({0.0, p.min_y - q.max_y, q.min_y - p.max_y});
  return std::hypot(dx, dy);
}

void RouteLocalizer::walk_hypothesis(std::uint32_t hi) const {
  Places& p = *places_;
  const Hypothesis& h = p.belief->active[hi];
  Places::Walked& walked = p.walked[hi];
  walked.first = static_cast<std::uint32_t>(p.items.size());
  walked.change = std::numeric_limits<double>::infinity();
  std::uint32_t sequence = 0;
  const double driven = p.driven, delay = p.delay;
  const auto place = [&](JunctionIndex j, double offset, double weight, bool known) {
    const model::Junction& junction = topology_.junction(j);
    const double length = topology_.corridor(junction.out).length;
    Place item{j, junction.out, hi, sequence++, offset - driven, length, weight, weight, known, false, true};
    if (known) {
      // Overshooting the end by less than the corner delay is not punished: the corner that
      // will explain it may not be detected yet. Beyond it the weight falls with every metre.
      item.weight = weight * overshoot_fit(offset, length, delay);
      const double end = length - item.base + delay;  // driven at which it passes the end
      item.past_end = driven > end;
      if (!item.past_end) walked.change = std::min(walked.change, end);
    }
    const auto index = static_cast<std::uint32_t>(p.items.size());
    if (item.past_end) {
      p.past_end.push_back(index);
    } else {
      p.settled_total += item.weight;
      if (p.best_settled_known && (p.best_settled == kNoItem || item.before(p.items[p.best_settled])))
        p.best_settled = index;
    }
    if (p.near_of != kNoItem && box_distance(item.corridor, p.items[p.near_of].corridor) <= options_.same_place_m + 1e-9)
      p.near.push_back(index);
    p.items.push_back(item);
  };
  walk(h.junction, h.entry + driven, h.weight, h.entry_known, delay, 64, place);
  walked.count = static_cast<std::uint32_t>(p.items.size()) - walked.first;
  if (std::isfinite(walked.change)) {
    p.changes.emplace_back(walked.change, hi);
    std::push_heap(p.changes.begin(), p.changes.end(), std::greater<>());
  }
}

void RouteLocalizer::retire_hypothesis(std::uint32_t hi) const {
  Places& p = *places_;
  const Places::Walked& walked = p.walked[hi];
  for (std::uint32_t i = walked.first; i < walked.first + walked.count; ++i) {
    Place& item = p.items[i];
    if (!item.past_end) {
      p.settled_total -= item.weight;
      if (i == p.best_settled) p.best_settled_known = false;
    }
    item.alive = false;
    ++p.dead;
  }
}

void RouteLocalizer::rebuild_places(const Belief& belief, double driven, double delay) const {
  Places& p = *places_;
  p.belief = &belief;
  p.version = belief_version_;
  p.driven = driven;
  p.delay = delay;
  p.items.clear();
  p.past_end.clear();
  p.changes.clear();
  p.near.clear();
  p.near_of = kNoItem;
  p.dead = 0;
  p.walked.assign(belief.active.size(), {});
  p.settled_total = static_cast<long double>(belief.background) *
                        static_cast<long double>(topology_.junctions().size() - belief.active.size()) +
                    belief.unexplained;
  p.best_settled = kNoItem;
  p.best_settled_known = true;
  for (std::uint32_t hi = 0; hi < belief.active.size(); ++hi) walk_hypothesis(hi);
}

void RouteLocalizer::update_places() const {
  const Belief& belief = tentative();
  const auto current = generalizer_.current();
  const double driven = current && !current->first ? current->length_m : 0.0;
  const double delay = corner_delay();
  Places& p = *places_;
  const bool same = p.belief == &belief && p.version == belief_version_ && p.delay == delay;
  if (same && driven == p.driven) return;
  if (!same || driven < p.driven) {
    rebuild_places(belief, driven, delay);
  } else {  // the same belief a little further on
    p.driven = driven;
    // Hypotheses of which a place has just passed its corridor's end: walked again.
    while (!p.changes.empty() && driven > p.changes.front().first) {
      std::pop_heap(p.changes.begin(), p.changes.end(), std::greater<>());
      const auto [change, hi] = p.changes.back();
      p.changes.pop_back();
      if (change != p.walked[hi].change) continue;  // superseded by a newer walk
      retire_hypothesis(hi);
      walk_hypothesis(hi);
    }
    for (std::uint32_t i : p.past_end) {
      Place& item = p.items[i];
      if (item.alive) item.weight = item.weight0 * overshoot_fit(item.base + driven, item.length, delay);
    }
    if (p.dead > p.items.size() / 2 + 1024) {  // mostly replaced items: walk afresh (same result)
      rebuild_places(belief, driven, delay);
    } else if (p.past_end.size() > 2 * (p.items.size() - p.dead) + 1024) {
      std::erase_if(p.past_end, [&](std::uint32_t i) { return !p.items[i].alive; });
    }
  }
  if (!p.best_settled_known) {
    p.best_settled = kNoItem;
    for (std::size_t i = 0; i < p.items.size(); ++i) {
      const Place& item = p.items[i];
      if (item.alive && !item.past_end && (p.best_settled == kNoItem || item.before(p.items[p.best_settled])))
        p.best_settled = i;
    }
    p.best_settled_known = true;
  }
  long double total = p.settled_total;
  p.best = p.best_settled;
  for (std::uint32_t i : p.past_end) {
    const Place& item = p.items[i];
    if (!item.alive) continue;
    total += item.weight;
    if (p.best == kNoItem || item.before(p.items[p.best])) p.best = i;
  }
  p.total = static_cast<double>(total);
}

Estimate RouteLocalizer::place_estimate(std::size_t seed, const std::vector<std::uint32_t>* among,
                                        std::vector<char>* taken) const {
  const Places& p = *places_;
  const Place& first = p.items[seed];
  Estimate best;
  best.corridor = first.corridor;
  best.junction = first.junction;
  best.offset_known = first.known;
  best.offset = offset_of(first);
  best.position = position_of(first);
  const double best_heading = heading_at(best.corridor, best.offset);
  double weight = 0.0;
  model::Vec2 weighted_position(0.0, 0.0);
  const auto consider = [&](std::size_t m) {
    if (taken && (*taken)[m]) return;
    const Place& other = p.items[m];
    if (!other.alive || other.known != first.known) return;
    model::Vec2 position;
    if (first.known) {
      // One place: near in the plane and driven the same way, whichever corridor of a
      // junction's area it is counted on. Every position lies in its corridor's box.
      if (box_distance(other.corridor, first.corridor) > options_.same_place_m + 1e-9) return;
      position = position_of(other);
      if ((position - best.position).norm() > options_.same_place_m) return;
      if (angle_difference_deg(heading_at(other.corridor, offset_of(other)), best_heading) > kSameDirectionDeg) return;
    } else {
      if (other.corridor != first.corridor) return;
      position = position_of(other);
    }
    if (taken) (*taken)[m] = 1;
    weight += other.weight;
    weighted_position += other.weight * position;
  };
  if (among) for (std::uint32_t m : *among) consider(m);
  else for (std::size_t m = 0; m < p.items.size(); ++m) consider(m);
  // The place's expected position; corridor and offset stay the strongest hypothesis's.
  if (best.offset_known && weight > 0.0) best.position = weighted_position / weight;
  best.confidence = p.total > 0.0 ? std::min(1.0, weight / p.total) : 0.0;
  if (!view_->identity()) {  // back onto the graph the caller gave
    const auto original = view_->to_original(best.corridor, best.offset, topology_.point_at(best.corridor, best.offset));
    best.corridor = original.corridor;
    best.offset = original.offset;
    best.junction = kNone;
    if (!best.offset_known) best.position = view_->original().point_at(best.corridor, best.offset);
  }
  return best;
}

double RouteLocalizer::heading_at(model::DirectedIndex corridor, double offset) const {
  const model::Vec2 ahead = topology_.point_at(corridor, offset + 0.5);
  const model::Vec2 behind = topology_.point_at(corridor, offset - 0.5);
  const model::Vec2 d = ahead - behind;
  return model::rad_to_deg(std::atan2(d.y(), d.x()));
}

std::vector<Estimate> RouteLocalizer::alternatives(std::size_t k) const {
  std::vector<Estimate> result;
  if (k == 0 || committed_ < 2) return result;
  update_places();
  Places& p = *places_;
  if (p.best == kNoItem) return result;
  if (k == 1) {
    // The best place only: among the items whose corridor passes near the best one's, found
    // once per best item (kept up to date as hypotheses are walked again: walk_hypothesis).
    if (p.near_of != p.best) {
      p.near.clear();
      const model::DirectedIndex corridor = p.items[p.best].corridor;
      for (std::size_t m = 0; m < p.items.size(); ++m)
        if (p.items[m].alive && box_distance(p.items[m].corridor, corridor) <= options_.same_place_m + 1e-9)
          p.near.push_back(static_cast<std::uint32_t>(m));
      p.near_of = p.best;
    }
    result.push_back(place_estimate(p.best, &p.near, nullptr));
    return result;
  }
  // Each place starts at the strongest item not yet taken (k passes instead of a sort).
  std::vector<char>& taken = taken_;
  taken.assign(p.items.size(), 0);
  while (result.size() < k) {
    std::size_t i = kNoItem;
    for (std::size_t m = 0; m < p.items.size(); ++m)
      if (p.items[m].alive && !taken[m] && (i == kNoItem || p.items[m].before(p.items[i]))) i = m;
    if (i == kNoItem) break;
    result.push_back(place_estimate(i, nullptr, &taken));
  }
  std::stable_sort(result.begin(), result.end(),
                   [](const Estimate& a, const Estimate& b) { return a.confidence > b.confidence; });
  return result;
}

std::optional<Estimate> RouteLocalizer::estimate() const {
  auto best = alternatives(1);
  if (best.empty()) return std::nullopt;
  return best.front();
}

}  // namespace routegraph::localization
