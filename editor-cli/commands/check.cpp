// routegraph check GRAPH DRIVE --truth TRUTH [--pair MODE] [--kidnap-at T] [--json FILE] [--svg FILE] [--map-svg FILE]
//                  [--rows FILE]
// Localizes DRIVE on GRAPH from a uniform belief and scores the run against the ground truth.
#include <cmath>
#include <iostream>
#include <limits>

#include "commands/commands.hpp"
#include "commands/live.hpp"
#include "progress.hpp"
#include "trace_picture.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/evaluation/pairing.hpp"
#include "routegraph/evaluation/report.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/trace.hpp"

namespace routegraph::cli {
namespace {

struct CheckOptions {
  std::string graph, drive, truth, json, svg, map_svg, rows, pair = "auto";
  double kidnap_at = std::numeric_limits<double>::quiet_NaN();
  double confident = localization::LocalizerOptions{}.confident;
  bool skip_bad_lines = false;
  std::string engine = "crosscheck";
};

struct Run {
  localization::Trace trace;
  evaluation::Evaluation all;
  std::optional<evaluation::Evaluation> after_kidnap;
  evaluation::CornerAccuracy corners;
  evaluation::Calibration calibration;
  double start_t = 0.0;
};

evaluation::Evaluation score(const model::Topology& topology, const localization::Trace& trace,
                             const drives::Drive& truth, bool per_sample) {
  if (!per_sample) return evaluation::evaluate(topology, trace, truth);
  const auto poses = evaluation::truth_poses(truth);
  return evaluation::evaluate(topology, trace, poses);
}

Run run(const CheckOptions& options, const model::Topology& topology, const Context& context) {
  drives::ReadOptions read;
  read.skip_bad_lines = options.skip_bad_lines;
  const drives::Drive drive = drives::read_drive(options.drive, read);
  drives::Drive truth;
  bool per_sample = false;
  if (options.pair == "scans") {
    truth = evaluation::pair_by_scans(options.drive, options.truth).truth_drive();
  } else {
    truth = evaluation::read_truth(options.truth);
    per_sample = options.pair == "sample" || (options.pair == "auto" && truth.samples.size() == drive.samples.size());
    if (per_sample && truth.samples.size() != drive.samples.size())
      throw UsageError("--pair sample needs one truth pose per drive sample (" + std::to_string(truth.samples.size()) +
                       " vs " + std::to_string(drive.samples.size()) + ")");
  }
  Progress progress(context.quiet, "localizing", drive.samples.size());
  Run result;
  result.trace = localization::localize_drive(topology, drive, engine_named(options.engine), options.confident, 1,
                                              [&](std::size_t d) { progress.update(d); });
  progress.finish();
  result.start_t = drive.samples.front().t;
  result.all = score(topology, result.trace, truth, per_sample);
  result.corners = evaluation::corner_accuracy(topology, result.all, result.trace.corner_times);
  result.calibration = evaluation::calibration(result.all);
  if (std::isfinite(options.kidnap_at)) {
    localization::Trace after = result.trace;
    std::erase_if(after.rows, [&](const auto& row) { return row.t < result.start_t + options.kidnap_at; });
    if (after.rows.empty()) throw UsageError("--kidnap-at is after the end of the drive");
    result.after_kidnap = score(topology, after, truth, per_sample);
  }
  return result;
}

Json stats_json(const evaluation::ErrorStats& s) {
  const auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return Json{{"median", number(s.median)}, {"p95", number(s.p95)}, {"max", number(s.max)}, {"count", s.count}};
}

Json convergence_json(const evaluation::Evaluation& e) {
  const auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return Json{{"localized", e.converged.has_value()},
              {"timestamps_rounded", e.timestamps_rounded},
              {"time_to_localize_s", number(e.time_to_converge_s)},
              {"distance_to_localize_m", number(e.distance_to_converge_m)},
              {"share_right_after", number(e.share_right_after)}};
}

Json report_json(const CheckOptions& options, const Run& r) {
  Json json = convergence_json(r.all);
  json["graph"] = options.graph;
  json["drive"] = options.drive;
  json["samples"] = r.trace.samples;
  json["scored_rows"] = r.all.rows.size();
  json["driven_m"] = r.all.rows.empty() ? 0.0 : r.all.rows.back().true_distance_m;
  json["share_right"] = r.all.share_right;
  json["share_confident_wrong"] = r.all.share_confident_wrong;
  json["error_along_m"] = stats_json(r.all.along);
  json["error_across_m"] = stats_json(r.all.across);
  json["corners"] = Json{{"detected", r.corners.corners}, {"turns", r.corners.turns}, {"matched", r.corners.matched},
                         {"precision", r.corners.precision}, {"recall", r.corners.recall}};
  Json bins = Json::array();
  for (const auto& bin : r.calibration.bins)
    bins.push_back(Json{{"lower", bin.lower},
                        {"upper", bin.upper},
                        {"samples", bin.samples},
                        {"right", bin.right},
                        {"share_right", std::isfinite(bin.share_right) ? Json(bin.share_right) : Json(nullptr)}});
  json["calibration"] = Json{{"bins", bins},
                             {"min_samples", r.calibration.min_samples},
                             {"calibrated", r.calibration.calibrated},
                             {"failing_bins", r.calibration.failing_bins}};
  if (r.after_kidnap) {
    Json kidnap = convergence_json(*r.after_kidnap);
    kidnap["at_s"] = options.kidnap_at;
    json["kidnap"] = kidnap;
  }
  return json;
}

std::string percent(double share) { return std::isfinite(share) ? format_fixed(100.0 * share, 1) + " %" : "-"; }
std::string metres(double m) { return std::isfinite(m) ? format_fixed(m, 2) + " m" : "-"; }

void print_summary(const Run& r) {
  const auto& e = r.all;
  std::cout << "samples:              " << r.trace.samples << " (" << e.rows.size() << " scored, "
            << format_fixed(e.rows.empty() ? 0.0 : e.rows.back().true_distance_m, 1) << " m driven)\n";
  if (e.converged)
    std::cout << "localized:            after "
              << (e.timestamps_rounded ? std::string("(no time: rounded timestamps)")
                                       : format_fixed(e.time_to_converge_s, 1) + " s")
              << " and " << format_fixed(e.distance_to_converge_m, 1) << " m, then right "
              << percent(e.share_right_after) << '\n';
  else
    std::cout << "localized:            never\n";
  std::cout << "right overall:        " << percent(e.share_right) << "; confident but wrong " << percent(e.share_confident_wrong)
            << '\n'
            << "error along corridor: median " << metres(e.along.median) << ", p95 " << metres(e.along.p95) << ", max "
            << metres(e.along.max) << '\n'
            << "error across:         median " << metres(e.across.median) << ", p95 " << metres(e.across.p95) << ", max "
            << metres(e.across.max) << '\n'
            << "corners:              " << r.corners.corners << " detected, " << r.corners.turns << " turns driven, "
            << r.corners.matched << " matched (precision " << percent(r.corners.precision) << ", recall "
            << percent(r.corners.recall) << ")\n";
  std::cout << "calibration:          " << (r.calibration.calibrated ? "calibrated" : "NOT calibrated")
            << " (share right per confidence bin; judged with >= " << r.calibration.min_samples << " samples)\n";
  for (const auto& bin : r.calibration.bins) {
    if (bin.samples == 0) continue;
    std::cout << "  confidence " << format_fixed(bin.lower, 1) << "-" << format_fixed(bin.upper, 1) << ": "
              << bin.samples << " samples, " << percent(bin.share_right) << " right"
              << (!bin.judged ? " (too few to judge)" : bin.failing ? "  <- below the bin" : "")
              << '\n';
  }
  if (r.after_kidnap) {
    const auto& k = *r.after_kidnap;
    if (k.converged)
      std::cout << "after the kidnap:     relocalized after " << format_fixed(k.time_to_converge_s, 1) << " s and "
                << format_fixed(k.distance_to_converge_m, 1) << " m, then right " << percent(k.share_right_after) << '\n';
    else
      std::cout << "after the kidnap:     never relocalized\n";
  }
}

std::string map_svg(const model::Graph& graph, const Run& r) {
  io::SvgOptions svg;
  io::SvgOverlay truth{"truth", "ground truth", {}, "#1f77b4", 1.5};
  io::SvgOverlay estimate = estimate_overlay();
  for (const auto& row : r.all.rows) {
    truth.points.push_back({row.truth.x, row.truth.y});
    add_estimate(estimate, r.trace.rows[row.row]);
  }
  svg.overlays = {std::move(truth), std::move(estimate)};
  return io::write_svg(graph, svg);
}

int run_check(const CheckOptions& options, const Context& context) {
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  const Run r = run(options, topology, context);
  io::OutputSet outputs;  // the report and the pictures, together or not at all
  if (!options.json.empty()) outputs.stage(options.json, report_json(options, r).dump(2) + "\n");
  if (!options.svg.empty())
    outputs.stage(options.svg, evaluation::deviation_svg(r.all, "Localization error over time: " + options.drive,
                                                         r.start_t + options.kidnap_at));
  if (!options.map_svg.empty()) outputs.stage(options.map_svg, map_svg(graph, r));
  if (!options.rows.empty()) outputs.stage(options.rows, evaluation::rows_csv(topology, r.trace, r.all));
  outputs.commit();
  if (!context.quiet) print_summary(r);
  return r.all.converged ? kExitOk : kExitFailure;
}

}  // namespace

Registration register_check(CLI::App& app, const Context& context) {
  return register_command<CheckOptions>(
      app, context, "check", "Localize a drive and score it against the ground truth (exit 1 if never localized)",
      [](CLI::App& sub, CheckOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("DRIVE", o.drive, "CARMEN log or CSV drive to localize")->required();
        sub.add_option("--truth", o.truth, "truth: CSV t,x,y,theta or a corrected CARMEN log")->required();
        sub.add_option("--pair", o.pair, "how truth and drive pair: auto (per sample if the counts agree, else by "
                                         "time), time, sample, scans (TRUTH is the corrected log of a raw DRIVE)")
            ->check(CLI::IsMember({"auto", "time", "sample", "scans"}));
        sub.add_option("--kidnap-at", o.kidnap_at, "seconds after the drive's start: also report the recovery after it");
        sub.add_option("--json", o.json, "write the results as JSON");
        sub.add_option("--svg", o.svg, "write the error-over-time plot (SVG)");
        sub.add_option("--map-svg", o.map_svg, "write truth and estimate over the graph (SVG)");
        sub.add_option("--rows", o.rows, "write every scored sample: truth, estimate, confidence, right (CSV)");
        sub.add_option("--confident", o.confident, "confidence at which the robot counts as localized")
            ->check(CLI::Range(0.0, 1.0));
        sub.add_flag("--skip-bad-lines", o.skip_bad_lines, "skip malformed drive lines instead of failing");
        add_engine_option(sub, o.engine);
      },
      run_check);
}

}  // namespace routegraph::cli
