// The sequence closure: the last few corners, each a new place made straight from the one
// before, are matched as a whole against paths of known corridors, with the localizer's length
// and angle fits (docs/place-integration.md, "Sequence closure"). A single corner's position
// says little after a long unknown stretch; three segments and two turns that fit one known
// path, and no other nearly as well, say a lot.
#include <algorithm>
#include <cmath>

#include "hypothesis.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::integration::detail {
namespace {

constexpr double kHeadingGateDeg = 60.0;  // a segment's direction may be this far off its corridor's
constexpr double kPrune = 0.1;  // paths below this share of sequence_min_fit cannot be second either

/// The recent corners to be matched: places p_0..p_m (the last m + 1 places of the hypothesis),
/// segment i (1..m) ending at p_i with its measured length and map direction, turns at p_1..p_{m-1}.
struct Tail {
  std::vector<int> places;
  std::vector<double> lengths, directions, turns;  // index i = at/into p_i; [0] unused
  std::vector<std::size_t> corners;
  int base = 0;  // places [0, base) are the known ones a path may use
};

/// Counts the trailing fresh steps of `h`.
std::size_t fresh_steps(const Hypothesis& h) {
  std::size_t fresh = 0;
  while (fresh < h.steps.size() && h.steps[h.steps.size() - 1 - fresh].fresh) ++fresh;
  return fresh;
}

/// The last m + 1 fresh steps as a tail; false if they are not the last places made or too few
/// places are left to match them against.
bool make_tail(const Hypothesis& h, std::size_t m, Tail& tail) {
  const std::size_t first = h.steps.size() - m - 1;
  tail.base = static_cast<int>(h.places.size() - m - 1);
  if (tail.base < 2) return false;
  for (std::size_t i = 0; i <= m; ++i) {
    const Step& s = h.steps[first + i];
    if (s.place != tail.base + static_cast<int>(i)) return false;  // not the last places made
    tail.places.push_back(s.place);
    tail.corners.push_back(s.corner);
    tail.lengths.push_back(s.length);
    tail.turns.push_back(s.angle_deg);
    tail.directions.push_back(i == 0 ? 0.0
                                     : direction_deg(h.places[s.place].pos - h.places[tail.places[i - 1]].pos));
  }
  return true;
}

struct Search {
  const Hypothesis& h;
  const IntegratorOptions& o;
  const Tail& tail;
  std::vector<std::vector<int>> adjacent;  // known places' known neighbours (edge indices)
  Vec2 end_pos;
  double radius;  // metres, the position tolerance
  std::vector<int> path, best_path;
  double best = 0.0, second = 0.0;  // fit products of the best and the second best path

  void consider(double score) {
    if (score > best) {
      second = best;
      best = score;
      best_path = path;
    } else {
      second = std::max(second, score);
    }
  }

  /// Extends `path` (ending at place path.back(), segments 1..path.size()-1 matched).
  void extend(double score) {
    const std::size_t i = path.size();  // the segment to match next
    if (i == tail.places.size()) {
      // The path must end where the corner is, within sequence_gate tolerance radii; beyond
      // that a path is neither a candidate nor a competitor.
      if ((h.places[path.back()].pos - end_pos).norm() <= o.sequence_gate * radius) consider(score);
      return;
    }
    const int from = path.back();
    for (const int e : adjacent[from]) {
      const Edge& edge = h.edges[e];
      const int to = edge.a == from ? edge.b : edge.a;
      const Vec2 d = h.places[to].pos - h.places[from].pos;
      if (d.norm() < 1.0) continue;
      const double along = direction_deg(d);
      if (std::fabs(wrap_deg(along - tail.directions[i])) > kHeadingGateDeg) continue;
      double fit = length_fit(o, tail.lengths[i], edge.length);
      if (i >= 2) {  // the turn at `from` between the corridor before and this one
        const double turn = wrap_deg(along - direction_deg(h.places[from].pos - h.places[path[i - 2]].pos));
        fit *= angle_fit(o, tail.turns[i - 1], turn);
      }
      if (score * fit < kPrune * o.sequence_min_fit) continue;
      path.push_back(to);
      extend(score * fit);
      path.pop_back();
    }
  }
};


/// Matches the last m segments; true if a branch was added to `out`.
bool match_tail(const Hypothesis& h, std::size_t m, const CornerEvent& corner, const IntegratorOptions& o,
                std::vector<Hypothesis>& out);

}  // namespace

