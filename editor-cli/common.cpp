#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "routegraph/importers/registry/option_text.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/edit.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli {

CLI::Validator graph_path_validator() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        try {
          const io::Format format = io::format_from_path(path);
          if (format == io::Format::native || format == io::Format::geojson) return {};
        } catch (const routegraph::Error&) {
          // fall through to the one message below
        }
        return "'" + path + "' is not a graph file (extensions: .rgx, .xml, .geojson, .json)";
      },
      "GRAPH-FILE");
}

namespace {
// Wraps a parse_* function as a CLI11 check: its UsageError message becomes the parse error.
template <typename Parse>
CLI::Validator validator_from(Parse parse, const char* type_name) {
  return CLI::Validator(
      [parse](std::string& text) -> std::string {
        try {
          parse(text, "value");
          return {};
        } catch (const UsageError& e) {
          return e.what();
        }
      },
      type_name);
}
}  // namespace

CLI::Validator finite_number() { return validator_from(parse_number, "NUMBER"); }
CLI::Validator positive_metres() { return validator_from(parse_positive, "METRES"); }

CLI::Option* add_graph_argument(CLI::App& app, std::string& path, const std::string& name) {
  return app.add_option(name, path, "route graph file (.rgx/.xml native, .geojson/.json GeoJSON)")
      ->required()
      ->check(graph_path_validator());
}

void add_edit_arguments(CLI::App& app, OutputTarget& target) {
  add_graph_argument(app, target.graph);
  CLI::Option_group* output = app.add_option_group("output", "where the edited graph goes (exactly one)");
  output->add_option("-o,--output", target.output, "write the edited graph to FILE (format by extension)")
      ->check(graph_path_validator());
  output->add_flag("--in-place", target.in_place, "rewrite GRAPH itself");
  output->require_option(1);
  app.add_flag("--force", target.force, "write even if the edited graph has error-level validation issues");
}

model::Graph load_graph(const std::filesystem::path& path) { return io::read_graph(path); }

int save_edited(const model::Graph& graph, const OutputTarget& target, const Context& context,
                const std::string& summary, io::OutputSet* outputs, const validation::Report* validated) {
  const std::string destination = target.in_place ? target.graph : target.output;
  std::optional<validation::Report> own;  // validated here unless the caller already did
  const validation::Report& checked = validated ? *validated : own.emplace(validation::validate(graph));
  if (checked.has_errors()) {
    std::vector<validation::Issue> errors;
    std::copy_if(checked.issues.begin(), checked.issues.end(), std::back_inserter(errors),
                 [](const validation::Issue& i) { return i.severity == validation::Severity::error; });
    print_issues(std::cout, errors);  // the reason for the refusal: printed even when quiet
    if (!target.force)
      throw routegraph::Error("not writing " + destination + ": the edited graph has " +
                              counted(checked.errors, "error-level issue") + " (--force writes it anyway)");
  }
  if (outputs) {
    outputs->stage(destination, io::serialise_graph(graph, io::format_from_path(destination)));
    outputs->commit();
  } else {
    io::write_graph(graph, destination);
  }
  std::string line = summary + "; wrote " + destination;
  if (checked.has_errors()) line += " despite " + counted(checked.errors, "error-level issue");
  note(context, line);
  return kExitOk;
}

void note(const Context& context, const std::string& line) {
  if (!context.quiet) std::cout << line << '\n';
}

void print_json(const Json& json) {
  // NaN and infinities dump as null; `replace` keeps invalid UTF-8 in ids from throwing.
  std::cout << json.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
}

std::string format_fixed(double value, int decimals) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

void print_issues(std::ostream& out, const std::vector<validation::Issue>& issues) {
  std::size_t check_width = 0, element_width = 0;
  for (const auto& issue : issues) {
    check_width = std::max(check_width, issue.check_id.size());
    element_width = std::max(element_width, issue.element_id.size());
  }
  for (const auto& issue : issues) {
    std::string severity(validation::to_string(issue.severity));
    severity.resize(8, ' ');
    std::string check = issue.check_id, element = issue.element_id.empty() ? "-" : issue.element_id;
    check.resize(std::max(check_width, std::size_t{1}), ' ');
    element.resize(std::max(element_width, std::size_t{1}), ' ');
    out << severity << check << "  " << element << "  " << issue.message << '\n';
  }
}

Json issue_json(const validation::Issue& issue) {
  Json json;
  json["severity"] = std::string(validation::to_string(issue.severity));
  json["check"] = issue.check_id;
  json["element"] = issue.element_id;
  json["message"] = issue.message;
  if (!issue.members.empty()) json["members"] = issue.members;
  return json;
}

std::string counted(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

double parse_number(const std::string& text, const std::string& what) {
  try {  // the model's reading, shared with `set` and the editor's API
    return model::parse_finite(text, what);
  } catch (const model::ValueError& e) {
    throw UsageError(e.what());
  }
}

double parse_positive(const std::string& text, const std::string& what) {
  const double value = parse_number(text, what);
  if (!(value > 0.0)) throw UsageError(what + ": '" + text + "' is not a positive number of metres");
  return value;
}

bool parse_bool(const std::string& text, const std::string& what) {
  try {
    return model::parse_flag(text, what);
  } catch (const model::ValueError& e) {
    throw UsageError(e.what());
  }
}

std::vector<std::string> split_commas(const std::string& text) { return importers::split_commas(text); }

std::vector<double> parse_latlon(const std::string& text, const std::string& what, const std::string& form,
                                 std::size_t extra) {
  return importers::parse_latlon(text, what, form, extra);  // the import registry's syntax
}

model::Vec2 parse_xy(const std::string& text, const std::string& what) {
  return importers::parse_xy(text, what);
}

}  // namespace routegraph::cli
