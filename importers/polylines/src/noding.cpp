// Noding: after this stage, lines meet only at common vertex ids. Shared vertices are found
// with a hash grid (1e-9 m), crossings with routegraph::geometry::intersect (CGAL exact
// predicates), near misses by snapping line ends onto the nearest other line.
#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "internal.hpp"
#include "routegraph/model/disjoint_sets.hpp"
#include "routegraph/geometry/intersect.hpp"
#include "spatial_grid.hpp"

namespace routegraph::importers::detail {
namespace {

constexpr double kShared = 1e-9;    // metres: vertices this close are one vertex
constexpr double kOnVertex = 1e-7;  // metres: a meeting this close to a segment end is at that end
constexpr std::uint32_t kNoVertex = 0xffffffffu;

// Vertex ids in order of creation; get() returns the existing vertex within kShared whose
// level does not conflict with the asking line's (points of different levels on top of each
// other, a lift shaft's landings, stay apart).
class VertexRegistry {
 public:
  explicit VertexRegistry(std::vector<Vec2>& positions) : positions_(positions), grid_(1e-6) {}

  std::uint32_t get(const Vec2& p, int level) {
    std::uint32_t found = kNoVertex;
    grid_.near(p, kShared, [&](std::uint32_t v) {
      if ((positions_[v] - p).norm() <= kShared && !levels_conflict(levels_[v], level) && v < found)
        found = v;  // lowest id: deterministic
    });
    if (found != kNoVertex) {
      if (!levels_[found]) levels_[found] = level;
      return found;
    }
    positions_.push_back(p);
    levels_.push_back(level);
    const auto id = static_cast<std::uint32_t>(positions_.size() - 1);
    grid_.insert(p, id);
    return id;
  }

