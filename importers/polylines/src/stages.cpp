// The stage functions of stages.hpp: model::Graph -> the builder's WorkGraph -> one clean-up
// pass of cleanup.cpp -> model::Graph, per pass. The stages are defined once, as passes
// (detail::PassStage); build_graph runs the very same list (cleanup_pass_stages) on its
// detail::StagedGraph, which gives every pass the input this round trip would give it.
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

void check_bend(const char* stage, double degrees) {
  if (!std::isfinite(degrees) || degrees <= 0.0 || degrees >= 180.0)
    throw ContractError(std::string(stage) + ": bend_threshold_deg must be in (0, 180), got " + std::to_string(degrees));
}

// The passes on a model::Graph: each converts it to a working graph, runs and converts back.
class ModelRunner final : public detail::PassRunner {
 public:
  ModelRunner(const model::Graph& graph, const StageHints& hints) : input_(graph), hints_(hints) {}
  std::size_t pass(const detail::PassBody& body, bool keep_merged_geometry, bool drop_isolated) override {
    const model::Graph& current = graph_ ? *graph_ : input_;
    Working w = to_work(current, hints_);
    const std::size_t count = body(w.work);
    graph_ = from_work(current, w, keep_merged_geometry, drop_isolated);
    return count;
  }
  model::Graph result() && { return graph_ ? std::move(*graph_) : input_; }

 private:
  const model::Graph& input_;
  const StageHints& hints_;
  std::optional<model::Graph> graph_;
};

model::Graph run_stage(const model::Graph& graph, const StageHints& hints, const detail::PassStage& stage) {
  ModelRunner runner(graph, hints);
  stage.run(runner);
  return std::move(runner).result();
}

// The stages as passes; counts (may be null) gets what they count. One definition for both
// routes: the stage functions (ModelRunner) and build_graph (detail::StagedGraph).
using detail::CleanupCounts;
using detail::PassRunner;
using detail::PassStage;

PassStage consolidate_stage(double tolerance_m, CleanupCounts* counts) {
  return {"consolidate_junctions", [tolerance_m, counts](PassRunner& runner) {
            runner.pass(
                [&](WorkGraph& work) {
                  const std::size_t merged = detail::consolidate(work, tolerance_m);
                  // Moving junctions to their centroids can make corridors cross.
                  const std::size_t made = merged > 0 ? detail::split_at_crossings(work) : 0;
                  if (counts) counts->consolidated += merged, counts->crossings += made;
                  return merged;
                },
                false, false);
          }};
}

PassStage crossings_stage(CleanupCounts* counts) {
  return {"node_crossings", [counts](PassRunner& runner) {
            const std::size_t made =
                runner.pass([](WorkGraph& work) { return detail::split_at_crossings(work); }, false, false);
            if (counts) counts->crossings += made;
          }};
}

PassStage grid_stage(double resolution_m) {
  return {"snap_to_grid", [resolution_m](PassRunner& runner) {
            runner.pass(
                [resolution_m](WorkGraph& work) {
                  detail::round_and_merge(work, resolution_m);
                  return std::size_t(0);
                },
                false, false);
          }};
}

std::size_t fragments_pass(PassRunner& runner, double min_length_m, CleanupCounts* counts) {
  const std::size_t dropped =
      runner.pass([min_length_m](WorkGraph& work) { return detail::drop_fragments(work, min_length_m); }, false, false);
  if (counts) counts->fragments_dropped += dropped;
  return dropped;
}

void straighten_pass(PassRunner& runner, const StraightenOptions& options) {
  runner.pass(
      [options](WorkGraph& work) {
        detail::dissolve_straight_nodes(work, options.bend_threshold_deg, options.tolerance_m);
        return std::size_t(0);
      },
      options.keep_geometry, false);
}

PassStage duplicates_stage() {
  return {"merge_duplicate_corridors", [](PassRunner& runner) {
            runner.pass(
                [](WorkGraph& work) {
                  detail::merge_duplicates(work);
                  return std::size_t(0);
                },
                false, false);
          }};
}

