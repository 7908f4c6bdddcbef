// build_graph's working form during the clean-up (internal.hpp: StagedGraph). The stage
// functions convert a model::Graph to a WorkGraph before every pass and back after it
// (stages.cpp: to_work, from_work); at a million points that round trip cost a quarter of the
// import's time and a third of its memory. StagedGraph keeps one WorkGraph and, after each
// pass, does to it what that round trip does, on indices instead of strings:
//   from_work: dead nodes, nodes without an alive corridor (unless isolated before the pass
//     and kept) and dead corridors go; the rest keep their order; a node made by the pass gets
//     the lowest free id n<k> from k = (nodes before the pass) + 1; a corridor one-way against
//     its stored direction is stored reversed; its provenance is the union of its lines'; it
//     keeps its shape if it was not merged and had one, or if merged, keep_merged_geometry and
//     it has one;
//   to_work: node index = rank, a corner if its id is one of the corners; corridor lines =
//     {its index}, level and layer from the provenance (build_graph's StageHints), forward,
//     backward unless one-way; a loop is dead (kept in place: the index counts it).
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>

#include "internal.hpp"

namespace routegraph::importers::detail {

StagedGraph::StagedGraph(WorkGraph work, const std::vector<CleanLine>& lines) : lines_(lines) {
  // As build_graph wrote its straight corridors into the graph for the stages: the nodes of
  // alive corridors in first-seen order, n1, n2, ...; corridors as they are, with geometry if
  // they have a shape, their clean lines as provenance.
  std::vector<char> used(work.nodes.size(), 0);
  for (const WorkCorridor& c : work.corridors)
    if (c.alive) used[c.from] = used[c.to] = 1;
  std::vector<std::uint32_t> order;
  for (std::uint32_t n = 0; n < work.nodes.size(); ++n)
    if (used[n]) order.push_back(n);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return work.nodes[a].rank < work.nodes[b].rank; });
  std::vector<std::uint32_t> index(work.nodes.size(), 0);
  work_.nodes.reserve(order.size());
  corner_id_.assign(order.size() + 1, 0);
  for (std::uint32_t n : order) {
    index[n] = static_cast<std::uint32_t>(work_.nodes.size());
    WorkNode node = work.nodes[n];
    node.rank = work_.nodes.size();
    node.alive = true;
    id_.push_back(static_cast<std::uint32_t>(work_.nodes.size() + 1));
    corner_id_[id_.back()] = node.bend;
    work_.nodes.push_back(node);
  }
  isolated_.assign(work_.nodes.size(), 0);
  for (WorkCorridor& c : work.corridors) {
    if (!c.alive) continue;
    c.from = index[c.from];
    c.to = index[c.to];
    provenance_.push_back(std::move(c.lines));
    work_.corridors.push_back(std::move(c));
    read_back(work_.corridors.back(), static_cast<std::uint32_t>(work_.corridors.size() - 1));
    has_shape_.push_back(!work_.corridors.back().shape.empty());
  }
}

void StagedGraph::read_back(WorkCorridor& c, std::uint32_t index) {
  if (!c.attributes.forward) {  // stored in its driving direction
    std::swap(c.from, c.to);
    std::reverse(c.shape.begin(), c.shape.end());
  }
  c.attributes.backward = c.attributes.forward && c.attributes.backward;
  c.attributes.forward = true;
  // The level of the first line that has one, the layer of the last line.
  const std::vector<std::uint32_t>& from_lines = provenance_[index];
  c.attributes.level = 0;
  for (std::uint32_t l : from_lines)
    if (lines_[l].level) {
      c.attributes.level = lines_[l].level;
      break;
    }
  c.attributes.layer = from_lines.empty() ? 0 : lines_[from_lines.back()].layer;
  c.lines.assign(1, index);
  c.alive = c.from != c.to;
  for (std::uint32_t end : {c.from, c.to})
    if (end < isolated_.size()) isolated_[end] = 0;
}

std::size_t StagedGraph::pass(const PassBody& body, bool keep_merged_geometry, bool drop_isolated) {
  const std::size_t input_nodes = work_.nodes.size();
  const std::size_t count = body(work_);
  settle(input_nodes, keep_merged_geometry, drop_isolated);
  return count;
}

