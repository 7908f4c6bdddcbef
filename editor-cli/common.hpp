#pragma once
// Shared pieces of the routegraph command-line tool: registration of subcommands, loading and
// saving graphs (with the validation gate for edits), quiet handling, number parsing, JSON and
// issue printing. Command files in commands/ only hold their own options and work.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/validation/issue.hpp"

namespace routegraph::validation {
struct Report;
}

namespace routegraph::cli {

using Json = nlohmann::ordered_json;  // keeps keys in the order they are written

/// Process exit codes (docs/man/routegraph.md).
inline constexpr int kExitOk = 0;       ///< success, and no error-level issue
inline constexpr int kExitFailure = 1;  ///< error-level issues found, or the run failed
inline constexpr int kExitUsage = 2;    ///< bad command line: parse error, bad value or extension

// A command line that parsed but makes no sense (bad value, wrong word) throws
// routegraph::UsageError (routegraph/error.hpp): exit code 2.

/// Global state of one run.
struct Context {
  bool quiet = false;  ///< --quiet: no chatter, only data and errors
};

/// A subcommand: CLI11 fills its options struct while parsing; run() then does the work and
/// returns the exit code (or throws; main() turns exceptions into one line on stderr).
struct Registration {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Registers a subcommand whose options live in a shared Options struct; `setup` declares the
/// CLI11 options on it and `work(options, context)` runs it.
template <typename Options, typename Setup, typename Work>
Registration register_command(CLI::App& app, const Context& context, const std::string& name,
                              const std::string& description, Setup setup, Work work) {
  auto options = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(name, description);
  setup(*sub, *options);
  return {sub, [options, &context, work] { return work(*options, context); }};
}

// --- arguments ------------------------------------------------------------------------------
/// Positional GRAPH argument: a native (.rgx/.xml) or GeoJSON (.geojson/.json) file.
/// A wrong extension is a usage error (exit 2); a missing file fails when it is read (exit 1).
CLI::Option* add_graph_argument(CLI::App& app, std::string& path, const std::string& name = "GRAPH");
/// A path whose extension io::format_from_path accepts and that is one of the graph formats.
CLI::Validator graph_path_validator();
/// Option values that must be finite numbers (parse_number) / positive metres (parse_positive).
CLI::Validator finite_number();
CLI::Validator positive_metres();

/// Where an edit goes: exactly one of -o FILE and --in-place, plus --force.
struct OutputTarget {
  std::string graph;    ///< the input (GRAPH positional)
  std::string output;   ///< -o FILE
  bool in_place = false;///< --in-place: rewrite GRAPH
  bool force = false;   ///< --force: write even with error-level issues
};
/// Declares GRAPH, -o/--output, --in-place and --force on an editing subcommand.
void add_edit_arguments(CLI::App& app, OutputTarget& target);

// --- graphs ---------------------------------------------------------------------------------
/// Reads a graph (format by extension). Throws InputError for unreadable or malformed files.
model::Graph load_graph(const std::filesystem::path& path);

/// Validates the edited graph and writes it atomically to the target. Error-level issues are
/// printed (even when quiet); without --force they stop the write: the file stays untouched and
/// Error is thrown (exit 1). Prints `summary` and where the graph went unless quiet.
/// Returns kExitOk. With `outputs`, the graph joins the run's other staged outputs and they
/// are all committed together (on a refusal none of them is touched).
int save_edited(const model::Graph& graph, const OutputTarget& target, const Context& context,
                const std::string& summary, io::OutputSet* outputs = nullptr,
                const validation::Report* validated = nullptr);

// --- output ---------------------------------------------------------------------------------
/// A line of chatter on stdout, suppressed by --quiet.
void note(const Context& context, const std::string& line);
/// Pretty JSON (2-space indent) and a newline on stdout. NaN and infinities print as null.
void print_json(const Json& json);
/// `value` with `decimals` digits after the point ("nan"/"inf" as such).
std::string format_fixed(double value, int decimals);
/// Issues as aligned lines "severity  check  element  message".
void print_issues(std::ostream& out, const std::vector<validation::Issue>& issues);
Json issue_json(const validation::Issue& issue);
/// "1 error", "2 warnings": count and noun, plural when count != 1.
std::string counted(std::size_t count, const std::string& noun);

// --- values ---------------------------------------------------------------------------------
/// The whole text as a finite double; throws UsageError naming `what` otherwise.
double parse_number(const std::string& text, const std::string& what);
/// The whole text as a finite double > 0 (metres); throws UsageError naming `what` otherwise.
double parse_positive(const std::string& text, const std::string& what);
/// true/false, yes/no, 1/0, on/off; throws UsageError naming `what` otherwise.
bool parse_bool(const std::string& text, const std::string& what);
/// "X,Y" (metres) -> point; throws UsageError naming `what` otherwise.
model::Vec2 parse_xy(const std::string& text, const std::string& what);
/// "LAT,LON" in degrees, range-checked, then up to `extra` more numbers (what they mean is the
/// caller's: an altitude, a yaw); `form` names the syntax in errors ("LAT,LON[,ALT]"). Returns
/// lat, lon and the extras given. Throws UsageError naming `what` otherwise.
std::vector<double> parse_latlon(const std::string& text, const std::string& what, const std::string& form,
                                 std::size_t extra);
/// Splits at commas, keeping empty fields.
std::vector<std::string> split_commas(const std::string& text);

}  // namespace routegraph::cli
