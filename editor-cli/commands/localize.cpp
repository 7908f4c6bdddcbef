// routegraph localize GRAPH DRIVE -o TRACE.csv [--every N] [--svg FILE] [--skip-bad-lines]
// Global localization (uniform initial belief) of a recorded drive on a route graph.
#include <cmath>
#include <iostream>
#include <limits>

#include "commands/commands.hpp"
#include "progress.hpp"
#include "trace_picture.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/trace.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::cli {
namespace {

struct LocalizeOptions {
  std::string graph, drive, output, svg;
  std::size_t every = 1;
  bool skip_bad_lines = false;
  double confident = localization::LocalizerOptions{}.confident;
};

std::string svg_of_trace(const model::Graph& graph, const localization::Trace& trace) {
  io::SvgOptions svg;
  io::SvgOverlay estimate = estimate_overlay();
  for (const auto& row : trace.rows) add_estimate(estimate, row);
  svg.overlays.push_back(std::move(estimate));
  return io::write_svg(graph, svg);
}

int run_localize(const LocalizeOptions& options, const Context& context) {
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  drives::ReadOptions read;
  read.skip_bad_lines = options.skip_bad_lines;
  const drives::Drive drive = drives::read_drive(options.drive, read);
  if (drive.skipped_lines > 0) {
    for (const auto& warning : drive.warnings) std::cout << "warning: " << warning << '\n';
    std::cout << "warning: skipped " << drive.skipped_lines << " malformed line(s) of " << options.drive << '\n';
  }
  localization::LocalizerOptions localizer;
  localizer.confident = options.confident;
  Progress progress(context.quiet, "localizing", drive.samples.size());
  const auto trace = localization::localize_drive(topology, drive, localizer, options.every,
                                                  [&](std::size_t done) { progress.update(done); });
  progress.finish();
  io::write_file_atomic(options.output, localization::trace_csv(topology, trace));
  if (!options.svg.empty()) io::write_file_atomic(options.svg, svg_of_trace(graph, trace));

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

Registration register_localize(CLI::App& app, const Context& context) {
  return register_command<LocalizeOptions>(
      app, context, "localize", "Localize a recorded drive on a graph from a uniform belief; write a trace",
      [](CLI::App& sub, LocalizeOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("DRIVE", o.drive, "CARMEN log (.log, .clf, optionally gzip) or CSV drive")->required();
        sub.add_option("-o,--output", o.output, "trace CSV to write")->required();
        sub.add_option("--every", o.every, "write every N-th sample (default 1)")->check(CLI::PositiveNumber);
        sub.add_option("--svg", o.svg, "also draw the localized estimate over the graph (SVG)");
        sub.add_flag("--skip-bad-lines", o.skip_bad_lines, "skip malformed drive lines (counted) instead of failing");
        sub.add_option("--confident", o.confident, "confidence at which the robot counts as localized (0..1)")
            ->check(CLI::Range(0.0, 1.0));
      },
      run_localize);
}

}  // namespace routegraph::cli
