// From noded lines to straight corridors: the vertex graph (one edge per pair of consecutive
// vertices, shared by overlapping lines), chains between junction vertices, and their
// straightening at bends and by Douglas-Peucker.
#include <algorithm>

#include "internal.hpp"
#include "routegraph/geometry/intersect.hpp"
#include "routegraph/model/flat_index_map.hpp"
#include "routegraph/model/simplify.hpp"

namespace routegraph::importers::detail {

std::vector<std::uint32_t> merge_lines(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  std::vector<std::uint32_t> result;
  result.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(result));
  return result;
}

namespace {

// One edge of the vertex graph: a segment between two consecutive vertices of some lines.
// (56 bytes, no heap: a million of them are made at once; their lines are in EdgeLines.)
struct Edge {
  std::uint32_t a = 0, b = 0;  // in the direction of the first line that has it
  Attributes attributes;       // forward = a -> b
};

// Per edge, the lines that have it (sorted, unique), as one CSR table.
struct EdgeLines {
  std::vector<std::uint32_t> offsets, lines;
  const std::uint32_t* begin(std::uint32_t edge) const { return lines.data() + offsets[edge]; }
  const std::uint32_t* end(std::uint32_t edge) const { return lines.data() + offsets[edge + 1]; }
};

// A maximal path of edges through vertices that are not nodes.
struct Chain {
  std::vector<std::uint32_t> vertices;  // first and last are nodes (equal for a ring)
  std::vector<std::uint32_t> edges;     // edges[k] joins vertices[k] and vertices[k + 1]
  Attributes attributes;                // forward = along `vertices`
  std::vector<std::uint32_t> lines;
  double tolerance = 0.0;  // straightening tolerance, reduced where corridors crossed
};

bool allows(const Edge& edge, std::uint32_t from) { return from == edge.a ? edge.attributes.forward : edge.attributes.backward; }

std::uint32_t other_end(const Edge& edge, std::uint32_t v) { return v == edge.a ? edge.b : edge.a; }

// The edges and their lines; piece_edges[o][i]: the edge of piece i of carrier o
// (noded.overlaps), whose lines are not listed in the edge (build_corridors adds them to the
// chains: add_overlap_lines).
std::vector<Edge> make_edges(const std::vector<CleanLine>& lines, const Noded& noded, EdgeLines& edge_lines,
                             std::vector<std::vector<std::uint32_t>>& piece_edges) {
  std::size_t steps = 0;
  for (const auto& sequence : noded.sequences) steps += sequence.empty() ? 0 : sequence.size() - 1;
  for (const OverlapSpans& overlap : noded.overlaps) steps += overlap.vertices.size() - 1;
  std::vector<Edge> edges;
  edges.reserve(steps);
  model::FlatIndexMap index(steps);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (edge, line)
  pairs.reserve(steps);
  // What a line (or a carrier's spans) gives the edge u - v: `piece` drawn from u to v.
  auto add = [&](std::uint32_t u, std::uint32_t v, const Attributes& piece) -> std::uint32_t {
    const std::uint64_t key = (std::uint64_t(std::min(u, v)) << 32) | std::max(u, v);
    const auto [at, added] = index.try_emplace(key, static_cast<std::uint32_t>(edges.size()));
    const std::uint32_t e = at;
    if (added) {
      Edge edge{u, v, {}};
      edge.attributes.forward = edge.attributes.backward = false;
      edges.push_back(edge);
    }
    Edge& edge = edges[e];
    Attributes& attributes = edge.attributes;
    if (u == edge.a ? piece.forward : piece.backward) attributes.forward = true;
    if (u == edge.a ? piece.backward : piece.forward) attributes.backward = true;
    if (piece.width && (!attributes.width || *piece.width > *attributes.width)) attributes.width = piece.width;
    if (!attributes.name) attributes.name = piece.name;
    if (!attributes.level) attributes.level = piece.level;
    attributes.layer = piece.layer;  // pieces of one edge share their vertices, hence their layer
    return e;
  };
  for (std::uint32_t l = 0; l < lines.size(); ++l) {
    const auto& sequence = noded.sequences[l];
    Attributes piece;
    piece.forward = true;
    piece.backward = !lines[l].oneway;
    piece.width = lines[l].width;
    piece.name = lines[l].name;
    piece.level = lines[l].level;
    piece.layer = lines[l].layer;
    const std::vector<std::uint32_t>* spans = l < noded.span_steps.size() ? &noded.span_steps[l] : nullptr;
    for (std::uint32_t k = 0; k + 1 < sequence.size(); ++k) {
      if (spans && std::binary_search(spans->begin(), spans->end(), k)) continue;  // a carrier's pieces
      pairs.emplace_back(add(sequence[k], sequence[k + 1], piece), l);
    }
  }
  piece_edges.assign(noded.overlaps.size(), {});
  for (std::size_t o = 0; o < noded.overlaps.size(); ++o) {
    const OverlapSpans& overlap = noded.overlaps[o];
    const std::vector<Attributes> pieces = piece_attributes(overlap, lines);
    for (std::size_t i = 0; i < pieces.size(); ++i) piece_edges[o].push_back(add(overlap.vertices[i], overlap.vertices[i + 1], pieces[i]));
  }
  index.clear();
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  edge_lines.offsets.assign(edges.size() + 1, 0);
  for (const auto& [edge, line] : pairs) ++edge_lines.offsets[edge + 1];
  for (std::size_t e = 0; e < edges.size(); ++e) edge_lines.offsets[e + 1] += edge_lines.offsets[e];
  edge_lines.lines.reserve(pairs.size());
  for (const auto& [edge, line] : pairs) edge_lines.lines.push_back(line);
  return edges;
}

// Walks from the edges in first-seen order; vertices that are not nodes (degree 2, equal
// attributes on both sides, directions continuing) are passed through.
std::vector<Chain> make_chains(const std::vector<Edge>& edges, std::size_t vertex_count, double tolerance) {
  std::vector<std::uint32_t> offsets(vertex_count + 1, 0), incident(2 * edges.size());
  for (const Edge& edge : edges) ++offsets[edge.a + 1], ++offsets[edge.b + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) offsets[v + 1] += offsets[v];
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t e = 0; e < edges.size(); ++e) incident[fill[edges[e].a]++] = e, incident[fill[edges[e].b]++] = e;
  }
  std::vector<char> is_node(vertex_count, 0);
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    if (offsets[v + 1] - offsets[v] != 2) {
      is_node[v] = 1;
      continue;
    }
    const Edge& in = edges[incident[offsets[v]]];
    const Edge& out = edges[incident[offsets[v] + 1]];
    const std::uint32_t u = other_end(in, v), w = other_end(out, v);
    const bool continues = allows(in, u) == allows(out, v) && allows(in, v) == allows(out, w);
    is_node[v] = !(continues && in.attributes.same_except_direction(out.attributes) && u != w);
  }
  auto next_edge = [&](std::uint32_t v, std::uint32_t previous) {
    const std::uint32_t first = incident[offsets[v]];
    return first == previous ? incident[offsets[v] + 1] : first;
  };

  std::vector<char> visited(edges.size(), 0);
  std::vector<Chain> chains;
  for (std::uint32_t e = 0; e < edges.size(); ++e) {
    if (visited[e]) continue;
    visited[e] = 1;
    std::vector<std::uint32_t> forward{edges[e].a, edges[e].b}, backward, forward_edges{e}, backward_edges;
    bool ring = false;
    for (std::uint32_t v = edges[e].b, previous = e; !is_node[v];) {
      const std::uint32_t edge = next_edge(v, previous);
      if (edge == e) {
        ring = true;
        break;
      }
      visited[edge] = 1;
      v = other_end(edges[edge], v);
      previous = edge;
      forward.push_back(v);
      forward_edges.push_back(edge);
    }
    if (ring) is_node[edges[e].a] = 1;  // a ring without junctions starts and ends at its first vertex
    for (std::uint32_t v = edges[e].a, previous = e; !is_node[v];) {
      const std::uint32_t edge = next_edge(v, previous);
      visited[edge] = 1;
      v = other_end(edges[edge], v);
      previous = edge;
      backward.push_back(v);
      backward_edges.push_back(edge);
    }
    Chain chain;
    chain.vertices.assign(backward.rbegin(), backward.rend());
    chain.vertices.insert(chain.vertices.end(), forward.begin(), forward.end());
    chain.edges.assign(backward_edges.rbegin(), backward_edges.rend());
    chain.edges.insert(chain.edges.end(), forward_edges.begin(), forward_edges.end());
    chain.attributes = edges[e].attributes;  // all edges of a chain agree; directions: see build_corridors
    chain.tolerance = tolerance;
    chains.push_back(std::move(chain));
  }
  return chains;
}

