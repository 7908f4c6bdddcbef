// build_graph: checks the options, cleans the lines, nodes them and makes the straight corridors
// (internal.hpp), runs the clean-up stages of stages.hpp on them and writes the model::Graph and
// the BuildReport.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "internal.hpp"
#include "routegraph/error.hpp"

namespace routegraph::importers {
namespace detail {

int StringTable::intern(const std::optional<std::string>& text) {
  if (!text) return 0;
  auto [it, added] = ids_.try_emplace(*text, static_cast<int>(texts_.size() + 1));
  if (added) texts_.push_back(*text);
  return it->second;
}

}  // namespace detail

namespace {

using detail::CleanLine;
using detail::WorkGraph;

constexpr double kMaxCoordinate = 1e7;  // metres; validation calls larger positions out of range

void check_options(const BuildOptions& options) {
  const std::pair<const char*, double> lengths[] = {{"snap_tolerance_m", options.snap_tolerance_m},
                                                    {"consolidate_tolerance_m", options.consolidate_tolerance_m},
                                                    {"straighten_tolerance_m", options.straighten_tolerance_m},
                                                    {"min_fragment_m", options.min_fragment_m}};
  for (const auto& [name, value] : lengths)
    if (!std::isfinite(value) || value < 0.0)
      throw ContractError(std::string("build_graph: ") + name + " must be finite and >= 0, got " + std::to_string(value));
  if (!std::isfinite(options.bend_threshold_deg) || options.bend_threshold_deg <= 0.0 || options.bend_threshold_deg >= 180.0)
    throw ContractError("build_graph: bend_threshold_deg must be in (0, 180), got " + std::to_string(options.bend_threshold_deg));
  if (options.default_width_m && (!std::isfinite(*options.default_width_m) || *options.default_width_m <= 0.0))
    throw ContractError("build_graph: default_width_m must be finite and > 0, got " + std::to_string(*options.default_width_m));
}

// The reason a line cannot be used at all, or empty; fills `clean` otherwise.
std::string clean_line(const SourceLine& line, CleanLine& clean) {
  for (const model::Vec2& p : line.points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return "not finite";
    if (std::abs(p.x()) > kMaxCoordinate || std::abs(p.y()) > kMaxCoordinate) return "coordinate beyond 1e7 m";
  }
  for (const model::Vec2& p : line.points)
    if (clean.points.empty() || (p - clean.points.back()).norm() > 1e-9) clean.points.push_back(p);
  if (clean.points.size() < 2) return "fewer than 2 distinct points";
  if (line.width && std::isfinite(*line.width) && *line.width > 0.0) clean.width = line.width;  // else: no width
  clean.oneway = line.oneway;
  return {};
}

// The clean index of every line a corridor of the staged graph came from (its provenance
// holds them as text until write_graph).
template <class Visit>
void for_each_line(const model::Corridor& corridor, Visit&& visit) {
  for (const std::string& text : corridor.provenance) {
    std::uint32_t line = 0;
    std::from_chars(text.data(), text.data() + text.size(), line);
    visit(line);
  }
}

// Which lines still contribute to a corridor; lines that stop contributing during a stage get
// that stage's reason in the report.
class LineTracker {
 public:
  LineTracker(std::size_t lines, BuildReport& report) : present_(lines, 1), report_(report) {}

  void after(const WorkGraph& graph, const std::vector<CleanLine>& lines, const std::vector<SourceLine>& input,
             const char* reason) {
    std::vector<char> now(present_.size(), 0);
    for (const auto& c : graph.corridors)
      if (c.alive)
        for (std::uint32_t l : c.lines) now[l] = 1;
    update(std::move(now), lines, input, reason);
  }
  void after(const model::Graph& graph, const std::vector<CleanLine>& lines, const std::vector<SourceLine>& input,
             const char* reason) {
    std::vector<char> now(present_.size(), 0);
    for (const model::Corridor& c : graph.corridors) for_each_line(c, [&](std::uint32_t l) { now[l] = 1; });
    update(std::move(now), lines, input, reason);
  }
  std::size_t present() const { return static_cast<std::size_t>(std::count(present_.begin(), present_.end(), 1)); }

