// routegraph localize GRAPH DRIVE -o TRACE.csv [--every N] [--svg FILE] [--skip-bad-lines]
// routegraph localize GRAPH DRIVE|- --stream
// Global localization (uniform initial belief) of a recorded drive on a route graph; with
// --stream, of drive lines as they arrive, one JSON line per estimate change.
#include <cmath>
#include <iostream>
#include <limits>

#include "commands/commands.hpp"
#include "commands/live.hpp"
#include "progress.hpp"
#include "trace_picture.hpp"
#include "routegraph/drives/incremental.hpp"
#include "routegraph/drives/line_source.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/trace.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::cli {
namespace {

struct LocalizeOptions {
  std::string graph, drive, output, svg;
  std::size_t every = 1;
  bool skip_bad_lines = false, stream = false;
  double confident = localization::LocalizerOptions{}.confident;
  std::string engine = "crosscheck";
};

std::string svg_of_trace(const model::Graph& graph, const localization::Trace& trace) {
  io::SvgOptions svg;
  io::SvgOverlay estimate = estimate_overlay();
  for (const auto& row : trace.rows) add_estimate(estimate, row);
  svg.overlays.push_back(std::move(estimate));
  return io::write_svg(graph, svg);
}

// To `per` parts of a unit (1000: millimetres for metres), so that JSON lines print short numbers.
double rounded(double value, double per) { return std::round(value * per) / per; }

int run_stream(const LocalizeOptions& options, const model::Topology& topology) {
  localization::EngineLocalizer localizer(engine_named(options.engine), topology, options.confident);
  drives::ReadOptions read;
  read.skip_bad_lines = options.skip_bad_lines;
  std::string last;
  stream_drive(options.drive, read, [&](const drives::Sample& sample) {
    localizer.add(sample);
    const auto estimate = localizer.estimate();
    if (!estimate) return;
    Json json = estimate_json(topology, *estimate, localizer.alternatives(3), options.confident);
    std::string content = json.dump();
    if (content == last) return;  // no change
    last = std::move(content);
    Json line{{"t", sample.t}};
    for (auto& [key, value] : json.items()) line[key] = value;
    print_json_line(line);
  });
  return kExitOk;
}

int run_localize(const LocalizeOptions& options, const Context& context) {
  if (options.stream && (!options.output.empty() || !options.svg.empty() || options.every != 1))
    throw UsageError("--stream writes JSON lines to standard output: -o, --svg and --every do not apply");
  if (!options.stream && options.output.empty()) throw UsageError("-o,--output is required (or use --stream)");
  if (!options.stream && options.drive == "-") throw UsageError("DRIVE '-' (standard input) needs --stream");
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  if (options.stream) return run_stream(options, topology);
  drives::ReadOptions read;
  read.skip_bad_lines = options.skip_bad_lines;
  const drives::Drive drive = drives::read_drive(options.drive, read);
  if (drive.skipped_lines > 0) {
    for (const auto& warning : drive.warnings) std::cout << "warning: " << warning << '\n';
    std::cout << "warning: skipped " << drive.skipped_lines << " malformed line(s) of " << options.drive << '\n';
  }
  Progress progress(context.quiet, "localizing", drive.samples.size());
  const auto trace = localization::localize_drive(topology, drive, engine_named(options.engine), options.confident,
                                                  options.every, [&](std::size_t done) { progress.update(done); });
  progress.finish();
  io::OutputSet outputs;  // the trace and its picture, together or not at all
  outputs.stage(options.output, localization::trace_csv(topology, trace));
  if (!options.svg.empty()) outputs.stage(options.svg, svg_of_trace(graph, trace));
  outputs.commit();

  if (!context.quiet) {
    std::cout << "samples:        " << trace.samples << " (" << format_fixed(trace.seconds, 1) << " s, "
              << format_fixed(trace.driven_m, 1) << " m by odometry)\n"
              << "corners:        " << trace.corners << '\n';
    if (trace.first_localized) {
      const auto& row = trace.rows[*trace.first_localized];
      std::cout << "localized:      after " << format_fixed(row.t - drive.samples.front().t, 1) << " s and "
                << format_fixed(row.odometer_m, 1) << " m (confidence " << format_fixed(row.estimate->confidence, 2)
                << ")\n";
    } else {
      std::cout << "localized:      never (no estimate reached confidence " << format_fixed(options.confident, 2)
                << ")\n";
    }
    std::cout << "wrote " << options.output << (options.svg.empty() ? "" : " and " + options.svg) << '\n';
  }
  return kExitOk;
}

}  // namespace

