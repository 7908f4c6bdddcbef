// How one map hypothesis explains the next corner: as a new place, as a known place (a loop
// closure, possibly passing known places straight on the way), or as a U-turn in a corridor.
// The weights are the localizer's junction probabilities (docs/place-integration.md).
#include "hypothesis.hpp"

#include <algorithm>
#include <cmath>

#include "routegraph/model/planar.hpp"

namespace routegraph::integration::detail {

double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

double direction_deg(const Vec2& v) { return model::rad_to_deg(std::atan2(v.y(), v.x())); }

Vec2 rotate(const Vec2& v, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// The localizer's length fit: measured vs expected corridor length (metres).
double length_fit(const IntegratorOptions& o, double measured, double expected) {
  const double delta = std::max(0.0, std::fabs(measured - expected) - o.localizer.length_slack_m);
  return o.localizer.length(delta / std::max(expected, 1.0));
}

/// The localizer's angle fit between two directions (degrees).
double angle_fit(const IntegratorOptions& o, double a_deg, double b_deg) {
  return o.localizer.angle(std::fabs(wrap_deg(a_deg - b_deg)));
}

namespace {

constexpr double kMinLog = -700.0;  // log of a factor that is as good as zero

/// Whether place `at` has a corridor within 30 deg of the direction towards place `towards`.
bool parallel_corridor(const Hypothesis& h, int at, int towards) {
  const Vec2 d = h.places[towards].pos - h.places[at].pos;
  if (d.norm() < 1.0) return false;
  for (const Edge& e : h.edges) {
    if (e.a != at && e.b != at) continue;
    const int other = e.a == at ? e.b : e.a;
    if (other == towards) continue;
    const Vec2 f = h.places[other].pos - h.places[at].pos;
    if (f.norm() < 1.0) continue;
    if (std::fabs(wrap_deg(direction_deg(d) - direction_deg(f))) < 30.0) return true;
  }
  return false;
}

struct Passed {
  int place;
  double along;  // metres from the segment's start
};

/// Known places within lateral_m of the segment s -> e, strictly between its ends, in order;
/// `skip_a`, `skip_b` excluded.
std::vector<Passed> passed_places(const Hypothesis& h, const Vec2& s, const Vec2& e, int skip_a, int skip_b,
                                  const IntegratorOptions& o) {
  std::vector<Passed> out;
  const Vec2 d = e - s;
  const double length = d.norm();
  if (length < 2.0 * o.lateral_m) return out;
  const Vec2 u = d / length;
  for (int q = 0; q < static_cast<int>(h.places.size()); ++q) {
    if (q == skip_a || q == skip_b) continue;
    const Vec2 r = h.places[q].pos - s;
    const double along = r.dot(u);
    if (along <= o.lateral_m || along >= length - o.lateral_m) continue;
    if (std::fabs(u.x() * r.y() - u.y() * r.x()) < o.lateral_m) out.push_back({q, along});
  }
  std::sort(out.begin(), out.end(), [](const Passed& x, const Passed& y) { return x.along < y.along; });
  return out;
}

/// Factor for passing `passed` straight: the localizer's missed-junction factor per place, its
/// phantom factor for a dead end (where the robot once turned around: no corridor goes on).
double passing_factor(const Hypothesis& h, const std::vector<Passed>& passed, const IntegratorOptions& o) {
  double f = 1.0;
  for (const Passed& p : passed)
    f *= h.places[p.place].dead_end ? o.localizer.phantom_factor : o.localizer.missed_junction_factor;
  return f;
}

/// A straight segment through `chain` (place indices, in driving order) measured `measured`
/// metres from `chain.front()` to `chain.back()`: the expected length if every link is a known
/// corridor (nullopt otherwise) and the links' share of it.
struct ChainFit {
  bool known = true;
  std::vector<double> shares;  // expected (or geometric) length per link, metres
  double total = 0.0;
};

ChainFit chain_fit(const Hypothesis& h, const std::vector<int>& chain) {
  ChainFit fit;
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const int e = h.find_edge(chain[i - 1], chain[i]);
    const double l = e >= 0 ? h.edges[e].length : (h.places[chain[i]].pos - h.places[chain[i - 1]].pos).norm();
    fit.known = fit.known && e >= 0;
    fit.shares.push_back(l);
    fit.total += l;
  }
  return fit;
}

/// Adds the chain's links with `measured` metres spread over them in proportion to the fit.
void add_chain(Hypothesis& h, const std::vector<int>& chain, const ChainFit& fit, double measured, double width) {
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const double share = fit.total > 0 ? fit.shares[i - 1] / fit.total : 1.0 / static_cast<double>(chain.size() - 1);
    add_link(h, chain[i - 1], chain[i], std::max(0.1, measured * share), width);
  }
}

/// Visits of the places passed on the segment that ends at `corner`.
void add_passed_visits(Hypothesis& h, const std::vector<Passed>& passed, const CornerEvent& corner,
                       double map_length) {
  const double start = corner.odometer - corner.length;
  const double scale = map_length > 0 ? corner.length / map_length : 1.0;
  for (const Passed& p : passed) h.visits.push_back({start + p.along * scale, p.place});
}

/// If place `p` lies on a corridor's interior (within lateral_m, not near its ends, not one of
/// `last`'s), splits that corridor there and returns true: a junction passed straight before.
bool split_corridor_at(Hypothesis& h, int p, int last, const IntegratorOptions& o) {
  const Vec2 x = h.places[p].pos;
  for (std::size_t i = 0; i < h.edges.size(); ++i) {
    const Edge e = h.edges[i];
    if (e.a == last || e.b == last) continue;
    const Vec2 a = h.places[e.a].pos, d = h.places[e.b].pos - a;
    const double length = d.norm();
    if (length < 2.0 * o.lateral_m) continue;
    const Vec2 u = d / length, r = x - a;
    const double along = r.dot(u);
    if (along <= o.lateral_m || along >= length - o.lateral_m) continue;
    if (std::fabs(u.x() * r.y() - u.y() * r.x()) >= o.lateral_m) continue;
    h.edges.erase(h.edges.begin() + static_cast<std::ptrdiff_t>(i));
    const double share = along / length;
    Edge first = e, second = e;
    first.b = p;
    first.length = e.length * share;
    second.a = e.b;
    second.b = p;
    second.length = e.length * (1.0 - share);
    first.id.clear();
    second.id.clear();
    for (Edge* part : {&first, &second}) {
      if (part->a > part->b) std::swap(part->a, part->b);
      h.edges.push_back(*part);
    }
    return true;
  }
  return false;
}

/// The first place: remembers the drive's first segment as a stub. Any later place on the
/// stub's line beyond the start is the other end of its corridor: joins them.
void update_stub(Hypothesis& h, int place, bool first_place, const CornerEvent& corner, const IntegratorOptions& o) {
  if (first_place) {
    const Vec2 d = h.start - h.places[place].pos;
    if (d.norm() < 1.0) return;
    h.stub = place;
    h.stub_dir = d / d.norm();
    h.stub_m = d.norm();
    return;
  }
  if (h.stub < 0 || place == h.stub) return;
  const Vec2 r = h.places[place].pos - h.places[h.stub].pos;
  const double along = r.dot(h.stub_dir);
  if (along < h.stub_m - o.lateral_m) return;
  if (std::fabs(h.stub_dir.x() * r.y() - h.stub_dir.y() * r.x()) >= o.lateral_m) return;
  add_link(h, h.stub, place, along, corner.width);
  h.stub = -1;
}

struct Context {
  const Hypothesis& h;
  const CornerEvent& corner;
  const IntegratorOptions& o;
  Vec2 p;            // the corner in the map frame
  Vec2 measured;     // direction of the incoming segment in the map frame (odometry, rotated)
  double radius;     // metres, position tolerance
  bool has_direction;

