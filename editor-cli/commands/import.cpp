// routegraph import KIND INPUT -o OUT [kind options] [--report-json FILE] [--force]
// Builds a route graph from another kind of data: the kind (import_<family>.cpp) makes the
// graph, this file validates, reports and writes it.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands/import.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli {
namespace {

using import::CommonOptions;
using import::Imported;
using import::Kind;

struct ImportOptions {
  std::string kind, input, output, report_json;
  bool force = false;
  CommonOptions common;
};

// Every kind, in --help order. Each kind's options are declared once on the subcommand.
const std::vector<Kind>& kinds() {
  static const std::vector<Kind> all = [] {
    std::vector<Kind> list;
    for (auto family : {import::trajectory_kinds, import::line_kinds, import::occupancy_kinds})
      for (Kind& kind : family()) list.push_back(std::move(kind));
    return list;
  }();
  return all;
}

std::string kind_names() {
  std::string names;
  for (const Kind& kind : kinds()) names += std::string(names.empty() ? "" : ", ") + kind.name;
  return names;
}

void write_report_json(const std::string& path, const Json& json) {
  io::write_file_atomic(path, json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
}

int run_import(const ImportOptions& options, const Context& context) {
  const auto kind = std::find_if(kinds().begin(), kinds().end(), [&](const Kind& k) { return options.kind == k.name; });
  if (kind == kinds().end())
    throw UsageError("unknown import kind '" + options.kind + "' (known: " + kind_names() + ")");
  io::format_from_path(options.output);  // a wrong extension fails before the work

  Imported imported = kind->run(options.input, options.common, context);
  // --name wins; a kind that names nothing gets the input's stem.
  if (!options.common.graph_name.empty()) imported.graph.name = options.common.graph_name;
  else if (imported.graph.name.empty()) {
    std::filesystem::path stem = std::filesystem::path(options.input).stem();
    if (std::filesystem::path(options.input).extension() == ".gz") stem = stem.stem();  // campus.osm.gz -> campus
    imported.graph.name = stem.string();
  }
  const model::Graph& graph = imported.graph;
  const model::Topology topology(graph);
  const validation::Report validation = validation::validate(graph);
  const double total = model::total_length(graph);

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
      if (value.is_array()) continue;  // per-element lists are for --report-json
      std::string text;
      if (value.is_object()) {  // counts by reason: "reason count, reason count"
        for (const auto& [name, item] : value.items()) {
          if (item.is_string() && item.get<std::string>().empty()) continue;
          const std::string shown = item.is_number_float() ? format_fixed(item.get<double>(), 3)
                                    : item.is_string()     ? item.get<std::string>()
                                                           : item.dump();
          text += (text.empty() ? "" : ", ") + name + " " + shown;
        }
        if (text.empty()) text = "none";
      } else {
        text = value.is_number_float() ? format_fixed(value.get<double>(), 2) + (key.ends_with("_m") ? " m" : "")
               : value.is_string()     ? value.get<std::string>()
                                       : value.dump();
      }
      std::cout << label << text << '\n';
    }
    std::cout << "validation:      " << counted(validation.errors, "error") << ", "
              << counted(validation.warnings, "warning") << ", " << counted(validation.infos, "info") << '\n';
  }
  if (!options.report_json.empty()) write_report_json(options.report_json, report);
  if (!options.common.svg.empty()) {
    io::SvgOptions svg;
    svg.overlays = imported.overlays;
    io::write_file_atomic(options.common.svg, io::write_svg(graph, svg));
  }

  OutputTarget target;
  target.output = options.output;
  target.force = options.force;
  return save_edited(graph, target, context,
                     "imported " + counted(graph.nodes.size(), "node") + ", " + counted(graph.corridors.size(), "corridor"));
}

}  // namespace

Registration register_import(CLI::App& app, const Context& context) {
  return register_command<ImportOptions>(
      app, context, "import", "Build a route graph from other data (kinds: " + kind_names() + ")",
      [](CLI::App& sub, ImportOptions& o) {
        std::string what;
        for (const Kind& kind : kinds()) what += (what.empty() ? "" : "; ") + kind.name + ": " + kind.what;
        sub.add_option("KIND", o.kind, "what INPUT is: " + kind_names())->required();
        sub.add_option("INPUT", o.input, "input file (" + what + ")")->required();
        sub.add_option("-o,--output", o.output, "graph file to write (.rgx/.xml, .geojson/.json)")
            ->required()
            ->check(graph_path_validator());
        sub.add_option("--report-json", o.report_json, "also write the import report as JSON to FILE");
        sub.add_flag("--force", o.force, "write the graph even with error-level validation issues");
        sub.add_option("--default-width", o.common.default_width_m,
                       "metres: width of corridors the input gives none (trajectory: default 2)")
            ->check(positive_metres());
        sub.add_option("--name", o.common.graph_name, "graph name (default: the input's file name)");
        sub.add_option("--origin", o.common.origin,
                       "osm, geojson: LAT,LON of the local frame's origin (default: the data's centre); occupancy: "
                       "LAT,LON[,YAW_DEG] of the map frame's (0, 0), YAW_DEG the heading of its x axis from east");
        sub.add_option("--svg", o.common.svg, "also draw the imported graph (occupancy: over the map's free space)");
        sub.add_flag("--skip-bad-lines", o.common.skip_bad_lines,
                     "skip malformed input lines (counted) instead of failing");
        for (const Kind& kind : kinds())
          if (kind.add_options) kind.add_options(sub);
      },
      run_import);
}

}  // namespace routegraph::cli
