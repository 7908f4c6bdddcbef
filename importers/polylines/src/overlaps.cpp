// Collinear overlaps of different segments (issue #16, bounded work): segments of any lines
// that lie along one straight line and overlap each other are replaced, for noding, by one
// carrier polyline through all their end points sorted along the line, and their attributes
// and provenance are swept over the carrier's pieces once, instead of being noded pairwise
// (each overlapping pair at its midpoint: n^2 / 2 points, and a vertex sequence of length k
// for a segment overlapping k others).
#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

#include "internal.hpp"

namespace routegraph::importers::detail {
namespace {

constexpr double kOnLine = 1e-7;   // metres: an end this close to the carrier's line lies on it
constexpr double kOverlap = 1e-9;  // metres: segments overlapping by less only touch
constexpr double kAngle = 1e-6;    // radians: directions this close are candidates for one line
// Directions are angles in [kFirstAngle, kFirstAngle + pi): a segment's two directions are one.
// The cut is at an odd angle (about 7.07 degrees) so that no axis-parallel line straddles it;
// lines straddling it are only not grouped (noded as before).
constexpr double kFirstAngle = 0.12345;
constexpr double kPi = 3.14159265358979323846;

struct Candidate {
  std::uint32_t line = 0, segment = 0;
  Vec2 a{0.0, 0.0}, b{0.0, 0.0};
  double angle = 0.0, length = 0.0;
  double lo = 0.0, hi = 0.0;  // parameters along the group's reference line
};

double direction_angle(const Vec2& a, const Vec2& b) {
  double angle = std::atan2(b.y() - a.y(), b.x() - a.x());
  while (angle < kFirstAngle) angle += kPi;
  while (angle >= kFirstAngle + kPi) angle -= kPi;
  return angle;
}

struct Group {  // a range of the sorted candidates (not a copy: a group can hold half of them)
  const Candidate* first;
  std::size_t count;
  std::size_t size() const { return count; }
  const Candidate* begin() const { return first; }
  const Candidate* end() const { return first + count; }
  const Candidate& operator[](std::size_t i) const { return first[i]; }
};

// Splits `group` (candidates of one level and layer, similar directions) into sets lying on one
// straight line within kOnLine, and those into connected sets of positive overlaps; appends every
// set that holds two different pieces.
void split_group(const Group group, const std::vector<CleanLine>& lines, std::vector<CollinearOverlap>& out) {
  if (group.size() < 2) return;
  const Candidate& longest = *std::max_element(group.begin(), group.end(), [](const Candidate& x, const Candidate& y) {
    return x.length < y.length;
  });
  const Vec2 direction = (longest.b - longest.a).normalized();
  std::vector<std::pair<double, std::uint32_t>> offsets;  // (offset from the origin, index)
  for (std::uint32_t i = 0; i < group.size(); ++i) {
    const double at_a = model::cross(direction, group[i].a), at_b = model::cross(direction, group[i].b);
    if (std::abs(at_a - at_b) <= kOnLine) offsets.emplace_back(at_a, i);
  }
  std::sort(offsets.begin(), offsets.end());
  for (std::size_t first = 0; first < offsets.size();) {
    std::size_t last = first + 1;
    while (last < offsets.size() && offsets[last].first - offsets[last - 1].first <= kOnLine) ++last;
    if (last - first >= 2) {
      // One straight line: the longest member's; members with an end farther from it stay out.
      std::vector<Candidate> on_line;
      for (std::size_t k = first; k < last; ++k) on_line.push_back(group[offsets[k].second]);
      std::sort(on_line.begin(), on_line.end(), [](const Candidate& x, const Candidate& y) {
        return std::tie(x.line, x.segment) < std::tie(y.line, y.segment);
      });
      const Candidate reference = *std::max_element(on_line.begin(), on_line.end(), [](const Candidate& x, const Candidate& y) {
        return x.length < y.length;
      });
      const Vec2 along = (reference.b - reference.a).normalized();
      std::vector<Candidate> kept;
      for (Candidate c : on_line) {
        if (std::abs(model::cross(along, c.a - reference.a)) > kOnLine || std::abs(model::cross(along, c.b - reference.a)) > kOnLine)
          continue;
        const double ta = along.dot(c.a - reference.a), tb = along.dot(c.b - reference.a);
        c.lo = std::min(ta, tb);
        c.hi = std::max(ta, tb);
        kept.push_back(c);
      }
      std::stable_sort(kept.begin(), kept.end(), [](const Candidate& x, const Candidate& y) { return x.lo < y.lo; });
      for (std::size_t s = 0; s < kept.size();) {
        std::size_t e = s + 1;
        double reach = kept[s].hi;
        while (e < kept.size() && kept[e].lo < reach - kOverlap) reach = std::max(reach, kept[e++].hi);
        bool different = false;  // copies of one piece only: left to the same-piece dedupe
        for (std::size_t k = s + 1; k < e && !different; ++k)
          different = !((kept[k].a == kept[s].a && kept[k].b == kept[s].b) || (kept[k].a == kept[s].b && kept[k].b == kept[s].a));
        if (different) {
          CollinearOverlap overlap;
          overlap.level = lines[kept[s].line].level;
          overlap.layer = lines[kept[s].line].layer;
          std::vector<std::tuple<double, double, double>> ends;  // (parameter, x, y)
          for (std::size_t k = s; k < e; ++k) {
            overlap.members.emplace_back(kept[k].line, kept[k].segment);
            for (const Vec2& p : {kept[k].a, kept[k].b}) ends.emplace_back(along.dot(p - reference.a), p.x(), p.y());
          }
          std::sort(ends.begin(), ends.end());
          for (const auto& [t, x, y] : ends)
            if (overlap.points.empty() || !(overlap.points.back() == Vec2(x, y))) overlap.points.emplace_back(x, y);
          std::sort(overlap.members.begin(), overlap.members.end());
          out.push_back(std::move(overlap));
        }
        s = e;
      }
    }
    first = last;
  }
}

}  // namespace

std::vector<CollinearOverlap> find_collinear_overlaps(const std::vector<CleanLine>& lines) {
  std::vector<Candidate> all;
  {
    std::size_t count = 0;
    for (const CleanLine& line : lines) count += line.points.empty() ? 0 : line.points.size() - 1;
    all.reserve(count);
  }
  for (std::uint32_t l = 0; l < lines.size(); ++l) {
    const auto& points = lines[l].points;
    for (std::uint32_t k = 0; k + 1 < points.size(); ++k)
      all.push_back({l, k, points[k], points[k + 1], direction_angle(points[k], points[k + 1]), (points[k + 1] - points[k]).norm()});
  }
  std::sort(all.begin(), all.end(), [&](const Candidate& x, const Candidate& y) {
    return std::tie(lines[x.line].level, lines[x.line].layer, x.angle, x.line, x.segment) <
           std::tie(lines[y.line].level, lines[y.line].layer, y.angle, y.line, y.segment);
  });
  std::vector<CollinearOverlap> overlaps;
  for (std::size_t first = 0; first < all.size();) {
    std::size_t last = first + 1;
    const CleanLine& line = lines[all[first].line];
    while (last < all.size() && lines[all[last].line].level == line.level && lines[all[last].line].layer == line.layer &&
           all[last].angle - all[last - 1].angle <= kAngle)
      ++last;
    if (last - first >= 2) split_group({all.data() + first, last - first}, lines, overlaps);
    first = last;
  }
  return overlaps;
}

namespace {

// For every piece of the carrier, the best key among the spans covering it (lowest; nullopt if
// no span has one): one sweep with a heap, O(S log S).
template <class Key>
std::vector<std::optional<Key>> sweep_lowest(const OverlapSpans& overlap, std::optional<Key> (*key)(const Span&, const std::vector<CleanLine>&),
                                             const std::vector<CleanLine>& lines) {
  const std::size_t pieces = overlap.vertices.size() - 1;
  std::vector<std::optional<Key>> best(pieces);
  std::vector<const Span*> by_lo;
  for (const Span& span : overlap.spans) by_lo.push_back(&span);
  std::sort(by_lo.begin(), by_lo.end(), [](const Span* x, const Span* y) { return x->lo < y->lo; });
  using Entry = std::pair<Key, std::uint32_t>;  // (key, hi)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> active;
  std::size_t next = 0;
  for (std::uint32_t i = 0; i < pieces; ++i) {
    for (; next < by_lo.size() && by_lo[next]->lo <= i; ++next)
      if (const auto k = key(*by_lo[next], lines)) active.emplace(*k, by_lo[next]->hi);
    while (!active.empty() && active.top().second <= i) active.pop();
    if (!active.empty()) best[i] = active.top().first;
  }
  return best;
}

std::optional<double> negated_width(const Span& span, const std::vector<CleanLine>& lines) {
  if (const auto& width = lines[span.line].width) return -*width;
  return std::nullopt;
}
std::optional<std::uint32_t> line_with_name(const Span& span, const std::vector<CleanLine>& lines) {
  return lines[span.line].name ? std::optional<std::uint32_t>(span.line) : std::nullopt;
}
std::optional<std::uint32_t> line_with_level(const Span& span, const std::vector<CleanLine>& lines) {
  return lines[span.line].level ? std::optional<std::uint32_t>(span.line) : std::nullopt;
}

}  // namespace

std::vector<Attributes> piece_attributes(const OverlapSpans& overlap, const std::vector<CleanLine>& lines) {
  const std::size_t pieces = overlap.vertices.size() - 1;
  // Directions: how many spans cover each piece two-way, one-way along the carrier, against it.
  std::vector<int> both(pieces + 1, 0), up(pieces + 1, 0), down(pieces + 1, 0);
  for (const Span& span : overlap.spans) {
    auto& count = !lines[span.line].oneway ? both : span.ascending ? up : down;
    ++count[span.lo];
    --count[span.hi];
  }
  const auto width = sweep_lowest<double>(overlap, negated_width, lines);
  const auto name = sweep_lowest<std::uint32_t>(overlap, line_with_name, lines);
  const auto level = sweep_lowest<std::uint32_t>(overlap, line_with_level, lines);
  std::vector<Attributes> result(pieces);
  int b = 0, u = 0, d = 0;
  for (std::size_t i = 0; i < pieces; ++i) {
    b += both[i], u += up[i], d += down[i];
    Attributes& a = result[i];
    a.forward = b > 0 || u > 0;
    a.backward = b > 0 || d > 0;
    if (width[i]) a.width = -*width[i];
    if (name[i]) a.name = lines[*name[i]].name;
    if (level[i]) a.level = lines[*level[i]].level;
    a.layer = overlap.layer;
  }
  return result;
}

void add_overlap_lines(const OverlapSpans& overlap, const std::vector<std::uint32_t>& chain_of_piece,
                       std::vector<std::vector<std::uint32_t>>& chain_lines) {
  const std::size_t pieces = chain_of_piece.size();
  std::vector<std::uint32_t> run_end(pieces);  // the first piece after i in another chain
  for (std::size_t i = pieces; i-- > 0;)
    run_end[i] = static_cast<std::uint32_t>(i + 1 < pieces && chain_of_piece[i + 1] == chain_of_piece[i] ? run_end[i + 1] : i + 1);
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> spans;  // (line, lo, hi)
  for (const Span& span : overlap.spans) spans.emplace_back(span.line, span.lo, span.hi);
  std::sort(spans.begin(), spans.end());
  for (std::size_t s = 0; s < spans.size();) {
    // The line's spans merged into disjoint intervals, each walked run by run: the work is the
    // number of (line, chain) pairs, what the provenance holds anyway.
    const std::uint32_t line = std::get<0>(spans[s]);
    std::uint32_t lo = std::get<1>(spans[s]), hi = std::get<2>(spans[s]);
    for (++s;; ++s) {
      if (s < spans.size() && std::get<0>(spans[s]) == line && std::get<1>(spans[s]) <= hi) {
        hi = std::max(hi, std::get<2>(spans[s]));
        continue;
      }
      for (std::uint32_t i = lo; i < hi; i = run_end[i]) chain_lines[chain_of_piece[i]].push_back(line);
      if (s >= spans.size() || std::get<0>(spans[s]) != line) break;
      lo = std::get<1>(spans[s]);
      hi = std::get<2>(spans[s]);
    }
  }
}

}  // namespace routegraph::importers::detail
