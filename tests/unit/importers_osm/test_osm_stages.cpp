// The clean-up pipeline of stages.hpp on the real OSM campus (skipped without shared data).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "routegraph/importers/osm/osm.hpp"
#include "routegraph/importers/polylines/stages.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::importers {
namespace {

// The crossings validation reports without a node (as messages, which name the place).
std::vector<std::string> crossings_without_node(const model::Graph& graph) {
  std::vector<std::string> found;
  for (const auto& issue : validation::validate(graph).issues)
    if (issue.check_id == "geometry.crossing_without_node") found.push_back(issue.message.substr(issue.message.find(" cross at ")));
  std::sort(found.begin(), found.end());
  return found;
}

// On the real campus (the walk network, the default): build_graph without its own clean-up,
// then the clean-up pipeline, gives a valid graph of about the same size as build_graph with it
// (which runs the same stages, but with the bend marks and the original line points of its
// corridors, which a model::Graph does not carry), and the same crossings without a node: the
// Capital of Texas Highway bridge (OSM layer 1) over a road, twice, which validation cannot
// tell from a crossing (a model::Graph has no layers).
TEST(Stages, CleanupPipelineOnTheOsmCampus) {
  const std::filesystem::path osm = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "osm/pickle-research-campus.osm";
  if (!std::filesystem::exists(osm)) GTEST_SKIP() << "shared data not found: " << osm;
  const OsmLines read = read_osm_lines(osm);
  const BuildOptions options;
  const model::Graph full = build_graph(read.lines, options).graph;
  BuildOptions raw = options;
  raw.min_fragment_m = 0.0;
  raw.keep_largest_component = false;
  const model::Graph staged = run_pipeline(build_graph(read.lines, raw).graph, cleanup_pipeline(options)).graph;
  EXPECT_FALSE(validation::validate(staged).has_errors());
  const std::vector<std::string> bridge = crossings_without_node(full);
  EXPECT_EQ(bridge.size(), 2u);
  EXPECT_EQ(crossings_without_node(staged), bridge);
  EXPECT_NEAR(double(staged.nodes.size()), double(full.nodes.size()), 0.02 * double(full.nodes.size()));
  EXPECT_NEAR(double(staged.corridors.size()), double(full.corridors.size()), 0.02 * double(full.corridors.size()));
  EXPECT_NEAR(model::total_length(staged), model::total_length(full), 0.01 * model::total_length(full));
}

}  // namespace
}  // namespace routegraph::importers