void stream_drive(const std::string& drive, const drives::ReadOptions& options,
                  const std::function<void(const drives::Sample&)>& on_sample) {
  const bool from_stdin = drive == "-";
  drives::IncrementalReader reader(from_stdin ? "<stdin>" : drive, options);
  std::optional<drives::LineSource> file;
  if (!from_stdin) file.emplace(drive);
  std::vector<drives::Sample> samples;
  std::size_t total = 0;
  const auto deliver = [&] {
    for (const drives::Sample& sample : samples) on_sample(sample);
    total += samples.size();
    samples.clear();
  };
  std::string line;
  while (from_stdin ? static_cast<bool>(std::getline(std::cin, line)) : file->next(line)) {
    if (from_stdin && !line.empty() && line.back() == '\r') line.pop_back();
    reader.add_line(line, samples);
    deliver();
  }
  reader.finish(samples);
  deliver();
  if (total == 0) throw InputError(from_stdin ? "<stdin>" : drive, "holds no samples");
}

void add_engine_option(CLI::App& sub, std::string& engine) {
  sub.add_option("--engine", engine,
                 "crosscheck: both engines, localized only where they agree; routeloc: the paper's corner "
                 "matching; shape: the path-shape particle filter (docs/localization.md); default " + engine)
      ->check(CLI::IsMember({"routeloc", "shape", "crosscheck"}));
}

localization::Engine engine_named(const std::string& name) {
  const auto engine = localization::parse_engine(name);
  if (!engine) throw ContractError("unknown engine '" + name + "'");
  return *engine;
}

Json estimate_json(const model::Topology& topology, const localization::Estimate& estimate,
                   const std::vector<localization::Estimate>& alternatives, double confident) {
  const model::DirectedCorridor& c = topology.corridor(estimate.corridor);
  const bool near_start = estimate.offset <= c.length - estimate.offset;
  const double node_distance = near_start ? estimate.offset : std::max(0.0, c.length - estimate.offset);
  Json json{{"corridor", c.id},
            {"from", topology.node_id(c.from)},
            {"to", topology.node_id(c.to)},
            {"offset_m", rounded(estimate.offset, 1000)},
            {"x", rounded(estimate.position.x(), 1000)},
            {"y", rounded(estimate.position.y(), 1000)},
            {"confidence", rounded(estimate.confidence, 10000)},
            {"localized", estimate.confidence >= confident},
            {"node", topology.node_id(near_start ? c.from : c.to)},
            {"node_distance_m", rounded(node_distance, 1000)},
            {"at_node", node_distance <= 2.0}};
  Json others = Json::array();
  for (const localization::Estimate& e : alternatives)
    others.push_back(Json{{"corridor", topology.corridor(e.corridor).id},
                          {"offset_m", rounded(e.offset, 1000)},
                          {"x", rounded(e.position.x(), 1000)},
                          {"y", rounded(e.position.y(), 1000)},
                          {"confidence", rounded(e.confidence, 10000)}});
  json["alternatives"] = std::move(others);
  return json;
}

void print_json_line(const Json& json) {
  std::cout << json.dump() << '\n';
  std::cout.flush();
}

Registration register_localize(CLI::App& app, const Context& context) {
  return register_command<LocalizeOptions>(
      app, context, "localize", "Localize a recorded drive on a graph from a uniform belief; write a trace",
      [](CLI::App& sub, LocalizeOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("DRIVE", o.drive, "CARMEN log (.log, .clf, optionally gzip) or CSV drive; - = stdin (--stream)")
            ->required();
        sub.add_option("-o,--output", o.output, "trace CSV to write (required without --stream)");
        sub.add_flag("--stream", o.stream, "read drive lines as they arrive; one JSON line per estimate change");
        sub.add_option("--every", o.every, "write every N-th sample (default 1)")->check(CLI::PositiveNumber);
        sub.add_option("--svg", o.svg, "also draw the localized estimate over the graph (SVG)");
        sub.add_flag("--skip-bad-lines", o.skip_bad_lines, "skip malformed drive lines (counted) instead of failing");
        sub.add_option("--confident", o.confident, "confidence at which the robot counts as localized (0..1)")
            ->check(CLI::Range(0.0, 1.0));
        add_engine_option(sub, o.engine);
      },
      run_localize);
}

}  // namespace routegraph::cli