void StagedGraph::settle(std::size_t input_nodes, bool keep_merged_geometry, bool drop_isolated) {
  WorkGraph before = std::move(work_);
  std::vector<char> used(before.nodes.size(), 0);
  for (const WorkCorridor& c : before.corridors)
    if (c.alive) used[c.from] = used[c.to] = 1;
  // Ids of the nodes the pass made: the lowest k not taken, from input_nodes + 1 on.
  std::unordered_set<std::uint32_t> taken;
  std::uint32_t next_id = static_cast<std::uint32_t>(input_nodes + 1);
  std::vector<std::uint32_t> index(before.nodes.size(), 0), ids;
  work_.nodes.reserve(input_nodes);
  for (std::uint32_t n = 0; n < before.nodes.size(); ++n) {
    const bool kept_isolated = n < input_nodes && isolated_[n] && !drop_isolated;
    if (!before.nodes[n].alive || (!used[n] && !kept_isolated)) continue;
    WorkNode node = before.nodes[n];
    std::uint32_t id = 0;
    if (n < input_nodes) {
      id = id_[n];
    } else {
      if (taken.empty()) taken.insert(id_.begin(), id_.begin() + static_cast<std::ptrdiff_t>(input_nodes));
      while (!taken.insert(next_id).second) ++next_id;
      id = next_id++;
      node.bend = id < corner_id_.size() && corner_id_[id];
    }
    index[n] = static_cast<std::uint32_t>(work_.nodes.size());
    node.rank = work_.nodes.size();
    node.alive = true;
    ids.push_back(id);
    work_.nodes.push_back(node);
  }
  id_ = std::move(ids);
  isolated_.assign(work_.nodes.size(), 1);

  std::vector<std::vector<std::uint32_t>> provenance;
  std::vector<char> has_shape;
  for (WorkCorridor& c : before.corridors) {
    if (!c.alive) continue;
    const bool merged = c.lines.size() != 1;
    std::vector<std::uint32_t> from_lines = provenance_[c.lines.front()];
    bool had_shape = has_shape_[c.lines.front()];
    for (std::size_t k = 1; k < c.lines.size(); ++k) {
      from_lines = merge_lines(from_lines, provenance_[c.lines[k]]);
      had_shape = had_shape || has_shape_[c.lines[k]];
    }
    if (!(merged ? keep_merged_geometry && !c.shape.empty() : had_shape)) std::vector<Vec2>().swap(c.shape);
    c.from = index[c.from];
    c.to = index[c.to];
    provenance.push_back(std::move(from_lines));
    has_shape.push_back(!c.shape.empty());
    work_.corridors.push_back(std::move(c));
  }
  provenance_ = std::move(provenance);
  has_shape_ = std::move(has_shape);
  for (std::uint32_t i = 0; i < work_.corridors.size(); ++i) read_back(work_.corridors[i], i);
}

std::vector<char> StagedGraph::lines_present() const {
  std::vector<char> present(lines_.size(), 0);
  for (const auto& from_lines : provenance_)  // every corridor of the graph, loops included
    for (std::uint32_t l : from_lines) present[l] = 1;
  return present;
}

model::Graph StagedGraph::write(const std::vector<SourceLine>& input, const StringTable& strings,
                                const std::optional<double>& default_width_m) const {
  model::Graph graph;
  graph.nodes.reserve(work_.nodes.size());
  for (const WorkNode& node : work_.nodes) {
    model::Node out;
    out.id = "n" + std::to_string(graph.nodes.size() + 1);
    out.position = {std::round(node.position.x() * 1000.0) / 1000.0, std::round(node.position.y() * 1000.0) / 1000.0};
    if (node.level) out.level = strings.text(node.level);
    graph.nodes.push_back(std::move(out));
  }
  graph.corridors.reserve(work_.corridors.size());
  for (std::uint32_t i = 0; i < work_.corridors.size(); ++i) {
    const WorkCorridor& c = work_.corridors[i];
    model::Corridor out;
    out.id = "c" + std::to_string(i + 1);
    out.from = graph.nodes[c.from].id;
    out.to = graph.nodes[c.to].id;
    out.oneway = !c.attributes.backward;
    out.width = c.attributes.width ? c.attributes.width : default_width_m;
    if (c.attributes.name) out.name = strings.text(c.attributes.name);
    for (std::uint32_t l : provenance_[i]) {
      const std::string& id = input[lines_[l].input].id;
      if (std::find(out.provenance.begin(), out.provenance.end(), id) == out.provenance.end()) out.provenance.push_back(id);
    }
    graph.corridors.push_back(std::move(out));
  }
  return graph;
}

}  // namespace routegraph::importers::detail