 private:
  std::vector<Vec2>& positions_;
  std::vector<int> levels_;  // per vertex: the level of the first levelled line through it
  SpatialGrid grid_;
};

// A point to be put into segment `segment` of line `line` at parameter t in (0, 1).
struct Insertion {
  std::uint32_t line = 0, segment = 0;
  double t = 0.0;
  Vec2 point{0.0, 0.0};
  std::uint32_t vertex = kNoVertex;  // known vertex (snapping); else looked up from point
  bool operator<(const Insertion& o) const { return std::tie(line, segment, t) < std::tie(o.line, o.segment, o.t); }
};

void drop_consecutive_duplicates(std::vector<std::uint32_t>& sequence) {
  sequence.erase(std::unique(sequence.begin(), sequence.end()), sequence.end());
}

// A segment of a clean line (8 bytes: a million of them are noded at once), and the piece of
// plane it covers: its end points in a canonical order (so that A-B and B-A are one piece) and
// the level and layer it lies on.
struct SegmentRef {
  std::uint32_t line = 0, segment = 0;
  const Vec2& a(const std::vector<CleanLine>& lines) const { return lines[line].points[segment]; }
  const Vec2& b(const std::vector<CleanLine>& lines) const { return lines[line].points[segment + 1]; }
};
using PieceKey = std::tuple<int, int, double, double, double, double>;
PieceKey piece_key(const CleanLine& line, const Vec2& a, const Vec2& b) {
  const bool a_first = std::tie(a.x(), a.y()) <= std::tie(b.x(), b.y());
  const Vec2& p = a_first ? a : b;
  const Vec2& q = a_first ? b : a;
  return {line.level, line.layer, p.x(), p.y(), q.x(), q.y()};
}

// A line running back and forth along one straight line (refs 0 1 0 2 0 3 ... of one way):
// a maximal run of consecutive segments whose points all lie within kOnVertex of the straight
// line through the run's first segment, turning back at least once. Its segments overlap each
// other; noded pairwise (each overlap at its midpoint) n of them cost n^2 / 2 meetings and
// sequences of n^2 / 2 vertices. Instead the run is replaced by a walk over its own points
// sorted along the line, which covers the same pieces of the line in the same directions:
//   from the run's start s down to the lowest point, up to the highest, down to its end e
//   (for s above e, mirrored), so every piece outside [s, e] is walked both ways, as the run
//   walks it (an even number of times, ending where it began), and every piece within [s, e]
//   from s towards e. A one-way line also walks back (and on again) over the pieces within
//   [s, e] that the run crosses three times or more, i.e. against its way too.
// The walk has at most three times as many points as the run; a run along one piece (a
// bounce between two points) walks exactly as before. Sorting makes it O(n log n).

// The walk replacing points[first .. last] (a run as above), from points[first] to points[last].
// `dir`: the unit direction of the line.
std::vector<Vec2> walk_run(const std::vector<Vec2>& points, std::size_t first, std::size_t last, const Vec2& dir,
                           bool oneway) {
  const Vec2 origin = points[first];
  std::vector<std::pair<double, std::uint32_t>> along;  // (parameter, point index)
  for (std::size_t i = first; i <= last; ++i) along.emplace_back((points[i] - origin).dot(dir), static_cast<std::uint32_t>(i));
  std::sort(along.begin(), along.end());
  std::vector<Vec2> breaks;                 // distinct positions, ascending
  std::vector<std::uint32_t> index_of(last - first + 1);  // point -> breakpoint
  for (const auto& [t, i] : along) {
    if (breaks.empty() || !(points[i] == breaks.back())) breaks.push_back(points[i]);
    index_of[i - first] = static_cast<std::uint32_t>(breaks.size() - 1);
  }
  std::size_t s = index_of[0], e = index_of[last - first];
  if (s > e) {  // mirror, so that the walk from s to e ascends
    std::reverse(breaks.begin(), breaks.end());
    for (auto& k : index_of) k = static_cast<std::uint32_t>(breaks.size() - 1 - k);
    s = breaks.size() - 1 - s;
    e = breaks.size() - 1 - e;
  }
  // Crossings per piece (difference array), for the pieces a one-way run walks back over.
  std::vector<int> crossings(breaks.size() + 1, 0);
  if (oneway)
    for (std::size_t i = first; i < last; ++i) {
      const auto [a, b] = std::minmax(index_of[i - first], index_of[i + 1 - first]);
      ++crossings[a];
      --crossings[b];
    }
  for (std::size_t k = 1; k < crossings.size(); ++k) crossings[k] += crossings[k - 1];
  std::vector<Vec2> walk;
  for (std::size_t k = s + 1; k-- > 0;) walk.push_back(breaks[k]);  // s down to the lowest
  for (std::size_t k = 1; k < breaks.size(); ++k) {                 // up to the highest
    walk.push_back(breaks[k]);
    // At the top of a block of pieces within [s, e] walked three times or more: back and on.
    if (oneway && k <= e && k > s && crossings[k - 1] >= 3 && (k == e || crossings[k] < 3)) {
      std::size_t bottom = k - 1;
      while (bottom > s && crossings[bottom - 1] >= 3) --bottom;
      for (std::size_t j = k; j-- > bottom;) walk.push_back(breaks[j]);
      for (std::size_t j = bottom + 1; j <= k; ++j) walk.push_back(breaks[j]);
    }
  }
  for (std::size_t k = breaks.size() - 1; k-- > e;) walk.push_back(breaks[k]);  // down to e
  return walk;
}

// The line's points with every run back and forth along one straight line walked as above;
// nullopt if the line has none.
std::optional<std::vector<Vec2>> walk_back_and_forth(const CleanLine& line) {
  const auto& points = line.points;
  std::optional<std::vector<Vec2>> result;
  std::size_t copied = 0;  // points[0, copied) are in *result
  for (std::size_t first = 0; first + 1 < points.size();) {
    // The straight line through the run's start and its point farthest from it so far (a
    // first segment of 10 cm whose ends were projected with 1e-10 m of noise would point 1e-9
    // rad off, 1e-7 m at 100 m).
    const Vec2 origin = points[first];
    Vec2 far = points[first + 1];
    std::size_t last = first + 1;
    bool turns = false;
    while (last + 1 < points.size() &&
           std::abs(model::cross((far - origin).normalized(), points[last + 1] - origin)) <= kOnVertex) {
      turns = turns || (points[last] - points[last - 1]).dot(points[last + 1] - points[last]) < 0.0;
      ++last;
      if ((points[last] - origin).squaredNorm() > (far - origin).squaredNorm()) far = points[last];
    }
    if (turns) {
      if (!result) result.emplace();
      result->insert(result->end(), points.begin() + static_cast<std::ptrdiff_t>(copied),
                     points.begin() + static_cast<std::ptrdiff_t>(first));
      const std::vector<Vec2> walk = walk_run(points, first, last, (far - origin).normalized(), line.oneway);
      result->insert(result->end(), walk.begin(), walk.end() - 1);  // the run's end starts what follows
      copied = last;
    }
    first = last;
  }
  if (result) result->insert(result->end(), points.begin() + static_cast<std::ptrdiff_t>(copied), points.end());
  return result;
}

// Crossings between segments of lines that do not share a vertex there. Every segment is its
// own polyline (tag = global segment index), so a line crossing itself is found too, while
// consecutive segments (sharing their vertex, excluded by the end point tolerance) are not.
//
// Bounded work: segments covering the same piece of plane (the same two end points, in either
// order, on the same level and layer: a line running back and forth over itself, ways drawn
// twice) are intersected once, as one piece, and every copy gets that piece's insertions. n
// copies of one piece would otherwise be n^2 / 2 overlapping pairs, each noded at its
// midpoint (issue #16: 4,000 refs bouncing between two nodes took 6 s and 1 GB).
//
// Segments in `carried` (sorted (line, segment) pairs: members of a collinear overlap, whose
// carrier line is noded instead) are left out.
std::vector<Insertion> crossing_insertions(const std::vector<CleanLine>& lines,
                                           const std::vector<std::pair<std::uint32_t, std::uint32_t>>& carried) {
  std::vector<SegmentRef> all;
  {
    std::size_t count = 0;
    for (const CleanLine& line : lines) count += line.points.empty() ? 0 : line.points.size() - 1;
    all.reserve(count);
  }
  for (std::uint32_t l = 0; l < lines.size(); ++l)
    for (std::uint32_t k = 0; k + 1 < lines[l].points.size(); ++k)
      if (carried.empty() || !std::binary_search(carried.begin(), carried.end(), std::pair(l, k))) all.push_back({l, k});
  // piece_of[s]: the index of the first segment covering the same piece (first in input order).
  std::vector<std::uint32_t> piece_of(all.size());
  {
    std::vector<std::uint32_t> order(all.size());
    for (std::uint32_t s = 0; s < all.size(); ++s) order[s] = s;
    std::vector<PieceKey> keys(all.size());
    for (std::uint32_t s = 0; s < all.size(); ++s) keys[s] = piece_key(lines[all[s].line], all[s].a(lines), all[s].b(lines));
    std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return std::tie(keys[x], x) < std::tie(keys[y], y); });
    for (std::size_t i = 0; i < order.size(); ++i)
      piece_of[order[i]] = (i > 0 && keys[order[i]] == keys[order[i - 1]]) ? piece_of[order[i - 1]] : order[i];
  }  // the keys go before the intersection's boxes come

