// routegraph integrate DRIVE -o GRAPH [--graph SEED] [--trace TRACE.csv] [--svg FILE]
// Place integration (experimental): grows a route graph from a drive, closing loops.
#include <charconv>
#include <iostream>
#include <sstream>

#include "commands/commands.hpp"
#include "progress.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/integration/integrator.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli {
namespace {

struct IntegrateOptions {
  std::string drive, output, seed, trace, svg;
  bool skip_bad_lines = false;
};

std::string shortest(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string trace_csv(const std::vector<integration::TraceRow>& rows) {
  std::ostringstream out;
  out << "t,node,corridor_from,corridor_to,offset\n";
  for (const auto& row : rows)
    out << shortest(row.t) << ',' << row.node << ',' << row.from << ',' << row.to << ',' << shortest(row.offset)
        << '\n';
  return out.str();
}

std::string svg_of(const model::Graph& graph, const drives::Drive& drive) {
  io::SvgOptions svg;
  io::SvgOverlay odometry{"odometry", "odometry (drive frame)", {}, "#1f77b4", 1.0};
  for (const auto& s : drive.samples) odometry.points.emplace_back(s.x, s.y);
  svg.overlays.push_back(std::move(odometry));
  return io::write_svg(graph, svg);
}

int run_integrate(const IntegrateOptions& options, const Context& context) {
  std::optional<model::Graph> seed;
  if (!options.seed.empty()) {
    seed = load_graph(options.seed);
    if (seed->origin)
      throw InputError(options.seed,
                       "seed graph is geo-referenced, but integration needs one in the drive's odometry frame");
  }
  drives::ReadOptions read;
  read.skip_bad_lines = options.skip_bad_lines;
  const drives::Drive drive = drives::read_drive(options.drive, read);
  if (drive.samples.size() < 2 || drive.driven_distance() <= 0.0)
    throw InputError(options.drive, "drive has no odometry (no motion in " + std::to_string(drive.samples.size()) +
                                        " sample(s))");
  integration::Integrator integrator({}, seed ? &*seed : nullptr);
  Progress progress(context.quiet, "integrating", drive.samples.size());
  for (std::size_t i = 0; i < drive.samples.size(); ++i) {
    integrator.add(drive.samples[i]);
    if (i % 256 == 0) progress.update(i);
  }
  integrator.finish();
  progress.finish();

  const model::Graph graph = integrator.graph();
  const validation::Report report = validation::validate(graph);
  if (report.has_errors())
    throw Error("not writing " + options.output + ": the grown graph has " +
                counted(report.errors, "error-level issue"));
  io::OutputSet outputs;  // the graph, its trace and picture, together or not at all
  outputs.stage(options.output, io::serialise_graph(graph, io::format_from_path(options.output)));
  if (!options.trace.empty()) outputs.stage(options.trace, trace_csv(integrator.trace()));
  if (!options.svg.empty()) outputs.stage(options.svg, svg_of(graph, drive));
  outputs.commit();

  if (!context.quiet) {
    const auto hypotheses = integrator.hypotheses();
    std::cout << "corners:     " << integrator.corners() << " (" << format_fixed(drive.driven_distance(), 1)
              << " m by odometry)\n"
              << "places:      " << graph.nodes.size() << (seed ? " (seed " + std::to_string(seed->nodes.size()) + ")" : "")
              << '\n'
              << "corridors:   " << graph.corridors.size() << '\n'
              << "closures:    " << integrator.closures_made() << " made, " << integrator.closures_undone()
              << " undone\n"
              << "hypotheses:  " << hypotheses.size() << " (best " << format_fixed(hypotheses.front().probability, 2)
              << ")\n"
              << "wrote " << options.output << (options.trace.empty() ? "" : ", " + options.trace)
              << (options.svg.empty() ? "" : ", " + options.svg) << '\n';
  }
  return kExitOk;
}

}  // namespace

Registration register_integrate(CLI::App& app, const Context& context) {
  return register_command<IntegrateOptions>(
      app, context, "integrate", "Grow a route graph from a drive, closing loops (experimental)",
      [](CLI::App& sub, IntegrateOptions& o) {
        sub.add_option("DRIVE", o.drive, "CARMEN log (.log, .clf, optionally gzip) or CSV drive")->required();
        sub.add_option("-o,--output", o.output, "grown graph to write (format by extension)")
            ->required()
            ->check(graph_path_validator());
        sub.add_option("--graph", o.seed, "seed graph, partly known, in the drive's odometry frame")
            ->check(graph_path_validator());
        sub.add_option("--trace", o.trace, "trace CSV: t,node,corridor_from,corridor_to,offset per sample");
        sub.add_option("--svg", o.svg, "picture of the grown graph with the odometry (SVG)");
        sub.add_flag("--skip-bad-lines", o.skip_bad_lines, "skip malformed drive lines (counted) instead of failing");
      },
      run_integrate);
}

}  // namespace routegraph::cli
