#include "web/layers.hpp"

#include <filesystem>
#include <sstream>

#include "routegraph/importers/occupancy/occupancy.hpp"  // read_occupancy_map: the importer's map reader
#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/localizability.hpp"

namespace routegraph::cli::web {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

std::optional<model::Vec2> point_at(const std::vector<std::string>& fields, std::optional<std::size_t> x,
                                    std::optional<std::size_t> y, const std::filesystem::path& path, int line) {
  if (!x || !y) return std::nullopt;
  if (*x >= fields.size() || *y >= fields.size() || fields[*x].empty() || fields[*y].empty()) return std::nullopt;
  try {
    return model::Vec2(parse_number(fields[*x], "x"), parse_number(fields[*y], "y"));
  } catch (const UsageError& e) {
    throw InputError(path.string(), line, "", e.what());
  }
}

}  // namespace

Backdrop occupancy_backdrop(const std::filesystem::path& yaml_path) {
  const importers::OccupancyMap map = importers::read_occupancy_map(yaml_path);
  Backdrop backdrop;
  backdrop.description = Json{{"kind", "occupancy"},
                              {"width", map.width},
                              {"height", map.height},
                              {"resolution", map.resolution_m},
                              {"origin", {map.origin.x(), map.origin.y()}},
                              {"yaw", map.origin_yaw_rad},
                              {"source", yaml_path.string()}};
  backdrop.bytes.reserve(map.cells.size());
  for (const importers::Cell cell : map.cells) backdrop.bytes.push_back(static_cast<char>(cell));
  return backdrop;
}

Backdrop image_backdrop(const std::filesystem::path& image_path, const model::Vec2& lower_left, const model::Vec2& upper_right) {
  static const std::pair<const char*, const char*> kTypes[] = {
      {".png", "image/png"}, {".jpg", "image/jpeg"}, {".jpeg", "image/jpeg"},
      {".gif", "image/gif"}, {".webp", "image/webp"}, {".svg", "image/svg+xml"}};
  const std::string extension = lower_extension(image_path);
  Backdrop backdrop;
  bool known = false;
  for (const auto& [ext, type] : kTypes)
    if (extension == ext) backdrop.content_type = type, known = true;
  if (!known) throw UsageError("--background: " + image_path.string() + " is not a .png, .jpg, .gif, .webp or .svg image");
  if (!(upper_right.x() > lower_left.x()) || !(upper_right.y() > lower_left.y()))
    throw UsageError("--extent: X1 must exceed X0 and Y1 must exceed Y0");
  backdrop.bytes = io::read_file(image_path);
  backdrop.description = Json{{"kind", "image"},
                              {"extent", {lower_left.x(), lower_left.y(), upper_right.x(), upper_right.y()}},
                              {"type", backdrop.content_type},
                              {"source", image_path.string()}};
  return backdrop;
}

Json read_trace(const std::filesystem::path& csv_path) {
  std::istringstream in(io::read_file(csv_path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv_path.string(), 1, "", "empty trace: expected a header line");
  std::map<std::string, std::size_t> column;
  {
    const auto names = split_commas(line);
    for (std::size_t i = 0; i < names.size(); ++i) column[names[i]] = i;
  }
  const auto index = [&](const char* name) {
    const auto found = column.find(name);
    return found == column.end() ? std::nullopt : std::optional<std::size_t>(found->second);
  };
  const auto t = index("t");
  if (!t) throw InputError(csv_path.string(), 1, "", "the header has no column 't' (expected t,x,y,... as `localize` writes)");
  const auto ex = index("x") ? index("x") : index("estimate_x");
  const auto ey = index("y") ? index("y") : index("estimate_y");
  const auto tx = index("truth_x"), ty = index("truth_y");

  Json times = Json::array(), estimate = Json::array(), truth = Json::array();
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto fields = split_commas(line);
    if (*t >= fields.size()) throw InputError(csv_path.string(), number, "", "missing the t field");
    try {
      times.push_back(parse_number(fields[*t], "t"));
    } catch (const UsageError& e) {
      throw InputError(csv_path.string(), number, "", e.what());
    }
    const auto to_json = [](const std::optional<model::Vec2>& p) { return p ? Json{p->x(), p->y()} : Json(); };
    estimate.push_back(to_json(point_at(fields, ex, ey, csv_path, number)));
    if (tx && ty) truth.push_back(to_json(point_at(fields, tx, ty, csv_path, number)));
  }
  return Json{{"t", times}, {"estimate", estimate}, {"truth", tx && ty ? truth : Json()}, {"source", csv_path.string()}};
}

Json localizability_json(const model::Graph& graph) {
  const validation::AmbiguityOptions options;
  try {
    const model::Topology topology(graph);
    const validation::Localizability assessed = validation::assess_localizability(topology, options);
    Json corridors = Json::array();
    for (model::DirectedIndex c = 0; c < topology.corridors().size(); ++c) {
      const model::DirectedCorridor& directed = topology.corridor(c);
      corridors.push_back({{"id", graph.corridors[directed.corridor].id},
                           {"forward", directed.forward},
                           {"corners", assessed.corridor_corners_needed[c]}});
    }
    return Json{{"max_corners", options.max_corners},
                {"never_unique_share", assessed.never_unique_share},
                {"corridors", corridors}};
  } catch (const routegraph::Error& e) {  // a graph the topology rejects (dangling corridor, ...)
    return Json{{"error", e.what()}};
  }
}

}  // namespace routegraph::cli::web