 private:
  void update(std::vector<char> now, const std::vector<CleanLine>& lines, const std::vector<SourceLine>& input,
              const char* reason) {
    for (std::size_t l = 0; l < present_.size(); ++l)
      if (present_[l] && !now[l]) report_.dropped.push_back({input[lines[l].input].id, reason});
    present_ = std::move(now);
  }
  std::vector<char> present_;
  BuildReport& report_;
};

// The straight corridors as a model::Graph for the clean-up stages: nodes "n1", ... in
// first-seen order, corridors stored in a direction they may be driven in, their original line
// points as geometry, their clean line indices as provenance; the corners (bends) by id.
model::Graph staged_graph(const WorkGraph& work, const detail::StringTable& strings, std::unordered_set<std::string>& corners) {
  std::vector<char> used(work.nodes.size(), 0);
  for (const auto& c : work.corridors)
    if (c.alive) used[c.from] = used[c.to] = 1;
  std::vector<std::uint32_t> order;
  for (std::uint32_t n = 0; n < work.nodes.size(); ++n)
    if (used[n]) order.push_back(n);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return work.nodes[a].rank < work.nodes[b].rank; });
  model::Graph graph;
  std::vector<std::string> node_id(work.nodes.size());
  for (std::uint32_t n : order) {
    const detail::WorkNode& node = work.nodes[n];
    model::Node out;
    out.id = node_id[n] = "n" + std::to_string(graph.nodes.size() + 1);
    out.position = node.position;
    if (node.level) out.level = strings.text(node.level);
    if (node.bend) corners.insert(out.id);
    graph.nodes.push_back(std::move(out));
  }
  for (const auto& c : work.corridors) {
    if (!c.alive) continue;
    model::Corridor out;
    out.id = "c" + std::to_string(graph.corridors.size() + 1);
    const bool reverse = !c.attributes.forward;  // one-way against the drawing: stored driven from -> to
    out.from = node_id[reverse ? c.to : c.from];
    out.to = node_id[reverse ? c.from : c.to];
    out.oneway = !(c.attributes.forward && c.attributes.backward);
    out.width = c.attributes.width;
    if (c.attributes.name) out.name = strings.text(c.attributes.name);
    for (std::uint32_t l : c.lines) out.provenance.push_back(std::to_string(l));
    if (!c.shape.empty()) out.geometry = detail::polyline_of(work, c, reverse);
    graph.corridors.push_back(std::move(out));
  }
  return graph;
}

// What the stages cannot read from the staged graph: each corridor's level (that of its first
// line with one: the chains' rule) and OSM layer (that of its last line), the corners.
StageHints staged_hints(const std::vector<CleanLine>& lines, const detail::StringTable& strings,
                        const std::unordered_set<std::string>& corners) {
  StageHints hints;
  hints.plane = [&lines, &strings](const model::Corridor& corridor) {
    std::uint32_t first_level = 0xffffffffu, last = 0;
    for_each_line(corridor, [&](std::uint32_t l) {
      if (lines[l].level && l < first_level) first_level = l;
      last = std::max(last, l);
    });
    StageHints::Plane plane;
    if (first_level != 0xffffffffu) plane.level = strings.text(lines[first_level].level);
    plane.layer = lines[last].layer;
    return plane;
  };
  hints.corner = [&corners](const model::Node& node) { return corners.count(node.id) > 0; };
  return hints;
}