  std::vector<geometry::TaggedSegment> pieces;  // tag = index of the piece's first segment
  for (std::uint32_t s = 0; s < all.size(); ++s)
    if (piece_of[s] == s) pieces.push_back({s, all[s].a(lines), all[s].b(lines)});
  geometry::IntersectOptions options;
  options.endpoint_tolerance_m = kShared;
  std::vector<geometry::Crossing> crossings = geometry::intersect(pieces, options);
  std::vector<geometry::TaggedSegment>().swap(pieces);
  // Meeting points per piece (the piece's first segment), then copied to every segment.
  std::vector<std::pair<std::uint32_t, Vec2>> meetings;
  for (const geometry::Crossing& crossing : crossings) {
    const std::uint32_t tags[2] = {static_cast<std::uint32_t>(crossing.tag_a), static_cast<std::uint32_t>(crossing.tag_b)};
    const CleanLine& x = lines[all[tags[0]].line];
    const CleanLine& y = lines[all[tags[1]].line];
    if (apart(x.level, x.layer, y.level, y.layer)) continue;  // a bridge or tunnel
    // A meeting at a segment end (a T, a vertex on the other line) is put exactly on that end
    // so that the vertex registry makes it one vertex.
    Vec2 point = crossing.point;
    for (std::uint32_t tag : tags)
      for (const Vec2& end : {all[tag].a(lines), all[tag].b(lines)})
        if ((point - end).norm() <= kOnVertex) point = end;
    for (std::uint32_t tag : tags) {
      if ((point - all[tag].a(lines)).norm() <= kShared || (point - all[tag].b(lines)).norm() <= kShared) continue;
      meetings.emplace_back(tag, point);
    }
  }
  std::vector<geometry::Crossing>().swap(crossings);
  std::sort(meetings.begin(), meetings.end(), [](const auto& l, const auto& r) {
    return std::tie(l.first, l.second.x(), l.second.y()) < std::tie(r.first, r.second.x(), r.second.y());
  });
  std::vector<Insertion> insertions;
  for (std::uint32_t s = 0; s < all.size(); ++s) {
    const std::uint32_t piece = piece_of[s];
    auto it = std::lower_bound(meetings.begin(), meetings.end(), piece,
                               [](const auto& meeting, std::uint32_t tag) { return meeting.first < tag; });
    for (; it != meetings.end() && it->first == piece; ++it)
      insertions.push_back({all[s].line, all[s].segment, model::project_param(it->second, all[s].a(lines), all[s].b(lines)), it->second,
                            kNoVertex});
  }
  std::sort(insertions.begin(), insertions.end());
  return insertions;
}

