// The import registry: the list, option data and defaults, one-call imports equal to the
// stages called by hand, and the man page checked against the option lists.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "routegraph/error.hpp"
#include "routegraph/importers/osm/osm.hpp"
#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/importers/registry/registry.hpp"
#include "routegraph/importers/registry/report_json.hpp"

namespace routegraph::importers {
namespace {

const std::filesystem::path kSource = ROUTEGRAPH_SOURCE_DIR;

TEST(Registry, ListsEveryKindOnceWithDistinctOptions) {
  std::vector<std::string> names;
  for (const Importer& importer : importers()) {
    names.push_back(importer.name);
    EXPECT_FALSE(importer.summary.empty()) << importer.name;
    EXPECT_TRUE(importer.run) << importer.name;
    std::set<std::string> seen;
    for (const OptionSpec& option : importer.options) {
      EXPECT_TRUE(seen.insert(option.name).second) << importer.name << " lists " << option.name << " twice";
      EXPECT_NE(static_cast<bool>(option.target), static_cast<bool>(option.parse)) << option.name;
      for (const OptionSpec& shared : shared_options()) EXPECT_NE(option.name, shared.name) << importer.name;
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"trajectory", "osm", "geojson", "svg", "indoorgml", "occupancy", "walls", "nav2", "rmf"}));
  EXPECT_EQ(importer_names(), "trajectory, osm, geojson, svg, indoorgml, occupancy, walls, nav2, rmf");
  EXPECT_EQ(find_importer("occupancy")->name, "occupancy");
  EXPECT_EQ(find_importer("osmium"), nullptr);
}

const OptionSpec& option_of(const std::string& kind, const std::string& name) {
  for (const OptionSpec& option : find_importer(kind)->options)
    if (option.name == name) return option;
  throw ContractError(kind + " has no " + name);
}

TEST(Registry, DefaultsComeFromTheOptionStructs) {
  EXPECT_EQ(default_text(option_of("osm", "--snap")), "0.5");
  EXPECT_EQ(default_text(option_of("svg", "--bend-deg")), "20");
  EXPECT_EQ(default_text(option_of("occupancy", "--min-obstacle-area")), "0.05");
  EXPECT_EQ(default_text(option_of("walls", "--resolution")), "0.05");
  EXPECT_EQ(default_text(option_of("walls", "--min-width")), "0.5");
  EXPECT_EQ(default_text(option_of("trajectory", "--min-corner-deg")), "30");
  EXPECT_EQ(default_text(option_of("trajectory", "--merge-radius")), "1.5 with generalizer corners, 2.5 with simplify");
  EXPECT_EQ(default_text(option_of("osm", "--keep-all-components")), "");  // a flag
  EXPECT_EQ(default_text(option_of("svg", "--scale")), "from data-length-m marks");
  // Changing the struct changes the help: the text is read from it, not typed.
  OptionSpec snap = option_of("osm", "--snap");
  ImportOptions options;
  std::get<double*>(snap.target(options))[0] = 2.0;
  EXPECT_EQ(options.build.snap_tolerance_m, 2.0);
}

TEST(Registry, TellsWhichKindsOwnAnOption) {
  EXPECT_EQ(kinds_with_option("--min-width"), (std::vector<std::string>{"occupancy", "walls"}));
  EXPECT_EQ(kinds_with_option("--tags"), (std::vector<std::string>{"osm"}));
  EXPECT_EQ(kinds_with_option("--scale"), (std::vector<std::string>{"svg", "walls"}));
  EXPECT_TRUE(kinds_with_option("--no-such-option").empty());
}

TEST(Registry, ParsedOptionsRefuseBadTextAsUsageErrors) {
  ImportOptions options;
  EXPECT_THROW(option_of("osm", "--origin").parse(options, "91,0"), UsageError);
  EXPECT_THROW(option_of("osm", "--origin").parse(options, "53,8,90"), UsageError);  // no yaw for lines
  option_of("occupancy", "--origin").parse(options, "53.1,8.85,90");
  ASSERT_TRUE(options.origin);
  EXPECT_EQ(options.origin->yaw_deg, 90.0);
  EXPECT_THROW(option_of("trajectory", "--corners").parse(options, "douglas"), UsageError);
  EXPECT_THROW(option_of("svg", "--control").parse(options, "1,2"), UsageError);
  EXPECT_THROW(import_file("osmium", "x.osm"), UsageError);
}

TEST(Registry, OneCallImportsAsTheStagesByHand) {
  const std::filesystem::path osm = kSource / "tests/cli/import/okay-osm-campus-paths/paths.osm";
  const ImportResult result = import_file("osm", osm);
  const OsmLines read = read_osm_lines(osm);
  const auto [by_hand, report] = build_graph(read.lines, {});
  ASSERT_EQ(result.graph.nodes.size(), by_hand.nodes.size());
  ASSERT_EQ(result.graph.corridors.size(), by_hand.corridors.size());
  for (std::size_t i = 0; i < by_hand.nodes.size(); ++i) EXPECT_EQ(result.graph.nodes[i].position, by_hand.nodes[i].position);
  EXPECT_EQ(result.graph.name, "paths");  // the input's stem
  ASSERT_TRUE(result.graph.origin);
  EXPECT_EQ(result.report["crossings"], report.crossings);
  EXPECT_EQ(result.report["network"], "walk");
  EXPECT_EQ(result.report["tag_filter"], OsmTagFilter::network("walk").to_string());
  EXPECT_EQ(result.report["ways_read"], read.report.ways_read);
  ImportOptions named;
  named.graph_name = "campus";
  EXPECT_EQ(import_file("osm", osm, named).graph.name, "campus");
}

// ImportOptions::stages run on the graph of any kind, the same list for every kind.
TEST(Registry, StagesRunAfterAnyKindAndAreReported) {
  ImportOptions options;
  options.stages = {{"drop_fragments", [](const model::Graph& g) { return drop_fragments(g, {1000.0}); }},
                    {"keep_largest_component", [](const model::Graph& g) { return keep_largest_component(g); }}};
  for (const auto& [kind, input] : {std::pair<std::string, std::string>{"osm", "okay-osm-campus-paths/paths.osm"},
                                    {"occupancy", "okay-occupancy-plus/plus.yaml"},
                                    {"walls", "okay-walls-rooms/plan.svg"}}) {
    const std::filesystem::path path = kSource / "tests/cli/import" / input;
    const ImportResult plain = import_file(kind, path);
    const ImportResult staged = import_file(kind, path, options);
    EXPECT_FALSE(plain.report.contains("stages")) << kind;
    ASSERT_TRUE(staged.report.contains("stages")) << kind;
    ASSERT_EQ(staged.report["stages"].size(), 2u) << kind;
    EXPECT_EQ(staged.report["stages"][0]["stage"], "drop_fragments");
    EXPECT_EQ(staged.report["stages"][0]["corridors_before"], plain.graph.corridors.size()) << kind;
    EXPECT_EQ(staged.report["stages"][1]["corridors_after"], staged.graph.corridors.size()) << kind;
    EXPECT_LT(staged.graph.corridors.size(), plain.graph.corridors.size()) << kind;  // 1 km dead ends: all of them
    EXPECT_EQ(staged.graph.name, plain.graph.name);
    EXPECT_EQ(staged.graph.origin.has_value(), plain.graph.origin.has_value());
  }
}

// docs/man/routegraph-import.md documents every option of every kind with the default the
// options struct has (the help text is made from the same data).
TEST(Registry, ManPageDocumentsEveryOptionWithItsDefault) {
  std::ifstream in(kSource / "docs/man/routegraph-import.md");
  ASSERT_TRUE(in) << "docs/man/routegraph-import.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  std::vector<const OptionSpec*> all;
  for (const OptionSpec& option : shared_options()) all.push_back(&option);
  for (const Importer& importer : importers())
    for (const OptionSpec& option : importer.options) all.push_back(&option);
  for (const OptionSpec* option : all) {
    const std::size_t at = page.find("\n`" + option->name);
    ASSERT_NE(at, std::string::npos) << option->name << " is not documented";
    const std::size_t end = page.find("\n\n", at + 1);
    const std::string paragraph = page.substr(at, end - at);
    const std::string def = default_text(*option);
    if (!def.empty() && option->default_note.empty())
      EXPECT_NE(paragraph.find("default " + def), std::string::npos)
          << option->name << ": the man page does not say 'default " << def << "':" << paragraph;
  }
}

}  // namespace
}  // namespace routegraph::importers
