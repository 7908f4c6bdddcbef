// The kinds read by core/interop: nav2 (Nav2 route server GeoJSON) and rmf (Open-RMF nav graph
// YAML). Both give a finished graph: no topology building, no options of their own.
#include "internal.hpp"
#include "routegraph/interop/interop.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::importers::detail {
namespace {

ImportResult finished(model::Graph graph, const ImportOptions& options) {
  if (options.default_width_m)
    for (model::Corridor& corridor : graph.corridors)
      if (!corridor.width) corridor.width = options.default_width_m;
  ImportResult result;
  std::size_t vertical = 0;
  for (const model::Corridor& corridor : graph.corridors) vertical += corridor.vertical ? 1 : 0;
  result.report["levels"] = graph.levels.size();
  result.report["vertical_links"] = vertical;
  result.graph = std::move(graph);
  return result;
}

Importer finished_kind(std::string name, std::string summary, std::string input,
                       model::Graph (*read)(std::string_view, const std::string&)) {
  Importer importer{std::move(name), std::move(summary), std::move(input), {}, {}};
  importer.run = [read](const std::filesystem::path& path, const ImportOptions& options) {
    return finished(read(io::read_file(path), path.string()), options);
  };
  return importer;
}

}  // namespace

Importer nav2_importer() {
  return finished_kind("nav2", "Nav2 route server graph GeoJSON (nav2_route): nodes, directed edges -> corridors",
                       "Nav2 route graph GeoJSON file", &interop::read_nav2);
}

Importer rmf_importer() {
  return finished_kind("rmf", "Open-RMF nav graph YAML (fleet adapter): levels, vertices, lanes, lifts -> corridors",
                       "Open-RMF nav graph YAML file", &interop::read_rmf_nav_graph);
}

}  // namespace routegraph::importers::detail