// For each vertex, the lines through it (CSR), to tell whether an end is already on a line.
struct LinesAtVertex {
  std::vector<std::uint32_t> offsets, lines;
  LinesAtVertex(const std::vector<std::vector<std::uint32_t>>& sequences, std::size_t vertices) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::uint32_t l = 0; l < sequences.size(); ++l)
      for (std::uint32_t v : sequences[l]) pairs.emplace_back(v, l);
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    offsets.assign(vertices + 1, 0);
    for (const auto& [v, l] : pairs) ++offsets[v + 1];
    for (std::size_t v = 0; v < vertices; ++v) offsets[v + 1] += offsets[v];
    for (const auto& pair : pairs) lines.push_back(pair.second);
  }
  bool has(std::uint32_t vertex, std::uint32_t line) const {
    if (vertex + 1 >= offsets.size()) return false;  // made after the index was built
    return std::binary_search(lines.begin() + offsets[vertex], lines.begin() + offsets[vertex + 1], line);
  }
};

// Per line: the steps (from vertex, to vertex, overlap) that are members of a collinear
// overlap, sorted.
using SpanSteps = std::vector<std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>>>;

bool is_span_step(const SpanSteps& spans, std::uint32_t line, std::uint32_t u, std::uint32_t v) {
  if (line >= spans.size()) return false;
  const auto& steps = spans[line];
  const auto it = std::lower_bound(steps.begin(), steps.end(), std::tuple(u, v, std::uint32_t{0}));
  return it != steps.end() && std::get<0>(*it) == u && std::get<1>(*it) == v;
}

