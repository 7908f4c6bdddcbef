// build_graph: checks the options, cleans the lines, nodes them and makes the straight corridors
// (internal.hpp), runs the clean-up stages of stages.hpp on them (as a StagedGraph) and writes
// the model::Graph and the BuildReport.
#include <algorithm>
#include <cmath>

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
    update(std::move(now), lines, input, reason);
  }
  std::size_t present() const { return static_cast<std::size_t>(std::count(present_.begin(), present_.end(), 1)); }
  void update(std::vector<char> now, const std::vector<CleanLine>& lines, const std::vector<SourceLine>& input,
              const char* reason) {
    for (std::size_t l = 0; l < present_.size(); ++l)
      if (present_[l] && !now[l]) report_.dropped.push_back({input[lines[l].input].id, reason});
    present_ = std::move(now);
  }

 private:
  std::vector<char> present_;
  BuildReport& report_;
};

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

  bool crossings_left = false;
  WorkGraph work;
  {
    const detail::Noded noded = detail::node_lines(clean, options.snap_tolerance_m);
    r.crossings = noded.crossings;
    r.snapped_ends = noded.snapped_ends;
    work = detail::build_corridors(clean, noded, options, r.bends, crossings_left);
  }  // the noded lines go before the clean-up
  LineTracker tracker(clean.size(), r);
  tracker.after(work, clean, lines, "collapsed to a point by snapping");

  // The clean-up: cleanup_pipeline's stages (stages.hpp), with node_crossings after
  // consolidation if a snapped end left corridors crossing, run on one working graph.
  detail::StagedGraph staged(std::move(work), clean);
  detail::CleanupCounts counts;
  for (const detail::PassStage& stage : detail::cleanup_pass_stages(options, crossings_left, &counts)) {
    stage.run(staged);
    if (const char* reason = reason_of(stage.name)) tracker.update(staged.lines_present(), clean, lines, reason);
  }
  r.crossings += counts.crossings;
  r.consolidated = counts.consolidated;
  r.fragments_dropped = counts.fragments_dropped;
  r.nodes_in_smaller_components = counts.nodes_in_smaller_components;
  r.lines_used = tracker.present();

  result.graph = staged.write(lines, strings, options.default_width_m);
  if (result.graph.corridors.empty())
    throw InputError("lines", "no corridor remains of " + std::to_string(lines.size()) + " line(s) (" +
                         std::to_string(r.dropped.size()) + " dropped)");
  return result;
}

}  // namespace routegraph::importers
