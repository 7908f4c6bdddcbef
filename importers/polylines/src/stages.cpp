// The stage functions of stages.hpp: model::Graph -> the builder's WorkGraph -> one clean-up
// pass of cleanup.cpp -> model::Graph. build_graph runs its clean-up through these very stages
// (cleanup_stages), so there is one route.
#include "routegraph/importers/polylines/stages.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "internal.hpp"
#include "routegraph/error.hpp"
#include "routegraph/model/node_lookup.hpp"

namespace routegraph::importers {
namespace {

using detail::WorkCorridor;
using detail::WorkGraph;
using detail::WorkNode;

// A graph as the builder's working graph: node index = rank, corridor index = its only "line".
struct Working {
  WorkGraph work;
  detail::StringTable strings;
  std::vector<char> isolated;  // per input node: it had no corridor
};

bool fixed(const model::Corridor& corridor) { return corridor.vertical || corridor.measured_length; }

// A fixed corridor's own layer: it crosses nothing and agrees with no other (OSM layers are
// small numbers).
constexpr int kFixedLayers = 1 << 30;

Working to_work(const model::Graph& graph, const StageHints& hints) {
  Working w;
  const model::NodeLookup index(graph);  // the first node of a duplicated id, as before
  for (std::uint32_t n = 0; n < graph.nodes.size(); ++n) {
    const model::Node& node = graph.nodes[n];
    WorkNode work;
    work.position = node.position;
    work.level = w.strings.intern(node.level);
    work.rank = n;
    work.bend = hints.corner && hints.corner(node);
    w.work.nodes.push_back(work);
  }
  w.isolated.assign(graph.nodes.size(), 1);
  for (std::uint32_t c = 0; c < graph.corridors.size(); ++c) {
    const model::Corridor& corridor = graph.corridors[c];
    const auto from = index.index_of(corridor.from), to = index.index_of(corridor.to);
    if (!from || !to)
      throw ContractError("stage: corridor '" + corridor.id + "' refers to missing node '" +
                          (!from ? corridor.from : corridor.to) + "'");
    WorkCorridor work;
    work.from = static_cast<std::uint32_t>(*from);
    work.to = static_cast<std::uint32_t>(*to);
    work.attributes.forward = true;
    work.attributes.backward = !corridor.oneway;
    work.attributes.width = corridor.width;
    work.attributes.name = w.strings.intern(corridor.name);
    if (hints.plane) {
      const StageHints::Plane plane = hints.plane(corridor);
      work.attributes.level = w.strings.intern(plane.level);
      work.attributes.layer = plane.layer;
    } else {
      const int from_level = w.work.nodes[work.from].level, to_level = w.work.nodes[work.to].level;
      work.attributes.level = from_level == to_level ? from_level : 0;
    }
    if (fixed(corridor)) work.attributes.layer = kFixedLayers + static_cast<int>(c);
    work.lines = {c};
    if (corridor.geometry.size() > 2) work.shape.assign(corridor.geometry.begin() + 1, corridor.geometry.end() - 1);
    if (work.from == work.to) work.alive = false;  // a loop: no pass handles one (validation reports it)
    w.isolated[work.from] = w.isolated[work.to] = 0;
    w.work.corridors.push_back(std::move(work));
  }
  return w;
}

// The lowest "<prefix><k>" not in `taken` (and adds it).
std::string fresh_id(const std::string& prefix, std::unordered_set<std::string>& taken, std::size_t& next) {
  while (!taken.insert(prefix + std::to_string(next)).second) ++next;
  return prefix + std::to_string(next++);
}

model::Graph from_work(const model::Graph& input, const Working& w, bool keep_merged_geometry, bool drop_isolated) {
  const WorkGraph& work = w.work;
  model::Graph graph;
  graph.name = input.name;
  graph.origin = input.origin;
  graph.levels = input.levels;
  std::vector<char> used(work.nodes.size(), 0);
  for (const WorkCorridor& c : work.corridors)
    if (c.alive) used[c.from] = used[c.to] = 1;
  // The ids taken, made when a stage made its first node or piece (most stages make none).
  std::unordered_set<std::string> node_ids;
  const auto taken_node_ids = [&]() -> std::unordered_set<std::string>& {
    if (node_ids.empty())
      for (const model::Node& node : input.nodes) node_ids.insert(node.id);
    return node_ids;
  };
  graph.nodes.reserve(input.nodes.size());
  std::size_t next_node = input.nodes.size() + 1;
  std::vector<std::string> id(work.nodes.size());
  for (std::uint32_t n = 0; n < work.nodes.size(); ++n) {
    const WorkNode& node = work.nodes[n];
    const bool was_isolated = n < input.nodes.size() && w.isolated[n] && !drop_isolated;
    if (!node.alive || (!used[n] && !was_isolated)) continue;
    model::Node out;
    if (n < input.nodes.size()) out = input.nodes[n];
    else out.id = fresh_id("n", taken_node_ids(), next_node);
    out.position = node.position;
    out.level = node.level ? std::optional<std::string>(w.strings.text(node.level)) : std::nullopt;
    id[n] = out.id;
    graph.nodes.push_back(std::move(out));
  }
  std::unordered_set<std::string> corridor_ids;  // every input id, and the pieces' ids made
  const auto taken_corridor_ids = [&]() -> std::unordered_set<std::string>& {
    if (corridor_ids.empty())
      for (const model::Corridor& corridor : input.corridors) corridor_ids.insert(corridor.id);
    return corridor_ids;
  };
  graph.corridors.reserve(input.corridors.size());
  std::vector<std::size_t> pieces(input.corridors.size(), 0);  // input corridor -> pieces written
  for (const WorkCorridor& c : work.corridors) {
    if (!c.alive) continue;
    const model::Corridor& base = input.corridors[c.lines.front()];
    model::Corridor out;
    // The first piece keeps the id; later pieces of a split corridor are "<id>-2", ...
    std::size_t& pieces_so_far = pieces[c.lines.front()];
    out.id = pieces_so_far++ == 0 ? base.id : base.id + "-" + std::to_string(pieces_so_far);
    for (std::size_t k = pieces_so_far + 1; pieces_so_far > 1 && !taken_corridor_ids().insert(out.id).second; ++k)
      out.id = base.id + "-" + std::to_string(k);
    const bool reverse = !c.attributes.forward;  // one-way against the stored direction
    const std::uint32_t from = reverse ? c.to : c.from, to = reverse ? c.from : c.to;
    out.from = id[from];
    out.to = id[to];
    out.oneway = !(c.attributes.forward && c.attributes.backward);
    out.width = c.attributes.width;
    if (c.attributes.name) out.name = w.strings.text(c.attributes.name);
    out.vertical = base.vertical;
    const bool unchanged = c.lines.size() == 1;
    if (unchanged) out.measured_length = base.measured_length;
    bool had_geometry = false;
    for (std::uint32_t l : c.lines) {
      had_geometry |= input.corridors[l].geometry.size() > 2;
      for (const std::string& p : input.corridors[l].provenance)
        if (std::find(out.provenance.begin(), out.provenance.end(), p) == out.provenance.end()) out.provenance.push_back(p);
    }
    if ((unchanged && had_geometry) || (!unchanged && keep_merged_geometry && !c.shape.empty()))
      out.geometry = detail::polyline_of(work, c, reverse);
    graph.corridors.push_back(std::move(out));
  }
  return graph;
}

void check_length(const char* stage, const char* name, double value) {
  if (!std::isfinite(value) || value < 0.0)
    throw ContractError(std::string(stage) + ": " + name + " must be finite and >= 0, got " + std::to_string(value));
}

}  // namespace

namespace {

void check_bend(const char* stage, double degrees) {
  if (!std::isfinite(degrees) || degrees <= 0.0 || degrees >= 180.0)
    throw ContractError(std::string(stage) + ": bend_threshold_deg must be in (0, 180), got " + std::to_string(degrees));
}

// One pass on the working graph of `graph`: pass(work) -> what it counts; the graph back.
template <class Pass>
std::pair<model::Graph, std::size_t> apply(const model::Graph& graph, const StageHints& hints, bool keep_merged_geometry,
                                           bool drop_isolated, Pass&& pass) {
  Working w = to_work(graph, hints);
  const std::size_t count = pass(w.work);
  return {from_work(graph, w, keep_merged_geometry, drop_isolated), count};
}

// The stages with what they count (for build_graph's report).
std::pair<model::Graph, std::size_t> consolidate_counted(const model::Graph& graph, const ConsolidateOptions& options,
                                                         const StageHints& hints, std::size_t& crossings) {
  check_length("consolidate_junctions", "tolerance_m", options.tolerance_m);
  return apply(graph, hints, false, false, [&](WorkGraph& work) {
    const std::size_t merged = detail::consolidate(work, options.tolerance_m);
    // Moving junctions to their centroids can make corridors cross.
    if (merged > 0) crossings += detail::split_at_crossings(work);
    return merged;
  });
}

std::pair<model::Graph, std::size_t> crossings_counted(const model::Graph& graph, const StageHints& hints) {
  return apply(graph, hints, false, false, [](WorkGraph& work) { return detail::split_at_crossings(work); });
}

std::pair<model::Graph, std::size_t> fragments_counted(const model::Graph& graph, const FragmentOptions& options,
                                                       const StageHints& hints) {
  check_length("drop_fragments", "min_length_m", options.min_length_m);
  return apply(graph, hints, false, false, [&](WorkGraph& work) { return detail::drop_fragments(work, options.min_length_m); });
}

std::pair<model::Graph, std::size_t> largest_counted(const model::Graph& graph, const StageHints& hints) {
  return apply(graph, hints, false, true, [](WorkGraph& work) { return detail::keep_largest(work); });
}

}  // namespace

model::Graph consolidate_junctions(const model::Graph& graph, const ConsolidateOptions& options, const StageHints& hints) {
  std::size_t crossings = 0;
  return consolidate_counted(graph, options, hints, crossings).first;
}

model::Graph node_crossings(const model::Graph& graph, const StageHints& hints) { return crossings_counted(graph, hints).first; }

model::Graph snap_to_grid(const model::Graph& graph, const GridOptions& options, const StageHints& hints) {
  if (!std::isfinite(options.resolution_m) || options.resolution_m <= 0.0)
    throw ContractError("snap_to_grid: resolution_m must be finite and > 0, got " + std::to_string(options.resolution_m));
  return apply(graph, hints, false, false, [&](WorkGraph& work) {
           detail::round_and_merge(work, options.resolution_m);
           return std::size_t(0);
         })
      .first;
}

model::Graph drop_fragments(const model::Graph& graph, const FragmentOptions& options, const StageHints& hints) {
  return fragments_counted(graph, options, hints).first;
}

model::Graph straighten(const model::Graph& graph, const StraightenOptions& options, const StageHints& hints) {
  check_length("straighten", "tolerance_m", options.tolerance_m);
  check_bend("straighten", options.bend_threshold_deg);
  return apply(graph, hints, options.keep_geometry, false, [&](WorkGraph& work) {
           detail::dissolve_straight_nodes(work, options.bend_threshold_deg, options.tolerance_m);
           return std::size_t(0);
         })
      .first;
}

model::Graph merge_duplicate_corridors(const model::Graph& graph, const StageHints& hints) {
  return apply(graph, hints, false, false, [](WorkGraph& work) {
           detail::merge_duplicates(work);
           return std::size_t(0);
         })
      .first;
}

model::Graph keep_largest_component(const model::Graph& graph, const StageHints& hints) {
  return largest_counted(graph, hints).first;
}

namespace detail {

Pipeline cleanup_stages(const BuildOptions& options, const StageHints& hints, bool node_crossings, CleanupCounts* counts) {
  check_length("cleanup_pipeline", "consolidate_tolerance_m", options.consolidate_tolerance_m);
  check_length("cleanup_pipeline", "min_fragment_m", options.min_fragment_m);
  check_length("cleanup_pipeline", "straighten_tolerance_m", options.straighten_tolerance_m);
  check_bend("cleanup_pipeline", options.bend_threshold_deg);
  // The stages' counts: the caller's, else a private one that lives as long as the stages.
  const std::shared_ptr<CleanupCounts> shared =
      counts ? std::shared_ptr<CleanupCounts>(counts, [](CleanupCounts*) {}) : std::make_shared<CleanupCounts>();
  Pipeline pipeline;
  if (options.consolidate_tolerance_m > 0.0)
    pipeline.push_back({"consolidate_junctions", [shared, hints, tolerance = options.consolidate_tolerance_m](const model::Graph& g) {
                          auto [out, merged] = consolidate_counted(g, {tolerance}, hints, shared->crossings);
                          shared->consolidated += merged;
                          return out;
                        }});
  if (node_crossings)
    pipeline.push_back({"node_crossings", [shared, hints](const model::Graph& g) {
                          auto [out, made] = crossings_counted(g, hints);
                          shared->crossings += made;
                          return out;
                        }});
  pipeline.push_back({"snap_to_grid", [hints](const model::Graph& g) { return snap_to_grid(g, {0.001}, hints); }});
  pipeline.push_back({"drop_fragments", [shared, hints, options](const model::Graph& g) {
                        // Dropping a fragment can leave a straight node, dissolving one a shorter
                        // dead end: in turn until a drop drops nothing.
                        model::Graph out = g;
                        for (std::size_t dropped = 1; dropped > 0;) {
                          auto [after, n] = fragments_counted(out, {options.min_fragment_m}, hints);
                          dropped = n;
                          shared->fragments_dropped += n;
                          out = straighten(after, {options.bend_threshold_deg, options.straighten_tolerance_m, true}, hints);
                        }
                        return out;
                      }});
  pipeline.push_back({"merge_duplicate_corridors", [hints](const model::Graph& g) { return merge_duplicate_corridors(g, hints); }});
  if (options.keep_largest_component)
    pipeline.push_back({"keep_largest_component", [shared, hints](const model::Graph& g) {
                          auto [out, dropped] = largest_counted(g, hints);
                          shared->nodes_in_smaller_components += dropped;
                          return out;
                        }});
  return pipeline;
}

}  // namespace detail

Pipeline cleanup_pipeline(const BuildOptions& options, const StageHints& hints) {
  return detail::cleanup_stages(options, hints, false, nullptr);
}

PipelineResult run_pipeline(model::Graph graph, const Pipeline& pipeline) {
  PipelineResult result;
  for (const Stage& stage : pipeline) {
    StageRecord record{stage.name, graph.nodes.size(), 0, graph.corridors.size(), 0};
    graph = stage.run(graph);
    record.nodes_after = graph.nodes.size();
    record.corridors_after = graph.corridors.size();
    result.records.push_back(std::move(record));
  }
  result.graph = std::move(graph);
  return result;
}

}  // namespace routegraph::importers