// Snaps every line end lying within `tolerance` of another line (and not on it) onto the
// nearest point of that line; returns the number of snapped ends. Lines from `first_carrier`
// on are carriers of collinear overlaps: their ends do not snap, and their members' steps
// (`spans`, whose vertices are mapped to the snapped ones here) are not snapped onto.
std::size_t snap_ends(const std::vector<CleanLine>& lines, double tolerance, VertexRegistry& registry,
                      std::vector<Vec2>& positions, std::vector<std::vector<std::uint32_t>>& sequences,
                      std::size_t first_carrier, SpanSteps& spans) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;  // (line, index in sequence)
  double total_length = 0.0;
  for (std::uint32_t l = 0; l < sequences.size(); ++l)
    for (std::uint32_t j = 0; j + 1 < sequences[l].size(); ++j) {
      if (is_span_step(spans, l, sequences[l][j], sequences[l][j + 1])) continue;
      segments.emplace_back(l, j);
      total_length += (positions[sequences[l][j + 1]] - positions[sequences[l][j]]).norm();
    }
  if (segments.empty()) return 0;
  // Cells no smaller than the search radius; about one segment long so that a segment sits in
  // a handful of cells.
  SpatialGrid grid(std::max(tolerance, total_length / double(segments.size())));
  for (std::uint32_t s = 0; s < segments.size(); ++s) {
    const auto& [l, j] = segments[s];
    grid.insert_segment(positions[sequences[l][j]], positions[sequences[l][j + 1]], s);
  }
  const LinesAtVertex lines_at(sequences, positions.size());
  // Union-find over vertex ids: a snapped end is merged into its projection (the root keeps
  // its position).
  model::DisjointSets forest(positions.size());
  std::vector<Insertion> insertions;
  std::size_t snapped = 0;

  for (std::uint32_t l = 0; l < first_carrier; ++l) {
    for (std::uint32_t end_vertex : {sequences[l].front(), sequences[l].back()}) {
      const auto v = static_cast<std::uint32_t>(forest.find(end_vertex));
      const Vec2 p = positions[v];
      double best_distance = tolerance;
      std::uint32_t best = kNoVertex;
      double best_t = 0.0;
      grid.near(p, tolerance, [&](std::uint32_t s) {
        const auto& [other, j] = segments[s];
        if (other == l || apart(lines[l].level, lines[l].layer, lines[other].level, lines[other].layer)) return;
        if (lines_at.has(end_vertex, other) || lines_at.has(v, other)) return;  // already on it
        const Vec2& a = positions[forest.find(sequences[other][j])];
        const Vec2& b = positions[forest.find(sequences[other][j + 1])];
        const double t = model::project_param(p, a, b);
        const double distance = (a + t * (b - a) - p).norm();
        if (distance < best_distance || (distance == best_distance && s < best)) {
          best_distance = distance;
          best = s;
          best_t = t;
        }
      });
      if (best == kNoVertex || best_distance <= kShared) continue;
      const auto& [other, j] = segments[best];
      const auto a = static_cast<std::uint32_t>(forest.find(sequences[other][j]));
      const auto b = static_cast<std::uint32_t>(forest.find(sequences[other][j + 1]));
      const Vec2 q = positions[a] + best_t * (positions[b] - positions[a]);
      std::uint32_t target = a;
      if ((q - positions[b]).norm() <= kOnVertex) {
        target = b;
      } else if ((q - positions[a]).norm() > kOnVertex) {
        target = registry.get(q, lines[other].level);
        forest.grow(positions.size());
        insertions.push_back({other, j, best_t, q, target});
      }
      target = static_cast<std::uint32_t>(forest.find(target));
      if (target == v) continue;
      forest.unite(v, target);  // both are representatives: v's set joins target's
      ++snapped;
    }
  }

  std::sort(insertions.begin(), insertions.end());
  std::size_t next = 0;
  for (std::uint32_t l = 0; l < sequences.size(); ++l) {
    std::vector<std::uint32_t> result;
    const auto& sequence = sequences[l];
    for (std::uint32_t j = 0; j < sequence.size(); ++j) {
      result.push_back(static_cast<std::uint32_t>(forest.find(sequence[j])));
      for (; next < insertions.size() && insertions[next].line == l && insertions[next].segment == j; ++next)
        result.push_back(static_cast<std::uint32_t>(forest.find(insertions[next].vertex)));
    }
    drop_consecutive_duplicates(result);
    sequences[l] = std::move(result);
  }
  for (auto& steps : spans) {
    for (auto& [u, v, overlap] : steps) {
      u = static_cast<std::uint32_t>(forest.find(u));
      v = static_cast<std::uint32_t>(forest.find(v));
    }
    std::sort(steps.begin(), steps.end());
  }
  return snapped;
}

// The carriers' vertices and their members' spans over them; span_steps: per line, the
// indices of its sequence's steps that are spans.
std::vector<OverlapSpans> resolve_spans(const std::vector<CleanLine>& lines, const std::vector<std::vector<std::uint32_t>>& sequences,
                                        std::size_t first_carrier, const SpanSteps& spans,
                                        std::vector<std::vector<std::uint32_t>>& span_steps) {
  std::vector<OverlapSpans> overlaps(lines.size() - first_carrier);
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> index(overlaps.size());  // (vertex, position)
  for (std::size_t o = 0; o < overlaps.size(); ++o) {
    overlaps[o].vertices = sequences[first_carrier + o];
    overlaps[o].level = lines[first_carrier + o].level;
    overlaps[o].layer = lines[first_carrier + o].layer;
    for (std::uint32_t i = 0; i < overlaps[o].vertices.size(); ++i) index[o].emplace_back(overlaps[o].vertices[i], i);
    std::sort(index[o].begin(), index[o].end());
  }
  auto position = [&](std::uint32_t o, std::uint32_t v) -> std::optional<std::uint32_t> {
    const auto it = std::lower_bound(index[o].begin(), index[o].end(), std::pair(v, std::uint32_t{0}));
    if (it == index[o].end() || it->first != v) return std::nullopt;
    return it->second;
  };
  span_steps.assign(first_carrier, {});
  for (std::uint32_t l = 0; l < first_carrier; ++l) {
    if (spans[l].empty()) continue;
    const auto& sequence = sequences[l];
    for (std::uint32_t k = 0; k + 1 < sequence.size(); ++k) {
      const auto it = std::lower_bound(spans[l].begin(), spans[l].end(), std::tuple(sequence[k], sequence[k + 1], std::uint32_t{0}));
      if (it == spans[l].end() || std::get<0>(*it) != sequence[k] || std::get<1>(*it) != sequence[k + 1]) continue;
      const std::uint32_t o = std::get<2>(*it);
      const auto from = position(o, sequence[k]), to = position(o, sequence[k + 1]);
      if (!from || !to) continue;  // not on its carrier (cannot happen): an ordinary edge
      overlaps[o].spans.push_back({l, std::min(*from, *to), std::max(*from, *to), *from < *to});
      span_steps[l].push_back(k);
    }
  }
  return overlaps;
}

}  // namespace

