// The list of importers (the one place a new kind is added) and what every caller shares:
// the shared options, the naming of the result, look-ups by name.
#include "routegraph/importers/registry/registry.hpp"

#include <algorithm>
#include <charconv>

#include "internal.hpp"
#include "routegraph/importers/registry/report_json.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/registry/option_text.hpp"

namespace routegraph::importers {
namespace {

// --name wins; a kind that names nothing gets the input's stem (campus.osm.gz -> campus).
ImportResult named(ImportResult result, const std::filesystem::path& input, const ImportOptions& options) {
  if (!options.graph_name.empty()) result.graph.name = options.graph_name;
  else if (result.graph.name.empty()) {
    std::filesystem::path stem = input.stem();
    if (input.extension() == ".gz") stem = stem.stem();
    result.graph.name = stem.string();
  }
  return result;
}

std::vector<Importer> make_importers() {
  std::vector<Importer> list{detail::trajectory_importer(), detail::osm_importer(),       detail::geojson_importer(),
                             detail::svg_importer(),        detail::indoorgml_importer(), detail::occupancy_importer(),
                             detail::walls_importer(),      detail::nav2_importer(),      detail::rmf_importer()};
  for (Importer& importer : list)
    importer.run = [run = std::move(importer.run)](const std::filesystem::path& input, const ImportOptions& options) {
      return named(run(input, options), input, options);
    };
  return list;
}

}  // namespace

namespace detail {

std::string shortest(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string();
}

OptionSpec origin_option(bool with_yaw, std::string help) {
  OptionSpec spec;
  spec.name = "--origin";
  spec.value_name = with_yaw ? "LAT,LON[,YAW_DEG]" : "LAT,LON";
  spec.help = std::move(help);
  spec.parse = [with_yaw](ImportOptions& o, const std::string& text) {
    const std::vector<double> v = parse_latlon(text, "--origin", with_yaw ? "LAT,LON[,YAW_DEG]" : "LAT,LON", with_yaw ? 1 : 0);
    o.origin = GeoPlacement{{v[0], v[1], 0.0}, v.size() == 3 ? v[2] : 0.0};
  };
  return spec;
}

}  // namespace detail

const std::vector<Importer>& importers() {
  static const std::vector<Importer> list = make_importers();  // built on first use, not at start-up
  return list;
}

const Importer* find_importer(std::string_view name) {
  const auto& list = importers();
  const auto it = std::find_if(list.begin(), list.end(), [&](const Importer& i) { return i.name == name; });
  return it == list.end() ? nullptr : &*it;
}

std::string importer_names() {
  std::string names;
  for (const Importer& importer : importers()) names += (names.empty() ? "" : ", ") + importer.name;
  return names;
}

const std::vector<OptionSpec>& shared_options() {
  static const std::vector<OptionSpec> shared = [] {
    OptionSpec width = detail::positive("--default-width", "METRES", "metres: width of corridors the input gives none",
                                        [](ImportOptions& o) { return &o.default_width_m; });
    width.default_note = "none; trajectory: " + detail::shortest(TrajectoryOptions{}.default_width_m);
    OptionSpec name;
    name.name = "--name";
    name.value_name = "NAME";
    name.help = "graph name";
    name.default_note = "the input's file name";
    name.parse = [](ImportOptions& o, const std::string& text) { o.graph_name = text; };
    return std::vector<OptionSpec>{width, name};
  }();
  return shared;
}

std::vector<std::string> kinds_with_option(std::string_view name) {
  std::vector<std::string> kinds;
  for (const Importer& importer : importers())
    if (std::any_of(importer.options.begin(), importer.options.end(), [&](const OptionSpec& o) { return o.name == name; }))
      kinds.push_back(importer.name);
  return kinds;
}

std::string default_text(const OptionSpec& option) {
  if (!option.default_note.empty()) return option.default_note;
  if (!option.target) return "";
  ImportOptions defaults;
  return std::visit(
      [](auto* value) -> std::string {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<T, double>) return detail::shortest(*value);
        else if constexpr (std::is_same_v<T, std::optional<double>>) return *value ? detail::shortest(**value) : "";
        else if constexpr (std::is_same_v<T, std::optional<int>>) return *value ? std::to_string(**value) : "";
        else if constexpr (std::is_same_v<T, std::optional<std::string>>) return value->value_or("");
        else return "";  // flags: off unless given
      },
      option.target(defaults));
}

ImportResult import_file(std::string_view kind, const std::filesystem::path& input, const ImportOptions& options) {
  const Importer* importer = find_importer(kind);
  if (!importer) throw UsageError("unknown import kind '" + std::string(kind) + "' (known: " + importer_names() + ")");
  ImportResult result = importer->run(input, options);
  if (options.stages.empty()) return result;
  PipelineResult staged = run_pipeline(std::move(result.graph), options.stages);
  result.graph = std::move(staged.graph);
  result.report["stages"] = to_json(staged.records);
  return result;
}

}  // namespace routegraph::importers
