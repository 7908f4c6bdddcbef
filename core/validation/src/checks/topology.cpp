// Connectivity checks on the Topology: weak components (can it be reached at all?) and strong
// components (can it be driven there and back, respecting one-way corridors?).
#include <algorithm>
#include <numeric>

#include "checks.hpp"
#include "routegraph/model/disjoint_sets.hpp"

namespace routegraph::validation::checks {
namespace {

using model::NodeIndex;

// Component label per node plus the component sizes; labels are 0.. in order of first node.
struct Components {
  std::vector<std::uint32_t> of_node;
  std::vector<std::size_t> sizes;
  /// The largest component (the earliest one on ties).
  std::uint32_t largest() const {
    return static_cast<std::uint32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  }
};

// Renumbers arbitrary component labels in order of each component's first node.
Components relabel(const std::vector<std::uint32_t>& raw) {
  Components result;
  result.of_node.resize(raw.size());
  std::vector<std::uint32_t> renamed(raw.size(), model::kNone);
  for (std::size_t n = 0; n < raw.size(); ++n) {
    std::uint32_t& label = renamed[raw[n]];
    if (label == model::kNone) {
      label = static_cast<std::uint32_t>(result.sizes.size());
      result.sizes.push_back(0);
    }
    result.of_node[n] = label;
    ++result.sizes[label];
  }
  return result;
}

Components weak_components(const model::Topology& topology) {
  model::DisjointSets sets(topology.node_count());
  for (const model::DirectedCorridor& c : topology.corridors()) sets.unite(c.from, c.to);
  std::vector<std::uint32_t> raw(topology.node_count());
  for (std::uint32_t n = 0; n < raw.size(); ++n) raw[n] = static_cast<std::uint32_t>(sets.find(n));
  return relabel(raw);
}

// Tarjan's algorithm with an explicit call stack: graphs of a million nodes would overflow
// the machine stack with recursion.
Components strong_components(const model::Topology& topology) {
  const std::size_t count = topology.node_count();
  constexpr std::uint32_t kUnvisited = model::kNone;
  std::vector<std::uint32_t> index(count, kUnvisited), low(count, 0), component(count, kUnvisited);
  std::vector<bool> on_stack(count, false);
  std::vector<NodeIndex> stack;
  struct Frame {
    NodeIndex node;
    std::size_t next_edge;
  };
  std::vector<Frame> calls;
  std::uint32_t counter = 0, components = 0;
  auto visit = [&](NodeIndex n) {
    index[n] = low[n] = counter++;
    stack.push_back(n);
    on_stack[n] = true;
    calls.push_back({n, 0});
  };
  for (NodeIndex start = 0; start < count; ++start) {
    if (index[start] != kUnvisited) continue;
    visit(start);
    while (!calls.empty()) {
      const NodeIndex v = calls.back().node;
      const auto out = topology.corridors_out_of(v);
      if (calls.back().next_edge < out.size()) {
        const NodeIndex w = topology.corridor(out[calls.back().next_edge++]).to;
        if (index[w] == kUnvisited)
          visit(w);
        else if (on_stack[w])
          low[v] = std::min(low[v], index[w]);
        continue;
      }
      if (low[v] == index[v]) {  // v is the root of a component: pop it
        NodeIndex w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          component[w] = components;
        } while (w != v);
        ++components;
      }
      calls.pop_back();
      if (!calls.empty()) low[calls.back().node] = std::min(low[calls.back().node], low[v]);
    }
  }
  return relabel(component);
}

constexpr std::size_t kListedIds = 10;  // longer node lists are cut ("... and 990 more")

std::string nodes_text(std::size_t n) { return std::to_string(n) + (n == 1 ? " node" : " nodes"); }

}  // namespace

void unreachable_node(const CheckContext& context) {
  const model::Topology& topology = context.topology;
  const Components components = weak_components(topology);
  if (components.sizes.size() < 2) return;
  const std::uint32_t largest = components.largest();
  for (NodeIndex n = 0; n < topology.node_count(); ++n) {
    const std::uint32_t c = components.of_node[n];
    if (c == largest) continue;
    context.report(Severity::warning, topology.node_id(n),
                   "not connected to the largest component (" + nodes_text(components.sizes[largest]) +
                       "); its own component has " + nodes_text(components.sizes[c]));
  }
}

void not_strongly_connected(const CheckContext& context) {
  const model::Topology& topology = context.topology;
  const Components components = strong_components(topology);
  if (components.sizes.size() < 2) return;
  const std::uint32_t largest = components.largest();
  std::vector<std::vector<std::string>> members(components.sizes.size());
  for (NodeIndex n = 0; n < topology.node_count(); ++n)
    if (components.of_node[n] != largest && members[components.of_node[n]].size() < kListedIds)
      members[components.of_node[n]].push_back(topology.node_id(n));
  for (std::uint32_t c = 0; c < members.size(); ++c) {
    if (c == largest) continue;
    const std::size_t size = components.sizes[c];
    context.report(Severity::warning, members[c].front(),
                   "cannot drive both ways between these " + nodes_text(size) + " and the largest strongly connected "
                   "component (" + nodes_text(components.sizes[largest]) + "; one of " +
                   std::to_string(components.sizes.size()) + " components): " + format_id_list(members[c], size));
  }
}

}  // namespace routegraph::validation::checks
