// routegraph import KIND INPUT -o OUT [kind options] [--report-json FILE] [--force]
// Builds a route graph from another kind of data. Kinds: trajectory (a driven ground-truth
// path); osm, geojson, svg, indoorgml and occupancy are planned and get their row in kKinds.
#include <algorithm>
#include <fstream>
#include <iostream>

#include "commands/commands.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/importers/trajectory.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli {
namespace {

struct ImportOptions {
  std::string kind, input, output, report_json;
  bool force = false;
  bool skip_bad_lines = false;
  importers::TrajectoryOptions trajectory;
  std::string corner_finder = "generalizer";
};

/// What one importer made: the graph and its kind-specific report lines (label, value).
struct Imported {
  model::Graph graph;
  Json report = Json::object();
};

Imported import_trajectory(const ImportOptions& options) {
  drives::ReadOptions read;
  read.skip_bad_lines = options.skip_bad_lines;
  const drives::Drive drive = drives::read_drive(options.input, read);
  importers::TrajectoryOptions trajectory = options.trajectory;
  trajectory.corners = options.corner_finder == "simplify" ? importers::TrajectoryCorners::simplify
                                                           : importers::TrajectoryCorners::generalizer;
  importers::TrajectoryReport report;
  Imported result{importers::graph_from_trajectory(drive, trajectory, &report)};
  result.report["corner_finder"] = options.corner_finder;
  result.report["merge_radius_m"] = importers::merge_radius(trajectory);
  result.report["samples"] = report.samples;
  result.report["skipped_lines"] = drive.skipped_lines;
  result.report["legs"] = report.legs;
  result.report["corners"] = report.corners;
  result.report["dropped_nodes"] = report.dropped_nodes;
  result.report["measured_widths"] = report.measured_widths;
  return result;
}

struct Kind {
  const char* name;
  const char* what;
  Imported (*run)(const ImportOptions&);  // nullptr: planned, not yet available
};

const Kind kKinds[] = {
    {"trajectory", "a driven ground-truth path (CARMEN log or CSV drive): corners -> nodes, legs -> corridors",
     import_trajectory},
};

std::string kind_names() {
  std::string names;
  for (const Kind& kind : kKinds) names += std::string(names.empty() ? "" : ", ") + kind.name;
  return names;
}

void write_report_json(const std::string& path, const Json& json) {
  io::write_file_atomic(path, json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
}

int run_import(const ImportOptions& options, const Context& context) {
  const auto kind = std::find_if(std::begin(kKinds), std::end(kKinds),
                                 [&](const Kind& k) { return options.kind == k.name; });
  if (kind == std::end(kKinds))
    throw UsageError("unknown import kind '" + options.kind + "' (known: " + kind_names() + ")");
  io::format_from_path(options.output);  // a wrong extension fails before the work

  Imported imported = kind->run(options);
  const model::Graph& graph = imported.graph;
  const model::Topology topology(graph);
  const validation::Report validation = validation::validate(graph);
  double total = 0.0;
  for (const model::Corridor& c : graph.corridors) total += model::corridor_length(graph, c);

  Json report = Json::object();
  report["kind"] = options.kind;
  report["input"] = options.input;
  report["output"] = options.output;
  for (const auto& [key, value] : imported.report.items()) report[key] = value;
  report["nodes"] = graph.nodes.size();
  report["corridors"] = graph.corridors.size();
  report["junctions"] = topology.junction_count();
  report["turn_junctions"] = topology.turn_junction_count();
  report["total_length_m"] = total;
  report["validation"] = {{"errors", validation.errors}, {"warnings", validation.warnings}, {"infos", validation.infos}};

  if (!context.quiet) {
    // One aligned "label: value" line per report entry, in report order; labels from the keys.
    for (const auto& [key, value] : report.items()) {
      if (key == "kind" || key == "output" || key == "validation") continue;
      std::string label = key.ends_with("_m") ? key.substr(0, key.size() - 2) : key;
      std::replace(label.begin(), label.end(), '_', ' ');
      label += ':';
      label.resize(std::max<std::size_t>(label.size() + 1, 17), ' ');
      const std::string text = value.is_number_float() ? format_fixed(value.get<double>(), 2) + " m"
                               : value.is_string()     ? value.get<std::string>()
                                                       : value.dump();
      std::cout << label << text << '\n';
    }
    std::cout << "validation:      " << counted(validation.errors, "error") << ", "
              << counted(validation.warnings, "warning") << ", " << counted(validation.infos, "info") << '\n';
  }
  if (!options.report_json.empty()) write_report_json(options.report_json, report);

  OutputTarget target;
  target.output = options.output;
  target.force = options.force;
  return save_edited(graph, target, context,
                     "imported " + counted(graph.nodes.size(), "node") + ", " + counted(graph.corridors.size(), "corridor"));
}

}  // namespace

Registration register_import(CLI::App& app, const Context& context) {
  return register_command<ImportOptions>(
      app, context, "import", "Build a route graph from other data (kinds: trajectory)",
      [](CLI::App& sub, ImportOptions& o) {
        sub.add_option("KIND", o.kind, "what INPUT is: trajectory")->required();
        sub.add_option("INPUT", o.input, "input file (trajectory: CARMEN .log/.clf, optionally gzip, or CSV drive)")
            ->required();
        sub.add_option("-o,--output", o.output, "graph file to write (.rgx/.xml, .geojson/.json)")
            ->required()
            ->check(graph_path_validator());
        sub.add_option("--report-json", o.report_json, "also write the import report as JSON to FILE");
        sub.add_flag("--force", o.force, "write the graph even with error-level validation issues");
        auto* group = sub.add_option_group("trajectory", "options of the trajectory kind");
        group->add_option("--corners", o.corner_finder,
                          "corner finder: generalizer (the localizer's route generalizer, default) or simplify "
                          "(Douglas-Peucker, then gentle bends removed)")
            ->check(CLI::IsMember({"generalizer", "simplify"}));
        group->add_option("--merge-radius", o.trajectory.merge_radius_m,
                          "metres: closer points are one node, closer to a corridor lie on it "
                          "(default 1.5 with generalizer corners, 2.5 with simplify)")
            ->check(positive_metres());
        group->add_option("--min-corner-deg", o.trajectory.min_corner_deg,
                          "degrees: smaller bends are corridor geometry, not corners (default 30)")
            ->check(CLI::Range(1.0, 179.0));
        group->add_option("--min-length", o.trajectory.min_length_m,
                          "metres, simplify corners: shorter corridors are dropped or contracted (default 3)")
            ->check(positive_metres());
        group->add_option("--default-width", o.trajectory.default_width_m,
                          "metres: width of corridors without side readings (default 2)")
            ->check(positive_metres());
        group->add_option("--name", o.trajectory.graph_name, "graph name (default: the input's file name)");
        group->add_flag("--skip-bad-lines", o.skip_bad_lines, "skip malformed input lines (counted) instead of failing");
      },
      run_import);
}

}  // namespace routegraph::cli