  double position_fit(int q) const {
    const double d = (h.places[q].pos - p).norm() / radius;
    return localization::Sigmoid{1.0, o.position_slope}(d);
  }
  double direction_fit(const Vec2& from, const Vec2& to) const {
    if (!has_direction || (to - from).norm() < 1.0) return 1.0;
    return angle_fit(o, direction_deg(measured), direction_deg(to - from));
  }
  std::vector<int> chain_to(int target, const std::vector<Passed>& passed) const {
    std::vector<int> chain;
    if (!h.loose && h.last >= 0) chain.push_back(h.last);
    for (const Passed& q : passed) chain.push_back(q.place);
    chain.push_back(target);
    return chain;
  }
  /// Metres of the measured segment that lie on the chain (after a U-turn, the stretch from
  /// the turning point to the chain's first place is not part of it).
  double on_chain(const Hypothesis& with, const std::vector<int>& chain) const {
    if (!h.loose || chain.empty()) return corner.length;
    return std::max(0.0, corner.length - (with.places[chain.front()].pos - h.start).norm());
  }
};

void closure(const Context& c, int q, std::vector<Hypothesis>& out) {
  const Hypothesis& h = c.h;
  const IntegratorOptions& o = c.o;
  const Vec2 target = h.places[q].pos;
  const int skip = h.loose ? -1 : h.last;
  const auto passed = passed_places(h, h.start, target, skip, q, o);
  const auto chain = c.chain_to(q, passed);
  const ChainFit fit = chain_fit(h, chain);
  const double measured = c.on_chain(h, chain);
  double factor = c.position_fit(q) * c.direction_fit(h.start, target) * passing_factor(h, passed, o);
  // Beyond closure_radius_m, one place of the many within the tolerance is less likely to be
  // this one the wider the tolerance is.
  factor *= std::min(1.0, o.closure_radius_m / c.radius);
  // A dead end is only revisited by turning around there.
  if (h.places[q].dead_end && std::fabs(c.corner.angle_deg) < o.uturn_deg) factor *= o.localizer.phantom_factor;
  if (chain.size() < 2) {
    // back at the place the robot left before turning around
    factor *= length_fit(o, c.corner.length, (target - h.start).norm());
  } else {
    factor *= length_fit(o, measured, fit.total);
    if (!fit.known) {
      factor *= o.new_corridor_factor;
      // A new corridor arriving at q along one that q already has would be that corridor.
      if (h.find_edge(chain[chain.size() - 2], q) < 0 && parallel_corridor(h, q, chain[chain.size() - 2]))
        factor *= o.on_corridor_factor;
    }
  }
  Hypothesis n = h;
  add_chain(n, chain, fit, measured, c.corner.width);
  add_passed_visits(n, passed, c.corner, (target - h.start).norm());
  n.visits.push_back({c.corner.odometer, q});
  n.closures.push_back(c.corner.index);
  add_step(n, c.corner, q, false);
  update_stub(n, q, false, c.corner, o);
  // Re-anchor: after a segment of some length the heading is corrected too (the chord between
  // two known places is a better direction than the odometry's).
  if (c.corner.length >= 3.0 && c.has_direction)
    n.phi += model::wrap_angle(model::deg_to_rad(direction_deg(target - h.start) - direction_deg(c.measured)));
  n.shift = target - rotate(c.corner.odom, n.phi);
  Place& place = n.places[q];
  place.pos = (place.weight * place.pos + c.p) / (place.weight + 1.0);
  place.weight += 1.0;
  n.drift_m = 0.0;
  n.last = q;
  n.loose = false;
  n.start = place.pos;
  push(out, std::move(n), factor);
}

void new_place(const Context& c, const std::vector<std::pair<double, int>>& near, std::vector<Hypothesis>& out) {
  const Hypothesis& h = c.h;
  const IntegratorOptions& o = c.o;
  double factor = o.new_place_factor;
  // A place where one is known already is unlikely, but only as far as the position is known:
  // within crowding_radius_m (after a long unknown stretch, every place within the wide
  // tolerance would otherwise make a new place look impossible and force a closure).
  const double crowding = std::min(c.radius, o.crowding_radius_m);
  for (const auto& [fit, q] : near)
    factor *= 1.0 - localization::Sigmoid{1.0, o.position_slope}((h.places[q].pos - c.p).norm() / crowding);
  Hypothesis n = h;
  const int id = static_cast<int>(n.places.size());
  n.places.push_back({c.p, 1.0, {}, std::fabs(c.corner.angle_deg) >= o.uturn_deg});
  const bool split = split_corridor_at(n, id, h.loose ? -1 : h.last, o);
  if (split) factor *= o.on_corridor_factor;
  const auto passed = passed_places(h, h.start, c.p, h.loose ? -1 : h.last, -1, o);
  add_step(n, c.corner, id, !h.loose && h.last >= 0 && passed.empty() && !split);
  factor *= passing_factor(h, passed, o);
  const auto chain = c.chain_to(id, passed);
  const ChainFit fit = chain_fit(n, chain);
  add_chain(n, chain, fit, c.on_chain(n, chain), c.corner.width);
  add_passed_visits(n, passed, c.corner, (c.p - h.start).norm());
  n.visits.push_back({c.corner.odometer, id});
  update_stub(n, id, h.places.empty() && h.last < 0, c.corner, o);
  n.drift_m += c.corner.length;
  n.last = id;
  n.loose = false;
  n.start = c.p;
  push(out, std::move(n), factor);
}

/// The corner is the rest of the turn at the last place (a wide or chamfered junction that the
/// generalizer split into two corners close together, the localizer's short corridors).
void same_place(const Context& c, std::vector<Hypothesis>& out) {
  const double factor = localization::Sigmoid{0.5 * c.o.localizer.short_corridor_m, 0.4}(c.corner.length);
  if (factor < 1e-3) return;
  Hypothesis n = c.h;
  n.visits.push_back({c.corner.odometer, n.last});
  add_step(n, c.corner, n.last, false);
  n.start = c.p;
  push(out, std::move(n), factor);
}

void uturn(const Context& c, std::vector<Hypothesis>& out) {
  const Hypothesis& h = c.h;
  const IntegratorOptions& o = c.o;
  double factor = 0.5 * o.new_place_factor;  // turning in an unknown corridor: a dead end is as likely
  if (!h.loose && h.last >= 0) {
    for (const Edge& e : h.edges) {
      if (e.a != h.last && e.b != h.last) continue;
      const int other = e.a == h.last ? e.b : e.a;
      if (e.length < c.corner.length + o.localizer.length_slack_m) continue;  // the turn is inside it
      factor = std::max(factor, c.direction_fit(h.places[h.last].pos, h.places[other].pos));
    }
  }
  Hypothesis n = h;
  add_step(n, c.corner, -1, false);
  n.loose = true;
  n.start = c.p;
  n.drift_m += c.corner.length;
  push(out, std::move(n), factor);
}

}  // namespace