// Split points of a chain (indices into its vertices, first and last included): every vertex
// turning by more than the threshold, then Douglas-Peucker within the chain's tolerance.
std::vector<std::size_t> straighten(const Chain& chain, const std::vector<Vec2>& positions, double bend_threshold_deg) {
  const auto& v = chain.vertices;
  auto at = [&](std::size_t i) -> const Vec2& { return positions[v[i]]; };
  std::vector<std::size_t> bends{0};
  for (std::size_t i = 1; i + 1 < v.size(); ++i)
    if (model::turn_deg(at(i - 1), at(i), at(i + 1)) > bend_threshold_deg) bends.push_back(i);
  bends.push_back(v.size() - 1);

  std::vector<std::size_t> splits{0};
  for (std::size_t b = 0; b + 1 < bends.size(); ++b) {
    std::vector<Vec2> span;
    for (std::size_t i = bends[b]; i <= bends[b + 1]; ++i) span.push_back(at(i));
    // A ring (the chord is a point) is split at its farthest vertex whatever the tolerance.
    const auto ring = [&](std::size_t first, std::size_t last) { return (span[last] - span[first]).norm() <= 1e-9; };
    const std::vector<std::size_t> kept = model::douglas_peucker(span, chain.tolerance, ring);
    for (std::size_t k = 1; k + 1 < kept.size(); ++k) splits.push_back(bends[b] + kept[k]);
    splits.push_back(bends[b + 1]);
  }
  return splits;
}

