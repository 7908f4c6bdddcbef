// `routegraph import trajectory LOG`: a driven ground-truth path -> route graph
// (importers/trajectory).
#include "commands/import.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/importers/trajectory.hpp"

namespace routegraph::cli::import {
namespace {

struct TrajectoryState {
  importers::TrajectoryOptions options;
  std::string corner_finder = "generalizer";
};

Imported run_trajectory(const TrajectoryState& state, const std::string& input, const CommonOptions& common) {
  drives::ReadOptions read;
  read.skip_bad_lines = common.skip_bad_lines;
  const drives::Drive drive = drives::read_drive(input, read);
  importers::TrajectoryOptions trajectory = state.options;
  trajectory.corners = state.corner_finder == "simplify" ? importers::TrajectoryCorners::simplify
                                                         : importers::TrajectoryCorners::generalizer;
  if (common.default_width_m) trajectory.default_width_m = *common.default_width_m;
  trajectory.graph_name = common.graph_name;
  importers::TrajectoryReport report;
  Imported result;
  result.graph = importers::graph_from_trajectory(drive, trajectory, &report);
  result.report["corner_finder"] = state.corner_finder;
  result.report["merge_radius_m"] = importers::merge_radius(trajectory);
  result.report["samples"] = report.samples;
  result.report["skipped_lines"] = drive.skipped_lines;
  result.report["legs"] = report.legs;
  result.report["corners"] = report.corners;
  result.report["dropped_nodes"] = report.dropped_nodes;
  result.report["measured_widths"] = report.measured_widths;
  return result;
}

}  // namespace

std::vector<Kind> trajectory_kinds() {
  auto state = std::make_shared<TrajectoryState>();
  Kind kind;
  kind.name = "trajectory";
  kind.what = "a driven ground-truth path (CARMEN log or CSV drive): corners -> nodes, legs -> corridors";
  kind.add_options = [state](CLI::App& sub) {
    auto* group = sub.add_option_group("trajectory", "options of the trajectory kind");
    group->add_option("--corners", state->corner_finder,
                      "corner finder: generalizer (the localizer's route generalizer, default) or simplify "
                      "(Douglas-Peucker, then gentle bends removed)")
        ->check(CLI::IsMember({"generalizer", "simplify"}));
    group->add_option("--merge-radius", state->options.merge_radius_m,
                      "metres: closer points are one node, closer to a corridor lie on it "
                      "(default 1.5 with generalizer corners, 2.5 with simplify)")
        ->check(positive_metres());
    group->add_option("--min-corner-deg", state->options.min_corner_deg,
                      "degrees: smaller bends are corridor geometry, not corners (default 30)")
        ->check(CLI::Range(1.0, 179.0));
    group->add_option("--min-length", state->options.min_length_m,
                      "metres: shorter dead ends are dropped; with simplify corners shorter corridors are "
                      "contracted (default 3)")
        ->check(positive_metres());
  };
  kind.run = [state](const std::string& input, const CommonOptions& common, const Context&) {
    return run_trajectory(*state, input, common);
  };
  return {kind};
}

}  // namespace routegraph::cli::import