PassStage largest_stage(CleanupCounts* counts) {
  return {"keep_largest_component", [counts](PassRunner& runner) {
            const std::size_t dropped = runner.pass([](WorkGraph& work) { return detail::keep_largest(work); }, false, true);
            if (counts) counts->nodes_in_smaller_components += dropped;
          }};
}

}  // namespace

model::Graph consolidate_junctions(const model::Graph& graph, const ConsolidateOptions& options, const StageHints& hints) {
  check_length("consolidate_junctions", "tolerance_m", options.tolerance_m);
  return run_stage(graph, hints, consolidate_stage(options.tolerance_m, nullptr));
}

model::Graph node_crossings(const model::Graph& graph, const StageHints& hints) {
  return run_stage(graph, hints, crossings_stage(nullptr));
}

model::Graph snap_to_grid(const model::Graph& graph, const GridOptions& options, const StageHints& hints) {
  if (!std::isfinite(options.resolution_m) || options.resolution_m <= 0.0)
    throw ContractError("snap_to_grid: resolution_m must be finite and > 0, got " + std::to_string(options.resolution_m));
  return run_stage(graph, hints, grid_stage(options.resolution_m));
}

model::Graph drop_fragments(const model::Graph& graph, const FragmentOptions& options, const StageHints& hints) {
  check_length("drop_fragments", "min_length_m", options.min_length_m);
  return run_stage(graph, hints, {"drop_fragments", [&](PassRunner& runner) { fragments_pass(runner, options.min_length_m, nullptr); }});
}

model::Graph straighten(const model::Graph& graph, const StraightenOptions& options, const StageHints& hints) {
  check_length("straighten", "tolerance_m", options.tolerance_m);
  check_bend("straighten", options.bend_threshold_deg);
  return run_stage(graph, hints, {"straighten", [&](PassRunner& runner) { straighten_pass(runner, options); }});
}

model::Graph merge_duplicate_corridors(const model::Graph& graph, const StageHints& hints) {
  return run_stage(graph, hints, duplicates_stage());
}

model::Graph keep_largest_component(const model::Graph& graph, const StageHints& hints) {
  return run_stage(graph, hints, largest_stage(nullptr));
}

namespace detail {

model::Graph run_on_model(const model::Graph& graph, const StageHints& hints, const PassStage& stage) {
  return run_stage(graph, hints, stage);
}

std::vector<PassStage> cleanup_pass_stages(const BuildOptions& options, bool node_crossings, CleanupCounts* counts) {
  check_length("cleanup_pipeline", "consolidate_tolerance_m", options.consolidate_tolerance_m);
  check_length("cleanup_pipeline", "min_fragment_m", options.min_fragment_m);
  check_length("cleanup_pipeline", "straighten_tolerance_m", options.straighten_tolerance_m);
  check_bend("cleanup_pipeline", options.bend_threshold_deg);
  std::vector<PassStage> stages;
  if (options.consolidate_tolerance_m > 0.0) stages.push_back(consolidate_stage(options.consolidate_tolerance_m, counts));
  if (node_crossings) stages.push_back(crossings_stage(counts));
  stages.push_back(grid_stage(0.001));
  const StraightenOptions straight{options.bend_threshold_deg, options.straighten_tolerance_m, true};
  stages.push_back({"drop_fragments", [counts, min_length = options.min_fragment_m, straight](PassRunner& runner) {
                      // Dropping a fragment can leave a straight node, dissolving one a shorter
                      // dead end: in turn until a drop drops nothing.
                      for (std::size_t dropped = 1; dropped > 0;) {
                        dropped = fragments_pass(runner, min_length, counts);
                        straighten_pass(runner, straight);
                      }
                    }});
  stages.push_back(duplicates_stage());
  if (options.keep_largest_component) stages.push_back(largest_stage(counts));
  return stages;
}

}  // namespace detail

Pipeline cleanup_pipeline(const BuildOptions& options, const StageHints& hints) {
  Pipeline pipeline;
  for (PassStage& stage : detail::cleanup_pass_stages(options, false, nullptr))
    pipeline.push_back({stage.name, [stage, hints](const model::Graph& g) { return run_stage(g, hints, stage); }});
  return pipeline;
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
