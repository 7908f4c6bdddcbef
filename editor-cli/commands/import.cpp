// routegraph import KIND INPUT -o OUT [kind options] [--report-json FILE] [--svg FILE] [--force]
// One subcommand per importer of importers/registry, generated from its option list: `import
// osm --help` shows the osm options and the shared ones only; an option of another kind is a
// usage error naming the kind that owns it. The registry makes the graph and its report; this
// file validates, prints, draws and writes.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <limits>

#include "commands/commands.hpp"
#include "progress.hpp"
#include "routegraph/importers/registry/registry.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli {
namespace {

using importers::ImportOptions;
using importers::Importer;
using importers::OptionSpec;

// The state of one `routegraph import` run: every kind's subcommand writes into it.
struct ImportState {
  std::vector<std::string> kind_words;  // the parent's KIND: words that are no kind (or stray)
  std::vector<std::string> foreign;     // options of other kinds that were given
  std::string input, output, report_json, svg;
  bool force = false;
  ImportOptions options;
  std::vector<std::pair<const OptionSpec*, std::string>> texts;  // parsed options, applied in run
  std::vector<std::pair<const Importer*, CLI::App*>> kinds;
};

std::string help_of(const OptionSpec& option) {
  const std::string def = importers::default_text(option);
  return def.empty() ? option.help : option.help + " (default " + def + ")";
}

// Declares one registry option on a kind's subcommand.
void add_spec(CLI::App& sub, ImportState& state, const OptionSpec& spec) {
  CLI::Option* option = nullptr;
  if (spec.parse) {
    option = sub.add_option_function<std::vector<std::string>>(
        spec.name,
        [&state, &spec](const std::vector<std::string>& values) {
          for (const std::string& value : values) state.texts.emplace_back(&spec, value);
        },
        help_of(spec));
    option->expected(1);
    option->multi_option_policy(spec.repeatable ? CLI::MultiOptionPolicy::TakeAll : CLI::MultiOptionPolicy::TakeLast);
  } else {
    std::visit(
        [&](auto* value) {
          using T = std::remove_pointer_t<decltype(value)>;
          if constexpr (std::is_same_v<T, bool>) option = sub.add_flag(spec.name, *value, help_of(spec));
          else option = sub.add_option(spec.name, *value, help_of(spec));
        },
        spec.target(state.options));
  }
  if (spec.parse && !spec.value_name.empty()) option->type_name(spec.value_name);
  if (spec.positive) option->check(positive_metres());
  else if (spec.min == 0.0 && !spec.max) option->check(CLI::NonNegativeNumber);
  else if (spec.min || spec.max)
    option->check(CLI::Range(spec.min.value_or(std::numeric_limits<double>::lowest()),
                             spec.max.value_or(std::numeric_limits<double>::max())));
}

void add_kind(CLI::App& import, ImportState& state, const Importer& importer) {
  CLI::App* sub = import.add_subcommand(importer.name, importer.summary);
  sub->add_option("INPUT", state.input, importer.input)->required();
  sub->add_option("-o,--output", state.output, "graph file to write (.rgx/.xml, .geojson/.json)")
      ->required()
      ->check(graph_path_validator());
  sub->add_option("--report-json", state.report_json, "also write the import report as JSON to FILE");
  sub->add_option("--svg", state.svg,
                  importer.name == "occupancy" || importer.name == "walls"
                      ? "also draw the imported graph over the map's free space"
                      : "also draw the imported graph");
  sub->add_flag("--force", state.force, "write the graph even with error-level validation issues");
  for (const OptionSpec& spec : importers::shared_options()) add_spec(*sub, state, spec);
  auto* group = sub->add_option_group(importer.name, "options of the " + importer.name + " kind");
  for (const OptionSpec& spec : importer.options) add_spec(*group, state, spec);
  // Other kinds' options are accepted by the parser (hidden), to be refused by name in run.
  for (const Importer& other : importers::importers())
    for (const OptionSpec& spec : other.options) {
      if (sub->get_option_no_throw(spec.name) || group->get_option_no_throw(spec.name)) continue;
      const auto record = [&state, name = spec.name](const auto&) { state.foreign.push_back(name); };
      CLI::Option* hidden = spec.target && std::holds_alternative<bool*>(spec.target(state.options))
                                ? sub->add_flag_function(spec.name, [record](std::int64_t n) { record(n); })
                                : sub->add_option_function<std::string>(spec.name, record);
      hidden->group("");
    }
  state.kinds.emplace_back(&importer, sub);
}

// An option of another kind: a usage error naming the kinds that own it.
[[noreturn]] void refuse_foreign(const std::string& kind, const std::string& name) {
  const std::vector<std::string> owners = importers::kinds_with_option(name);
  std::string list;
  for (const std::string& owner : owners) list += (list.empty() ? "" : ", ") + owner;
  throw UsageError(name + " is an option of the " + list + " kind" + (owners.size() > 1 ? "s" : "") + ", not of " +
                   kind + " (see routegraph import " + kind + " --help)");
}

void print_report(const Json& report, const validation::Report& validation) {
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

int run_import(ImportState& state, const Context& context) {
  const auto chosen = std::find_if(state.kinds.begin(), state.kinds.end(), [](const auto& k) { return k.second->parsed(); });
  if (chosen == state.kinds.end()) {
    if (state.kind_words.empty()) throw UsageError("no import kind given (known: " + importers::importer_names() + ")");
    throw UsageError("unknown import kind '" + state.kind_words.front() + "' (known: " + importers::importer_names() + ")");
  }
  const Importer& importer = *chosen->first;
  if (!state.foreign.empty()) {  // name the first one given
    for (const CLI::Option* option : chosen->second->parse_order())
      for (const std::string& name : state.foreign)
        if (option->check_name(name)) refuse_foreign(importer.name, name);
    refuse_foreign(importer.name, state.foreign.front());
  }
  if (!state.kind_words.empty())
    throw UsageError("unexpected argument '" + state.kind_words.front() + "' (see routegraph import " + importer.name + " --help)");
  for (const auto& [spec, text] : state.texts) spec->parse(state.options, text);
  io::format_from_path(state.output);  // a wrong extension fails before the work

  Progress progress(context.quiet, (importer.name == "osm" ? "reading " : "importing ") + state.input, 1000);
  state.options.progress = [&](double fraction) { progress.update(static_cast<std::size_t>(1000 * fraction)); };
  importers::ImportResult imported = importers::import_file(importer.name, state.input, state.options);
  progress.finish();
  for (const std::string& line : imported.notes) note(context, line);

  const model::Graph& graph = imported.graph;
  std::size_t junctions = 0, turn_junctions = 0;
  {
    const model::Topology topology(graph);
    junctions = topology.junction_count();
    turn_junctions = topology.turn_junction_count();
  }
  const validation::Report validation = validation::validate(graph);
  Json report = Json::object();
  report["kind"] = importer.name;
  report["input"] = state.input;
  report["output"] = state.output;
  for (const auto& [key, value] : imported.report.items()) report[key] = value;
  report["nodes"] = graph.nodes.size();
  report["corridors"] = graph.corridors.size();
  report["junctions"] = junctions;
  report["turn_junctions"] = turn_junctions;
  report["total_length_m"] = model::total_length(graph);
  report["validation"] = {{"errors", validation.errors}, {"warnings", validation.warnings}, {"infos", validation.infos}};

  if (!context.quiet) print_report(report, validation);
  // The report, the picture and the graph are replaced together once the graph is accepted.
  io::OutputSet outputs;
  if (!state.report_json.empty())
    outputs.stage(state.report_json, report.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  if (!state.svg.empty()) {
    io::SvgOptions svg;
    svg.overlays = imported.overlays;
    outputs.stage(state.svg, io::write_svg(graph, svg));
  }
  OutputTarget target;
  target.output = state.output;
  target.force = state.force;
  return save_edited(graph, target, context,
                     "imported " + counted(graph.nodes.size(), "node") + ", " + counted(graph.corridors.size(), "corridor"),
                     &outputs, &validation);
}

}  // namespace

Registration register_import(CLI::App& app, const Context& context) {
  return register_command<ImportState>(
      app, context, "import", "Build a route graph from other data (kinds: " + importers::importer_names() + ")",
      [](CLI::App& import, ImportState& state) {
        import.footer("Run 'routegraph import KIND --help' for a kind's options.");
        // A word that is no kind lands here (CLI11 tries the kinds first), for a clear error;
        // so does -o after it (`import osmium IN -o OUT`).
        import.add_option("KIND", state.kind_words, "what INPUT is: " + importers::importer_names());
        import.add_option("-o,--output", state.output)->group("");
        for (const Importer& importer : importers::importers()) add_kind(import, state, importer);
      },
      [](ImportState& state, const Context& context) { return run_import(state, context); });
}

}  // namespace routegraph::cli
