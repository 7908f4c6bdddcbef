// routegraph localizability GRAPH [--max-corners K] [--angle-tolerance DEG] [--length-tolerance R]
//                                 [--json FILE] [--svg FILE]
// From the graph alone: how many corners a robot needs before each junction is unique, and
// which part of the building it can never tell apart.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "commands/commands.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/validation/localizability.hpp"

namespace routegraph::cli {
namespace {

struct LocalizabilityOptions {
  std::string graph, json, svg;
  validation::AmbiguityOptions analysis{20.0, 0.15, 5};
  std::size_t top = 10;
};

// Colour classes of the heat map: unique after 1, 2, 3, 4, 5 or more corners, never, not entered.
struct HeatClass {
  const char* id;
  const char* colour;
};
constexpr HeatClass kClasses[] = {{"unique-1", "#1a9850"}, {"unique-2", "#66bd63"}, {"unique-3", "#a6d96a"},
                                  {"unique-4", "#fdae61"}, {"unique-5", "#f46d43"}, {"never", "#d73027"},
                                  {"not-entered", "#999999"}};
constexpr std::size_t kNever = 5, kNotEntered = 6;

std::size_t heat_class(int corners_needed) {
  if (corners_needed < 0) return kNotEntered;
  if (corners_needed == 0) return kNever;
  return static_cast<std::size_t>(std::min(corners_needed, 5) - 1);
}

std::string class_title(std::size_t k, int max_corners, std::size_t count) {
  std::string title = k == kNever       ? "not unique within " + counted(static_cast<std::size_t>(max_corners), "corner")
                      : k == kNotEntered ? "entered only by a U-turn"
                      : k == 4           ? "unique after 5 or more corners"
                                         : "unique after " + counted(k + 1, "corner");
  return title + " (" + counted(count, "corridor direction") + ")";
}

// The directed corridor's polyline moved to the right of its direction of travel, so that the
// two directions of a two-way corridor show side by side.
std::vector<model::Vec2> right_of(const model::DirectedCorridor& corridor, double by) {
  const auto& line = corridor.polyline;
  std::vector<model::Vec2> out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const model::Vec2 a = line[i == 0 ? 0 : i - 1], b = line[i + 1 < line.size() ? i + 1 : i];
    model::Vec2 d = b - a;
    if (d.norm() > 0.0) d.normalize();
    out.push_back(line[i] + by * model::Vec2(d.y(), -d.x()));
  }
  return out;
}

std::string heat_map(const model::Graph& graph, const model::Topology& topology, const validation::Localizability& l,
                     int max_corners) {
  io::SvgOptions svg;
  svg.node_labels = true;
  std::vector<io::SvgOverlay> overlays;
  std::vector<std::size_t> counts(std::size(kClasses), 0);
  for (std::size_t k = 0; k < std::size(kClasses); ++k)
    overlays.push_back({kClasses[k].id, "", {}, kClasses[k].colour, 3.0});
  const model::Vec2 gap(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
  for (model::DirectedIndex c = 0; c < topology.corridors().size(); ++c) {
    const model::DirectedCorridor& corridor = topology.corridor(c);
    const std::size_t k = heat_class(l.corridor_corners_needed[c]);
    const double half = 0.5 * corridor.width.value_or(svg.default_width_m);
    io::SvgOverlay& overlay = overlays[k];
    if (!overlay.points.empty()) overlay.points.push_back(gap);
    for (const model::Vec2& p : right_of(corridor, corridor.reverse == model::kNone ? 0.0 : 0.5 * half))
      overlay.points.push_back(p);
    ++counts[k];
  }
  for (std::size_t k = 0; k < overlays.size(); ++k)
    if (counts[k] > 0) {
      overlays[k].title = class_title(k, max_corners, counts[k]);
      svg.overlays.push_back(std::move(overlays[k]));
    }
  return io::write_svg(graph, svg);
}

Json report_json(const LocalizabilityOptions& options, const model::Topology& topology,
                 const validation::Localizability& l) {
  const validation::AmbiguityResult& a = l.ambiguity;
  Json junctions = Json::array();
  for (model::JunctionIndex j = 0; j < a.corners_needed.size(); ++j) {
    const model::Junction& junction = topology.junction(j);
    junctions.push_back({{"label", topology.junction_label(j)},
                         {"node", topology.node_id(junction.node)},
                         {"in", topology.corridor(junction.in).id},
                         {"out", topology.corridor(junction.out).id},
                         {"corners_needed", a.corners_needed[j] == 0 ? Json(nullptr) : Json(a.corners_needed[j])},
                         {"confusable_with", a.confusable_with[j]}});
  }
  Json corridors = Json::array();
  for (model::DirectedIndex c = 0; c < topology.corridors().size(); ++c) {
    const int k = l.corridor_corners_needed[c];
    corridors.push_back({{"corridor", topology.corridor(c).id},
                         {"length_m", topology.corridor(c).length},
                         {"corners_needed", k > 0 ? Json(k) : Json(nullptr)},
                         {"entered", k >= 0}});
  }
  return Json{{"graph", options.graph},
              {"max_corners", options.analysis.max_corners},
              {"angle_tolerance_deg", options.analysis.angle_tolerance_deg},
              {"length_tolerance_ratio", options.analysis.length_tolerance_ratio},
              {"junctions", a.junctions},
              {"unique_after", a.unique_after},
              {"never_unique", l.never_unique},
              {"never_unique_share", l.never_unique_share},
              {"never_unique_length_share", l.never_unique_length_share},
              {"mean_corners_needed", l.mean_corners_needed},
              {"crowded", a.crowded},
              {"per_junction", junctions},
              {"per_corridor", corridors}};
}

std::string percent(double share) { return format_fixed(100.0 * share, 1) + " %"; }

void print_summary(const LocalizabilityOptions& options, const model::Topology& topology,
                   const validation::Localizability& l) {
  const validation::AmbiguityResult& a = l.ambiguity;
  std::cout << "junctions:                " << a.junctions << " (" << counted(topology.turn_junction_count(), "turn-junction")
            << " not compared: a U-turn is recognised as such)\n";
  for (std::size_t k = 0; k < a.unique_after.size(); ++k) {
    std::string label = "unique after " + counted(k + 1, "corner") + ":";
    label.resize(26, ' ');
    std::cout << label << a.unique_after[k] << " ("
              << percent(a.junctions ? static_cast<double>(a.unique_after[k]) / a.junctions : 0.0) << ")\n";
  }
  std::cout << "never unique:             " << l.never_unique << " (" << percent(l.never_unique_share) << " of the junctions, "
            << percent(l.never_unique_length_share) << " of the corridor length) within "
            << counted(static_cast<std::size_t>(options.analysis.max_corners), "corner") << '\n';
  if (l.mean_corners_needed > 0.0)
    std::cout << "corners needed:           " << format_fixed(l.mean_corners_needed, 2) << " on average (unique ones)\n";
  if (a.crowded > 0) std::cout << "crowded:                  " << a.crowded << " (counted as not unique)\n";
  // The most confusable junctions: where a robot will be confused longest.
  std::vector<model::JunctionIndex> order;
  for (model::JunctionIndex j = 0; j < a.corners_needed.size(); ++j)
    if (a.corners_needed[j] == 0) order.push_back(j);
  std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) { return a.confusable_with[x] > a.confusable_with[y]; });
  if (order.size() > options.top) order.resize(options.top);
  for (model::JunctionIndex j : order)
    std::cout << "  " << topology.junction_label(j) << "  confused with " << counted(a.confusable_with[j], "other junction")
              << '\n';
}