// Two segments with the same end points (in either direction): duplicates, not a crossing.
bool same_ends(const geometry::TaggedPolyline& a, const geometry::TaggedPolyline& b) {
  const auto& p = a.points;
  const auto& q = b.points;
  return (p[0] == q[0] && p[1] == q[1]) || (p[0] == q[1] && p[1] == q[0]);
}

void emit_corridors(const Chain& chain, const std::vector<std::size_t>& splits, const std::vector<Vec2>& positions,
                    std::vector<WorkCorridor>& corridors) {
  for (std::size_t s = 0; s + 1 < splits.size(); ++s) {
    WorkCorridor corridor;
    corridor.from = chain.vertices[splits[s]];
    corridor.to = chain.vertices[splits[s + 1]];
    corridor.attributes = chain.attributes;
    corridor.lines = chain.lines;
    for (std::size_t i = splits[s] + 1; i < splits[s + 1]; ++i) corridor.shape.push_back(positions[chain.vertices[i]]);
    corridors.push_back(std::move(corridor));
  }
}

// The chains with their directions (relative to the chain) and their lines (of all their edges
// and carriers' pieces); the edges are gone when it returns (a million of them: they are not
// kept while the corridors are made).
std::vector<Chain> directed_chains(const std::vector<CleanLine>& lines, const Noded& noded, const BuildOptions& options) {
  std::vector<std::vector<std::uint32_t>> piece_edges;
  EdgeLines edge_lines;
  const std::vector<Edge> edges = make_edges(lines, noded, edge_lines, piece_edges);
  std::vector<Chain> chains = make_chains(edges, noded.positions.size(), options.straighten_tolerance_m);
  std::vector<std::vector<std::uint32_t>> overlap_lines;  // per chain: the lines of its carriers' pieces
  if (!noded.overlaps.empty()) {
    std::vector<std::uint32_t> chain_of_edge(edges.size());
    for (std::uint32_t c = 0; c < chains.size(); ++c)
      for (std::uint32_t e : chains[c].edges) chain_of_edge[e] = c;
    overlap_lines.resize(chains.size());
    for (std::size_t o = 0; o < noded.overlaps.size(); ++o) {
      std::vector<std::uint32_t> chain_of_piece;
      for (std::uint32_t e : piece_edges[o]) chain_of_piece.push_back(chain_of_edge[e]);
      add_overlap_lines(noded.overlaps[o], chain_of_piece, overlap_lines);
    }
  }
  for (std::size_t c = 0; c < chains.size(); ++c) {
    Chain& chain = chains[c];
    const Edge& first = edges[chain.edges.front()];
    chain.attributes.forward = allows(first, chain.vertices[0]);
    chain.attributes.backward = allows(first, chain.vertices[1]);
    for (std::uint32_t e : chain.edges) chain.lines.insert(chain.lines.end(), edge_lines.begin(e), edge_lines.end(e));
    if (!overlap_lines.empty()) chain.lines.insert(chain.lines.end(), overlap_lines[c].begin(), overlap_lines[c].end());
    std::sort(chain.lines.begin(), chain.lines.end());
    chain.lines.erase(std::unique(chain.lines.begin(), chain.lines.end()), chain.lines.end());
    std::vector<std::uint32_t>().swap(chain.edges);  // not needed any more
  }
  return chains;
}

}  // namespace

