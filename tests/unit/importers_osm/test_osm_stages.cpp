// The clean-up pipeline of stages.hpp on the real OSM campus (skipped without shared data).
#include <gtest/gtest.h>

#include <filesystem>

#include "routegraph/importers/osm/osm.hpp"
#include "routegraph/importers/polylines/stages.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::importers {
namespace {

// On the real campus: build_graph without its own clean-up, then the clean-up pipeline, gives
// a valid graph of about the same size as build_graph with it (the pipeline lacks the bend
// marks and the original line points that build_graph keeps between its passes).
TEST(Stages, CleanupPipelineOnTheOsmCampus) {
  const std::filesystem::path osm = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "osm/pickle-research-campus.osm";
  if (!std::filesystem::exists(osm)) GTEST_SKIP() << "shared data not found: " << osm;
  OsmOptions pedestrian;  // the network this was measured on; "walk" adds roads with bridges
  pedestrian.filter = OsmTagFilter::pedestrian();
  const OsmLines read = read_osm_lines(osm, pedestrian);
  const BuildOptions options;
  const model::Graph full = build_graph(read.lines, options).graph;
  BuildOptions raw = options;
  raw.min_fragment_m = 0.0;
  raw.keep_largest_component = false;
  const model::Graph staged = run_pipeline(build_graph(read.lines, raw).graph, cleanup_pipeline(options)).graph;
  const auto report = validation::validate(staged);
  EXPECT_FALSE(report.has_errors());
  for (const auto& issue : report.issues) EXPECT_NE(issue.check_id, "geometry.crossing_without_node") << issue.element_id;
  EXPECT_NEAR(double(staged.nodes.size()), double(full.nodes.size()), 0.02 * double(full.nodes.size()));
  EXPECT_NEAR(double(staged.corridors.size()), double(full.corridors.size()), 0.02 * double(full.corridors.size()));
  EXPECT_NEAR(model::total_length(staged), model::total_length(full), 0.01 * model::total_length(full));
}

}  // namespace
}  // namespace routegraph::importers
