// build_graph: checks the options, cleans the lines, runs the stages of internal.hpp in order
// and writes the model::Graph and the BuildReport.
#include <algorithm>
#include <cmath>
#include <numeric>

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
    for (std::size_t l = 0; l < present_.size(); ++l)
      if (present_[l] && !now[l]) report_.dropped.push_back({input[lines[l].input].id, reason});
    present_ = std::move(now);
  }
  std::size_t present() const { return static_cast<std::size_t>(std::count(present_.begin(), present_.end(), 1)); }

 private:
  std::vector<char> present_;
  BuildReport& report_;
};

model::Graph write_graph(const WorkGraph& work, const std::vector<CleanLine>& lines, const std::vector<SourceLine>& input,
                         const detail::StringTable& strings, const BuildOptions& options) {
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
    out.position = {std::round(node.position.x() * 1000.0) / 1000.0, std::round(node.position.y() * 1000.0) / 1000.0};
    if (node.level) out.level = strings.text(node.level);
    graph.nodes.push_back(std::move(out));
  }
  for (const auto& c : work.corridors) {
    if (!c.alive) continue;
    model::Corridor out;
    out.id = "c" + std::to_string(graph.corridors.size() + 1);
    const bool reverse = !c.attributes.forward;  // one-way against the drawing: store it driven from -> to
    out.from = node_id[reverse ? c.to : c.from];
    out.to = node_id[reverse ? c.from : c.to];
    out.oneway = !(c.attributes.forward && c.attributes.backward);
    out.width = c.attributes.width ? c.attributes.width : options.default_width_m;
    if (c.attributes.name) out.name = strings.text(c.attributes.name);
    for (std::uint32_t l : c.lines) {
      const std::string& id = input[lines[l].input].id;
      if (std::find(out.provenance.begin(), out.provenance.end(), id) == out.provenance.end()) out.provenance.push_back(id);
    }
    graph.corridors.push_back(std::move(out));
  }
  return graph;
}

}  // namespace

model::Graph build_graph(const std::vector<SourceLine>& lines, const BuildOptions& options, BuildReport* report) {
  check_options(options);
  BuildReport local;
  BuildReport& r = report ? *report : local;
  r = BuildReport{};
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
  WorkGraph work = detail::build_corridors(clean, noded, options, r.bends, crossings_left);
  LineTracker tracker(clean.size(), r);
  tracker.after(work, clean, lines, "collapsed to a point by snapping");

  r.consolidated = detail::consolidate(work, options.consolidate_tolerance_m);
  tracker.after(work, clean, lines, "inside a consolidated junction");
  // Moving junctions to their centroids can make corridors cross; so can a snapped end.
  if (r.consolidated > 0 || crossings_left) r.crossings += detail::split_at_crossings(work);
  detail::round_and_merge(work);
  tracker.after(work, clean, lines, "shorter than 1 mm");
  // Dropping a fragment can leave a straight degree-2 node (the stem of a T), dissolving one
  // can leave a shorter dead end: repeat until nothing changes.
  for (std::size_t dropped = 1; dropped > 0;) {
    dropped = detail::drop_fragments(work, options.min_fragment_m);
    r.fragments_dropped += dropped;
    detail::dissolve_straight_nodes(work, options.bend_threshold_deg, options.straighten_tolerance_m);
  }
  tracker.after(work, clean, lines, "only dead-end fragments shorter than min_fragment_m");
  detail::merge_duplicates(work);
  if (options.keep_largest_component) {
    r.nodes_in_smaller_components = detail::keep_largest(work);
    tracker.after(work, clean, lines, "in a smaller connected component");
  }
  r.lines_used = tracker.present();

  model::Graph graph = write_graph(work, clean, lines, strings, options);
  if (graph.corridors.empty())
    throw InputError("lines", "no corridor remains of " + std::to_string(lines.size()) + " line(s) (" +
                         std::to_string(r.dropped.size()) + " dropped)");
  return graph;
}

}  // namespace routegraph::importers