void sequence_closure(const Hypothesis& h, const CornerEvent& corner, const IntegratorOptions& o,
                      std::vector<Hypothesis>& out) {
  const std::size_t fresh = fresh_steps(h);
  if (fresh < o.min_sequence_segments + 1) return;
  // The longest sequence the tail and the options allow (a shorter one as a fallback made
  // look-alike merges, e.g. in the figure-eight test).
  match_tail(h, std::min(fresh - 1, o.sequence_segments), corner, o, out);
}

namespace {

bool match_tail(const Hypothesis& h, std::size_t m, const CornerEvent& corner, const IntegratorOptions& o,
                std::vector<Hypothesis>& out) {
  Tail tail;
  if (!make_tail(h, m, tail)) return false;
  Search search{h, o, tail, std::vector<std::vector<int>>(static_cast<std::size_t>(tail.base)), {}, 0.0, {}, {}};
  bool any = false;
  for (std::size_t e = 0; e < h.edges.size(); ++e) {
    const Edge& edge = h.edges[e];
    if (edge.a >= tail.base || edge.b >= tail.base) continue;
    search.adjacent[edge.a].push_back(static_cast<int>(e));
    search.adjacent[edge.b].push_back(static_cast<int>(e));
    any = true;
  }
  if (!any) return false;
  search.end_pos = h.places[tail.places.back()].pos;
  search.radius = std::max(o.min_radius_m, o.drift_per_m * h.drift_m);
  for (int q = 0; q < tail.base; ++q) {
    search.path = {q};
    search.extend(1.0);
  }
  // The path must fit the corners well and much better than any other path near them.
  if (search.best < o.sequence_min_fit || search.best < o.sequence_margin * search.second) return false;

  const std::vector<int>& q = search.best_path;
  const int base = tail.base;
  auto mapped = [&](int p) { return p >= base ? q[static_cast<std::size_t>(p - base)] : p; };
  Hypothesis n = h;
  std::vector<Edge> moved;
  std::vector<Edge> kept;
  for (const Edge& e : n.edges) (e.a < base && e.b < base ? kept : moved).push_back(e);
  n.edges = std::move(kept);
  for (const Edge& e : moved) add_link(n, mapped(e.a), mapped(e.b), e.length, e.width);
  for (Visit& v : n.visits) v.place = mapped(v.place);
  for (Step& s : n.steps) {
    if (s.place >= base) {
      s.place = mapped(s.place);
      s.fresh = false;
    }
  }
  if (n.stub >= base) n.stub = mapped(n.stub);
  n.places.resize(static_cast<std::size_t>(base));
  for (const int place : q) n.places[place].weight += 1.0;
  for (const std::size_t c : tail.corners) n.closures.push_back(c);
  // Re-anchor on the last segment: its measured direction becomes the known corridor's.
  const Vec2 end = n.places[q[m]].pos;
  n.phi += model::wrap_angle(model::deg_to_rad(direction_deg(end - n.places[q[m - 1]].pos) - tail.directions[m]));
  n.shift = end - rotate(corner.odom, n.phi);
  n.last = q[m];
  n.loose = false;
  n.start = end;
  n.drift_m = 0.0;
  // The m + 1 corners are not new places after all: their new-place factors are refunded.
  push(out, std::move(n), search.best / std::pow(o.new_place_factor, static_cast<double>(m + 1)));
  return true;
}

}  // namespace

}  // namespace routegraph::integration::detail
