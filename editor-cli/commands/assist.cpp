// routegraph assist GRAPH DRIVE|- --to NODE [--json] [--stream] [--avoid ID,...] [--min-width M]
//                   [--turn-penalty M] [--announce M] [--confident C] [--engine E]
// The route assistant replayed over a drive (or fed live with --stream): instructions at
// decision points once the localizer is confident, wrong turns noticed, routes planned again.
#include <cmath>
#include <iostream>

#include "commands/commands.hpp"
#include "commands/live.hpp"
#include "commands/route.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/routing/assistant.hpp"

namespace routegraph::cli {
namespace {

struct AssistCommandOptions {
  std::string graph, drive, to;
  RouteArguments route;
  double announce = routing::AssistOptions{}.announce_m;
  double confident = localization::LocalizerOptions{}.confident;
  bool json = false, stream = false, skip_bad_lines = false;
  // As localize and check: where the engines agree the estimate is the corner engine's place
  // (its junction), so the assistant announces the one wrong turn of the simulated campus
  // detour (tests/cli/assist/okay-campus-detour*); unconfirmed places stay below `confident`.
  std::string engine = "crosscheck";
};

const char* kind_name(routing::EventKind kind) {
  switch (kind) {
    case routing::EventKind::planned: return "planned";
    case routing::EventKind::instruction: return "instruction";
    case routing::EventKind::wrong_turn: return "wrong_turn";
    case routing::EventKind::replanned: return "replanned";
    case routing::EventKind::arrived: return "arrived";
    case routing::EventKind::unreachable: return "unreachable";
  }
  return "?";
}

Json event_json(const routing::Planner& planner, const routing::AssistEvent& event) {
  const model::Topology& topology = planner.topology();
  Json json{{"kind", kind_name(event.kind)}, {"t", event.t}, {"odometer_m", event.odometer_m}, {"text", event.text}};
  if (event.node != model::kNone) json["node"] = topology.node_id(event.node);
  if (event.kind == routing::EventKind::wrong_turn) {
    json["corridor"] = topology.corridor(event.corridor).id;
    json["past_m"] = event.past_m;
  }
  if (event.route) json["route"] = route_json(planner, *event.route, routing::instructions(planner, *event.route));
  return json;
}

Json summary_json(const routing::AssistSummary& summary) {
  return Json{{"instructions_given", summary.instructions_given},
              {"wrong_turns", summary.wrong_turns},
              {"noticed_after_m", summary.noticed_after_m},
              {"plans", summary.plans},
              {"arrived", summary.arrived}};
}

std::string summary_text(const routing::AssistSummary& summary) {
  std::string text = "summary: " + counted(summary.instructions_given, "instruction") + " given, " +
                     counted(summary.wrong_turns, "wrong turn") + " noticed";
  if (!summary.noticed_after_m.empty()) {
    text += " (after";
    for (std::size_t i = 0; i < summary.noticed_after_m.size(); ++i)
      text += (i ? ", " : " ") + format_fixed(summary.noticed_after_m[i], 1) + " m";
    text += " on the wrong corridor)";
  }
  return text + ", " + counted(summary.plans, "route") + " planned, " + (summary.arrived ? "arrived" : "not arrived");
}

int run_assist(const AssistCommandOptions& options, const Context&) {
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  const routing::Planner planner(graph, topology, options.route.options());
  const routing::Place goal = parse_place(planner, options.graph, options.to);
  if (!goal.is_node()) throw UsageError("--to must be a node id");
  routing::AssistOptions assist_options;
  assist_options.confident = options.confident;
  assist_options.announce_m = options.announce;
  routing::RouteAssistant assistant(planner, goal.node, assist_options);
  localization::EngineLocalizer localizer(engine_named(options.engine), topology, options.confident);

  Json events = Json::array();
  double odometer = 0.0;
  std::optional<drives::Sample> previous;
  const auto on_sample = [&](const drives::Sample& sample) {
    if (previous) odometer += std::hypot(sample.x - previous->x, sample.y - previous->y);
    previous = sample;
    localizer.add(sample);
    std::optional<routing::Position> position;
    if (const auto e = localizer.estimate(); e && e->offset_known)
      position = routing::Position{e->corridor, e->offset, e->confidence};
    for (const routing::AssistEvent& event : assistant.update(sample.t, odometer, position)) {
      if (options.json) {
        if (options.stream) print_json_line(event_json(planner, event));
        else events.push_back(event_json(planner, event));
        continue;
      }
      std::cout << "[" << format_fixed(event.t, 1) << " s, " << format_fixed(event.odometer_m, 1) << " m] "
                << event.text << '\n';
      if (event.route)
        for (const std::string& line : route_lines(*event.route, routing::instructions(planner, *event.route)))
          std::cout << "    " << line << '\n';
      if (options.stream) std::cout.flush();
    }
  };
  drives::ReadOptions read;
  read.skip_bad_lines = options.skip_bad_lines;
  if (options.stream) {
    stream_drive(options.drive, read, on_sample);
  } else {
    if (options.drive == "-") throw UsageError("DRIVE '-' (standard input) needs --stream");
    for (const drives::Sample& sample : drives::read_drive(options.drive, read).samples) on_sample(sample);
  }
  const routing::AssistSummary& summary = assistant.summary();
  if (options.json && options.stream) {
    Json line{{"kind", "summary"}};
    const Json fields = summary_json(summary);
    for (const auto& [key, value] : fields.items()) line[key] = value;
    print_json_line(line);
  } else if (options.json) {
    print_json(Json{{"goal", topology.node_id(goal.node)}, {"events", std::move(events)}, {"summary", summary_json(summary)}});
  } else {
    std::cout << summary_text(summary) << '\n';
  }
  return kExitOk;
}

}  // namespace

Registration register_assist(CLI::App& app, const Context& context) {
  return register_command<AssistCommandOptions>(
      app, context, "assist",
      "Replay a drive through the localizer and the route assistant: instructions, wrong turns, new routes",
      [](CLI::App& sub, AssistCommandOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("DRIVE", o.drive, "CARMEN log or CSV drive; - = standard input (with --stream)")->required();
        sub.add_option("--to", o.to, "goal node id")->required();
        sub.add_flag("--json", o.json, "print the events as JSON (with --stream: one JSON line per event)");
        sub.add_flag("--stream", o.stream, "read drive lines as they arrive and print each event at once");
        o.route.declare(sub);
        sub.add_option("--announce", o.announce, "metres before a decision point to give its instruction (default 15)")
            ->check(CLI::PositiveNumber);
        sub.add_option("--confident", o.confident, "confidence from which the estimate is used (0..1, default 0.5)")
            ->check(CLI::Range(0.0, 1.0));
        sub.add_flag("--skip-bad-lines", o.skip_bad_lines, "skip malformed drive lines instead of failing");
        add_engine_option(sub, o.engine);
      },
      run_assist);
}

}  // namespace routegraph::cli