int run_localizability(const LocalizabilityOptions& options, const Context& context) {
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  if (topology.junction_count() == 0)
    throw InputError(options.graph, "the graph has no junctions (no node joins two corridors)");
  const validation::Localizability l = validation::assess_localizability(topology, options.analysis);
  io::OutputSet outputs;  // the report and the picture, together or not at all
  if (!options.json.empty()) outputs.stage(options.json, report_json(options, topology, l).dump(2) + "\n");
  if (!options.svg.empty()) outputs.stage(options.svg, heat_map(graph, topology, l, options.analysis.max_corners));
  outputs.commit();
  if (!context.quiet) print_summary(options, topology, l);
  return kExitOk;
}

}  // namespace

Registration register_localizability(CLI::App& app, const Context& context) {
  return register_command<LocalizabilityOptions>(
      app, context, "localizability",
      "Corners needed before each junction is unique, and what can never be told apart (from the graph alone)",
      [](CLI::App& sub, LocalizabilityOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("--max-corners", o.analysis.max_corners, "corners looked at, at most (default 5)")
            ->check(CLI::Range(1, 12));
        sub.add_option("--angle-tolerance", o.analysis.angle_tolerance_deg,
                       "degrees: turn angles this close match (default 20)")
            ->check(CLI::Range(0.0, 180.0));
        sub.add_option("--length-tolerance", o.analysis.length_tolerance_ratio,
                       "outgoing lengths within this share of the longer one match (default 0.15)")
            ->check(CLI::Range(0.0, 1.0));
        sub.add_option("--top", o.top, "list this many of the most confusable junctions (default 10)");
        sub.add_option("--json", o.json, "write per-junction and per-corridor results as JSON");
        sub.add_option("--svg", o.svg, "write a heat map: corridor directions coloured by the corners needed (SVG)");
      },
      run_localizability);
}

}  // namespace routegraph::cli