// The output: nodes "n1", ... and corridors "c1", ... in the staged graph's order, straight,
// positions on the 1 mm grid, provenance the lines' ids in input order.
model::Graph write_graph(const model::Graph& staged, const std::vector<CleanLine>& lines, const std::vector<SourceLine>& input,
                         const BuildOptions& options) {
  model::Graph graph;
  std::unordered_map<std::string, std::string> node_id;
  for (const model::Node& node : staged.nodes) {
    model::Node out;
    out.id = node_id[node.id] = "n" + std::to_string(graph.nodes.size() + 1);
    out.position = {std::round(node.position.x() * 1000.0) / 1000.0, std::round(node.position.y() * 1000.0) / 1000.0};
    out.level = node.level;
    graph.nodes.push_back(std::move(out));
  }
  for (const model::Corridor& c : staged.corridors) {
    model::Corridor out;
    out.id = "c" + std::to_string(graph.corridors.size() + 1);
    out.from = node_id.at(c.from);
    out.to = node_id.at(c.to);
    out.oneway = c.oneway;
    out.width = c.width ? c.width : options.default_width_m;
    out.name = c.name;
    std::vector<std::uint32_t> used;
    for_each_line(c, [&](std::uint32_t l) { used.push_back(l); });
    std::sort(used.begin(), used.end());
    for (std::uint32_t l : used) {
      const std::string& id = input[lines[l].input].id;
      if (std::find(out.provenance.begin(), out.provenance.end(), id) == out.provenance.end()) out.provenance.push_back(id);
    }
    graph.corridors.push_back(std::move(out));
  }
  return graph;
}

// The reason a line stops contributing in a clean-up stage, or nullptr if none can.
const char* reason_of(const std::string& stage) {
  if (stage == "consolidate_junctions") return "inside a consolidated junction";
  if (stage == "snap_to_grid") return "shorter than 1 mm";
  if (stage == "drop_fragments") return "only dead-end fragments shorter than min_fragment_m";
  if (stage == "keep_largest_component") return "in a smaller connected component";
  return nullptr;
}

}  // namespace

BuildResult build_graph(const std::vector<SourceLine>& lines, const BuildOptions& options) {
  check_options(options);
  BuildResult result;
  BuildReport& r = result.report;
  r.lines_in = lines.size();

  detail::StringTable strings;
  std::vector<CleanLine> clean;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    CleanLine line;
    line.input = static_cast<std::uint32_t>(i);
    if (std::string reason = clean_line(lines[i], line); !reason.empty()) {
      r.dropped.push_back({lines[i].id, std::move(reason)});
      continue;
    }
    line.level = strings.intern(lines[i].level);
    line.name = strings.intern(lines[i].name);
    line.layer = lines[i].layer;
    clean.push_back(std::move(line));
  }

  const detail::Noded noded = detail::node_lines(clean, options.snap_tolerance_m);
  r.crossings = noded.crossings;
  r.snapped_ends = noded.snapped_ends;
  bool crossings_left = false;
  const WorkGraph work = detail::build_corridors(clean, noded, options, r.bends, crossings_left);
  LineTracker tracker(clean.size(), r);
  tracker.after(work, clean, lines, "collapsed to a point by snapping");

  // The clean-up: cleanup_pipeline's stages (stages.hpp), with node_crossings after
  // consolidation if a snapped end left corridors crossing.
  std::unordered_set<std::string> corners;
  model::Graph graph = staged_graph(work, strings, corners);
  detail::CleanupCounts counts;
  for (const Stage& stage : detail::cleanup_stages(options, staged_hints(clean, strings, corners), crossings_left, &counts)) {
    graph = stage.run(graph);
    if (const char* reason = reason_of(stage.name)) tracker.after(graph, clean, lines, reason);
  }
  r.crossings += counts.crossings;
  r.consolidated = counts.consolidated;
  r.fragments_dropped = counts.fragments_dropped;
  r.nodes_in_smaller_components = counts.nodes_in_smaller_components;
  r.lines_used = tracker.present();

  result.graph = write_graph(graph, clean, lines, options);
  if (result.graph.corridors.empty())
    throw InputError("lines", "no corridor remains of " + std::to_string(lines.size()) + " line(s) (" +
                         std::to_string(r.dropped.size()) + " dropped)");
  return result;
}

}  // namespace routegraph::importers