WorkGraph build_corridors(const std::vector<CleanLine>& lines, const Noded& noded, const BuildOptions& options,
                          std::size_t& bends, bool& crossings_left) {
  std::vector<Chain> chains = directed_chains(lines, noded, options);

  // Straighten; where a straightened corridor crosses another one (it cut a corner of the
  // line past some other line), straighten both chains again with a quarter of the tolerance,
  // down to keeping every vertex (the noded lines themselves do not cross).
  std::vector<std::vector<std::size_t>> splits(chains.size());
  for (std::size_t c = 0; c < chains.size(); ++c) splits[c] = straighten(chains[c], noded.positions, options.bend_threshold_deg);
  for (int round = 0; round < 8; ++round) {
    std::vector<geometry::TaggedPolyline> segments;
    std::vector<std::uint32_t> chain_of;
    for (std::uint32_t c = 0; c < chains.size(); ++c)
      for (std::size_t s = 0; s + 1 < splits[c].size(); ++s) {
        segments.push_back({segments.size(),
                            {noded.positions[chains[c].vertices[splits[c][s]]], noded.positions[chains[c].vertices[splits[c][s + 1]]]}});
        chain_of.push_back(c);
      }
    geometry::IntersectOptions intersect_options;
    intersect_options.endpoint_tolerance_m = 1e-9;
    std::vector<char> redo(chains.size(), 0);
    bool any = false;
    crossings_left = false;
    for (const geometry::Crossing& crossing : geometry::intersect(segments, intersect_options)) {
      const std::uint32_t a = chain_of[crossing.tag_a], b = chain_of[crossing.tag_b];
      const Attributes& x = chains[a].attributes;
      const Attributes& y = chains[b].attributes;
      if (apart(x.level, x.layer, y.level, y.layer)) continue;  // a bridge over a road is no crossing
      if (same_ends(segments[crossing.tag_a], segments[crossing.tag_b])) continue;  // duplicates, merged later
      crossings_left = true;
      for (std::uint32_t c : {a, b})
        if (chains[c].tolerance > 0.0) redo[c] = 1, any = true;
    }
    if (!any) break;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      if (!redo[c]) continue;
      chains[c].tolerance = chains[c].tolerance < 1e-3 ? 0.0 : chains[c].tolerance / 4.0;
      splits[c] = straighten(chains[c], noded.positions, options.bend_threshold_deg);
    }
  }

  WorkGraph graph;
  graph.nodes.resize(noded.positions.size());
  for (std::size_t v = 0; v < noded.positions.size(); ++v) graph.nodes[v].position = noded.positions[v];
  // Levels and first-seen ranks of vertices, from the lines in input order.
  std::vector<char> seen(noded.positions.size(), 0);
  std::uint64_t rank = 0;
  for (std::uint32_t l = 0; l < lines.size(); ++l)
    for (std::uint32_t v : noded.sequences[l]) {
      if (!seen[v]) seen[v] = 1, graph.nodes[v].rank = rank++;
      if (!graph.nodes[v].level) graph.nodes[v].level = lines[l].level;
    }
  for (const OverlapSpans& overlap : noded.overlaps)  // the vertices inside spans: after every line's
    for (std::uint32_t v : overlap.vertices) {
      if (!seen[v]) seen[v] = 1, graph.nodes[v].rank = rank++;
      if (!graph.nodes[v].level) graph.nodes[v].level = overlap.level;
    }
  bends = 0;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    bends += splits[c].size() - 2;
    for (std::size_t s = 1; s + 1 < splits[c].size(); ++s) graph.nodes[chains[c].vertices[splits[c][s]]].bend = true;
    emit_corridors(chains[c], splits[c], noded.positions, graph.corridors);
  }
  return graph;
}

}  // namespace routegraph::importers::detail