Noded node_lines(const std::vector<CleanLine>& input, double snap_tolerance_m) {
  // Runs back and forth along one straight line, walked once (walk_back_and_forth).
  std::vector<CleanLine> walked;
  for (std::size_t l = 0; l < input.size(); ++l)
    if (auto points = walk_back_and_forth(input[l])) {
      if (walked.empty()) walked = input;
      walked[l].points = std::move(*points);
    }
  const std::vector<CleanLine>& base = walked.empty() ? input : walked;
  // Collinear overlaps of different segments: each member is noded as its carrier's pieces.
  const std::size_t first_carrier = base.size();
  std::vector<CleanLine> with_carriers;
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> members;  // (line, segment, overlap)
  {
    std::vector<CollinearOverlap> overlaps = find_collinear_overlaps(base);
    if (!overlaps.empty()) with_carriers = base;
    for (std::uint32_t o = 0; o < overlaps.size(); ++o) {
      CleanLine carrier;
      carrier.input = kNoVertex;
      carrier.points = std::move(overlaps[o].points);
      carrier.level = overlaps[o].level;
      carrier.layer = overlaps[o].layer;
      with_carriers.push_back(std::move(carrier));
      for (const auto& [line, segment] : overlaps[o].members) members.emplace_back(line, segment, o);
    }
    std::sort(members.begin(), members.end());
  }
  const std::vector<CleanLine>& lines = with_carriers.empty() ? base : with_carriers;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> carried;
  for (const auto& [line, segment, overlap] : members) carried.emplace_back(line, segment);
  Noded noded;
  VertexRegistry registry(noded.positions);
  const std::vector<Insertion> insertions = crossing_insertions(lines, carried);
  SpanSteps spans(lines.size());
  std::size_t next_member = 0;

  // Vertex ids in first-seen order: lines in input order, points (and crossings) along them.
  std::vector<std::uint32_t> crossing_vertices;
  std::size_t next = 0;
  noded.sequences.resize(lines.size());
  for (std::uint32_t l = 0; l < lines.size(); ++l) {
    auto& sequence = noded.sequences[l];
    const auto& points = lines[l].points;
    for (std::uint32_t k = 0; k < points.size(); ++k) {
      const std::uint32_t previous = sequence.empty() ? kNoVertex : sequence.back();
      sequence.push_back(registry.get(points[k], lines[l].level));
      // A member segment (k - 1, k) has no insertions: its step runs from `previous`.
      for (; next_member < members.size() && std::get<0>(members[next_member]) == l && std::get<1>(members[next_member]) + 1 == k;
           ++next_member)
        spans[l].emplace_back(previous, sequence.back(), std::get<2>(members[next_member]));
      for (; next < insertions.size() && insertions[next].line == l && insertions[next].segment == k; ++next) {
        sequence.push_back(registry.get(insertions[next].point, lines[l].level));
        crossing_vertices.push_back(sequence.back());
      }
    }
    drop_consecutive_duplicates(sequence);
  }
  std::sort(crossing_vertices.begin(), crossing_vertices.end());
  noded.crossings = static_cast<std::size_t>(
      std::unique(crossing_vertices.begin(), crossing_vertices.end()) - crossing_vertices.begin());

  for (auto& steps : spans) std::sort(steps.begin(), steps.end());

  if (snap_tolerance_m > 0.0)
    noded.snapped_ends = snap_ends(lines, snap_tolerance_m, registry, noded.positions, noded.sequences, first_carrier, spans);
  if (!members.empty()) {
    noded.overlaps = resolve_spans(lines, noded.sequences, first_carrier, spans, noded.span_steps);
    noded.sequences.resize(first_carrier);
  }
  return noded;
}

}  // namespace routegraph::importers::detail
