// routegraph check-integration GRAPH TRACE --truth TRUTH [--raw DRIVE] [--json FILE]
// Scores a graph grown by `routegraph integrate` against the ground truth of its drive.
#include <cmath>
#include <iostream>

#include "commands/commands.hpp"
#include "routegraph/evaluation/evaluate.hpp"
#include "routegraph/evaluation/pairing.hpp"
#include "routegraph/evaluation/report.hpp"
#include "routegraph/integration/score.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::cli {
namespace {

struct CheckIntegrationOptions {
  std::string graph, trace, truth, raw, json, places;
};

/// One true position per trace row: per sample if the counts agree, else by time.
std::vector<model::Vec2> truth_per_row(const std::vector<integration::TraceRow>& rows, const drives::Drive& truth) {
  std::vector<model::Vec2> out;
  out.reserve(rows.size());
  if (truth.samples.size() == rows.size()) {
    for (const auto& s : truth.samples) out.emplace_back(s.x, s.y);
    return out;
  }
  if (truth.samples.size() < 2 || truth.samples.back().t <= truth.samples.front().t)
    throw InputError("truth", "truth has " + std::to_string(truth.samples.size()) +
                                  " poses for " + std::to_string(rows.size()) +
                                  " trace rows and no time span to pair them by (use --raw for a raw log)");
  std::size_t inside = 0;
  for (const auto& row : rows) {
    if (row.t < truth.samples.front().t || row.t > truth.samples.back().t) {
      out.emplace_back(NAN, NAN);
      continue;
    }
    const auto pose = evaluation::truth_at(truth, row.t);
    out.emplace_back(pose.x, pose.y);
    ++inside;
  }
  if (inside == 0) throw InputError("truth", "no trace row lies within the truth's time span");
  return out;
}

int run_check_integration(const CheckIntegrationOptions& options, const Context& context) {
  const model::Graph graph = load_graph(options.graph);
  const auto rows = integration::read_trace(options.trace);
  const drives::Drive truth = options.raw.empty() ? evaluation::read_truth(options.truth)
                                                  : evaluation::pair_by_scans(options.raw, options.truth).truth_drive();
  const auto s = integration::score(graph, rows, truth_per_row(rows, truth));
  const double wrong_share = s.places ? static_cast<double>(s.wrong_closures) / static_cast<double>(s.places) : 0.0;
  const double closed_share =
      s.real_returns ? static_cast<double>(s.closed_returns) / static_cast<double>(s.real_returns) : NAN;
  io::OutputSet outputs;  // the report and the places, together or not at all
  if (!options.json.empty()) {
    Json json;
    json["places"] = s.places;
    json["corridors"] = s.corridors;
    json["components"] = s.components;
    json["cycle_rank"] = s.cycle_rank;
    json["visited_places"] = s.visited_places;
    json["wrong_closures"] = s.wrong_closures;
    json["wrong_closure_share"] = wrong_share;
    json["missed_closures"] = s.missed_closures;
    json["real_returns"] = s.real_returns;
    json["closed_returns"] = s.closed_returns;
    json["closed_share"] = closed_share;
    json["traversals"] = s.traversals;
    json["length_error_median_m"] = s.length_error_median_m;
    json["length_error_p95_m"] = s.length_error_p95_m;
    json["length_error_median_ratio"] = s.length_error_median_ratio;
    outputs.stage(options.json, json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  }
  if (!options.places.empty()) {
    std::string csv = "id,x,y,visits,true_x,true_y,spread\n";
    for (const auto& p : s.per_place)
      csv += p.id + ',' + format_fixed(p.position.x(), 3) + ',' + format_fixed(p.position.y(), 3) + ',' +
             std::to_string(p.visits) + ',' + (p.visits ? format_fixed(p.truth.x(), 3) : "") + ',' +
             (p.visits ? format_fixed(p.truth.y(), 3) : "") + ',' + format_fixed(p.spread_m, 3) + '\n';
    outputs.stage(options.places, csv);
  }
  outputs.commit();
  if (!context.quiet) {
    std::cout << "places:          " << s.places << " (" << s.visited_places << " visited in the trace)\n"
              << "corridors:       " << s.corridors << " in " << counted(s.components, "component")
              << ", cycle rank " << s.cycle_rank << '\n'
              << "wrong closures:  " << s.wrong_closures << " (" << format_fixed(100.0 * wrong_share, 1)
              << " % of places)\n"
              << "missed closures: " << s.missed_closures << '\n'
              << "returns closed:  " << s.closed_returns << " of " << s.real_returns << '\n'
              << "length error:    median " << format_fixed(s.length_error_median_m, 2) << " m ("
              << format_fixed(100.0 * s.length_error_median_ratio, 1) << " %), p95 "
              << format_fixed(s.length_error_p95_m, 2) << " m over " << s.traversals << " traversals\n";
    if (!options.json.empty()) std::cout << "wrote " << options.json << '\n';
  }
  return kExitOk;
}

}  // namespace

Registration register_check_integration(CLI::App& app, const Context& context) {
  return register_command<CheckIntegrationOptions>(
      app, context, "check-integration", "Score a graph grown by 'integrate' against the ground truth",
      [](CLI::App& sub, CheckIntegrationOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("TRACE", o.trace, "trace CSV written by 'integrate --trace'")->required();
        sub.add_option("--truth", o.truth, "truth: CSV t,x,y,theta or a corrected CARMEN log")->required();
        sub.add_option("--raw", o.raw, "the raw log the drive was: pair the truth with it by scans");
        sub.add_option("--json", o.json, "write the results as JSON");
        sub.add_option("--places", o.places, "write per place: id,x,y,visits,true_x,true_y,spread (CSV)");
      },
      run_check_integration);
}

}  // namespace routegraph::cli