void add_link(Hypothesis& h, int a, int b, double length, double width) {
  if (a == b || a < 0 || b < 0) return;
  const int e = h.find_edge(a, b);
  if (e < 0) {
    h.edges.push_back({std::min(a, b), std::max(a, b), length, 1.0, width, width > 0 ? 1.0 : 0.0, {}});
    return;
  }
  Edge& edge = h.edges[e];
  edge.length = (edge.weight * edge.length + length) / (edge.weight + 1.0);
  edge.weight += 1.0;
  if (width > 0) {
    edge.width = (edge.width_weight * edge.width + width) / (edge.width_weight + 1.0);
    edge.width_weight += 1.0;
  }
}

void add_step(Hypothesis& h, const CornerEvent& corner, int place, bool fresh) {
  constexpr std::size_t kKept = 8;  // IntegratorOptions::sequence_segments + 1 at most are needed
  if (h.steps.size() == kKept) h.steps.erase(h.steps.begin());
  h.steps.push_back({corner.index, place, corner.length, corner.angle_deg, fresh});
}

void push(std::vector<Hypothesis>& out, Hypothesis&& h, double factor) {
  h.log_weight += std::max(kMinLog, std::log(std::max(factor, 1e-300)));
  out.push_back(std::move(h));
}

Vec2 Hypothesis::to_map(const Vec2& odom) const { return rotate(odom, phi) + shift; }

