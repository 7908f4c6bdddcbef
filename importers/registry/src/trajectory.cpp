// trajectory: a driven ground-truth path (CARMEN log or CSV drive) -> route graph
// (importers/trajectory).
#include "internal.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/registry/report_json.hpp"

namespace routegraph::importers::detail {
namespace {

const char* corner_finder_name(TrajectoryCorners corners) {
  return corners == TrajectoryCorners::simplify ? "simplify" : "generalizer";
}

}  // namespace

Importer trajectory_importer() {
  OptionSpec corners;
  corners.name = "--corners";
  corners.value_name = "FINDER";
  corners.help = "corner finder: generalizer (the route generalizer of core/corners) or simplify (Douglas-Peucker, "
                 "then gentle bends removed)";
  corners.default_note = corner_finder_name(TrajectoryOptions{}.corners);
  corners.parse = [](ImportOptions& o, const std::string& text) {
    if (text == "generalizer") o.trajectory.corners = TrajectoryCorners::generalizer;
    else if (text == "simplify") o.trajectory.corners = TrajectoryCorners::simplify;
    else throw UsageError("--corners: '" + text + "' is not one of generalizer, simplify");
  };
  OptionSpec merge = positive("--merge-radius", "METRES", "metres: closer points are one node, closer to a corridor lie on it",
                              [](ImportOptions& o) { return &o.trajectory.merge_radius_m; });
  TrajectoryOptions generalizer, simplify;
  simplify.corners = TrajectoryCorners::simplify;
  merge.default_note = shortest(merge_radius(generalizer)) + " with generalizer corners, " +
                       shortest(merge_radius(simplify)) + " with simplify";
  OptionSpec corner_deg = typed("--min-corner-deg", "DEG", "degrees: smaller bends are corridor geometry, not corners",
                                [](ImportOptions& o) { return &o.trajectory.min_corner_deg; });
  corner_deg.min = 1.0;
  corner_deg.max = 179.0;
  OptionSpec length = positive("--min-length", "METRES",
                               "metres: shorter dead ends are dropped; with simplify corners shorter corridors are contracted",
                               [](ImportOptions& o) { return &o.trajectory.min_length_m; });
  OptionSpec skip = typed("--skip-bad-lines", "", "skip malformed log lines (counted) instead of failing",
                          [](ImportOptions& o) { return &o.skip_bad_lines; });
  Importer importer{"trajectory",
                    "a driven ground-truth path (CARMEN log or CSV drive): corners -> nodes, legs -> corridors",
                    "CARMEN log or CSV drive (.gz too)", {corners, merge, corner_deg, length, skip}, {}};
  importer.run = [](const std::filesystem::path& input, const ImportOptions& options) {
    drives::ReadOptions read;
    read.skip_bad_lines = options.skip_bad_lines;
    const drives::Drive drive = drives::read_drive(input, read);
    TrajectoryOptions trajectory = options.trajectory;
    if (options.default_width_m) trajectory.default_width_m = *options.default_width_m;
    trajectory.graph_name = options.graph_name;
    TrajectoryImport imported = import_trajectory(drive, trajectory);
    ImportResult result;
    result.graph = std::move(imported.graph);
    result.report["corner_finder"] = corner_finder_name(trajectory.corners);
    result.report["merge_radius_m"] = merge_radius(trajectory);
    const ReportJson counts = to_json(imported.report);
    result.report["samples"] = counts["samples"];
    result.report["skipped_lines"] = drive.skipped_lines;
    for (const auto& [key, value] : counts.items())
      if (key != "samples") result.report[key] = value;
    return result;
  };
  return importer;
}

}  // namespace routegraph::importers::detail