int Hypothesis::find_edge(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (edges[i].a == lo && edges[i].b == hi) return static_cast<int>(i);
  return -1;
}

std::vector<Hypothesis> branch(const Hypothesis& h, const CornerEvent& corner, const IntegratorOptions& options) {
  const Vec2 p = h.to_map(corner.odom);
  const double radius = std::max(options.min_radius_m, options.drift_per_m * (h.drift_m + corner.length));
  Context c{h, corner, options, p, rotate(corner.odom - corner.prev_odom, h.phi), radius, corner.length >= 2.0};
  // Known places that could be this one: position fit above a floor, best first.
  std::vector<std::pair<double, int>> near;
  for (int q = 0; q < static_cast<int>(h.places.size()); ++q) {
    if ((h.places[q].pos - p).norm() > 3.0 * radius) continue;
    const double fit = c.position_fit(q);
    if (fit > 1e-4) near.emplace_back(fit, q);
  }
  std::sort(near.begin(), near.end(), std::greater<>());
  std::vector<Hypothesis> out;
  if (corner.first) {  // the start of the drive is no decision point: a segment starts there
    Hypothesis n = h;
    n.loose = true;
    n.last = -1;
    n.start = p;
    out.push_back(std::move(n));
    return out;
  }
  new_place(c, near, out);
  if (options.sequence_segments >= options.min_sequence_segments) {
    const Hypothesis fresh = out.front();
    sequence_closure(fresh, corner, options, out);
  }
  std::size_t tried = 0;
  for (const auto& [fit, q] : near) {
    if (tried == options.candidates) break;
    if (q == h.last && !h.loose) continue;  // a straight segment does not end where it began
    closure(c, q, out);
    ++tried;
  }
  if (!h.loose && h.last >= 0) same_place(c, out);
  if (std::fabs(corner.angle_deg) >= options.uturn_deg) uturn(c, out);
  return out;
}

}  // namespace routegraph::integration::detail
