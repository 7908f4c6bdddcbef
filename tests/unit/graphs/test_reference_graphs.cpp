// The reference graphs in graphs/: each must read, have exactly the counts documented in
// graphs/README.md, carry no error-level validation issue, and show the intended ambiguity
// (symmetric-wing) or clearly less of it (campus, office floor).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/io/formats.hpp"
#include "routegraph/model/disjoint_sets.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph {
namespace {

// One row of the table in graphs/README.md. Lengths are documented to 0.01 m.
struct Documented {
  const char* file;
  std::size_t nodes, corridors, directed, junctions, turn_junctions, components;
  double total_length_m, shortest_m, longest_m;
  /// Made from a trajectory with generalizer corners: legs kept as driven, so crossings
  /// without a node are expected warnings (graphs/README.md).
  bool legs_as_driven = false;
};

constexpr Documented kCampus{"campus.rgx", 46, 51, 102, 144, 102, 1, 2148.28, 4.30, 179.08};
constexpr Documented kOffice{"office-floor.rgx", 15, 16, 31, 48, 30, 1, 208.41, 4.30, 35.59};
constexpr Documented kWing{"symmetric-wing.rgx", 17, 18, 36, 48, 36, 1, 330.31, 6.00, 40.05};
// Made from the corrected Radish logs by `routegraph import trajectory` (graphs/README.md).
constexpr Documented kCsail{"csail.rgx", 44, 49, 98, 136, 98, 1, 347.29, 1.68, 27.01, true};
constexpr Documented kIntel{"intel.rgx", 40, 53, 106, 278, 106, 1, 357.15, 1.92, 18.28, true};
constexpr Documented kAces{"aces.rgx", 12, 12, 24, 28, 24, 1, 282.12, 1.77, 42.60, true};
constexpr Documented kFreiburg101{"freiburg-101.rgx", 15, 18, 36, 62, 36, 1, 158.05, 1.84, 25.18, true};
constexpr double kLengthTolerance_m = 0.005;  // half the documented precision

std::string path_of(const char* file) { return std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/" + file; }

// Weakly connected components of the directed corridor graph.
std::size_t count_components(const model::Topology& topology) {
  model::DisjointSets sets(topology.node_count());
  std::size_t components = topology.node_count();
  for (const model::DirectedCorridor& c : topology.corridors()) components -= sets.unite(c.from, c.to);
  return components;
}

std::vector<validation::Issue> issues_of(const validation::Report& report, const std::string& check_id) {
  std::vector<validation::Issue> found;
  std::copy_if(report.issues.begin(), report.issues.end(), std::back_inserter(found),
               [&](const validation::Issue& issue) { return issue.check_id == check_id; });
  return found;
}

// The label of the mirror-image junction: "west-" and "east-" swapped.
std::string mirrored(const std::string& label) {
  std::string out;
  for (std::size_t at = 0; at < label.size();) {
    const std::string_view rest = std::string_view(label).substr(at);
    if (rest.starts_with("west-") || rest.starts_with("east-")) {
      out += rest.starts_with("west-") ? "east-" : "west-";
      at += 5;
    } else {
      out += label[at++];
    }
  }
  return out;
}

class ReferenceGraph : public ::testing::TestWithParam<Documented> {};

TEST_P(ReferenceGraph, HasTheDocumentedCounts) {
  const Documented& expected = GetParam();
  const model::Graph graph = io::read_graph(path_of(expected.file));
  const model::Topology topology(graph);

  EXPECT_EQ(topology.node_count(), expected.nodes);
  EXPECT_EQ(graph.corridors.size(), expected.corridors);
  EXPECT_EQ(topology.corridors().size(), expected.directed);
  EXPECT_EQ(topology.junction_count(), expected.junctions);
  EXPECT_EQ(topology.turn_junction_count(), expected.turn_junctions);
  EXPECT_EQ(count_components(topology), expected.components);

  double total = 0.0, shortest = 1e300, longest = 0.0;
  for (const model::Corridor& corridor : graph.corridors) {
    const double length = model::corridor_length(graph, corridor);
    total += length;
    shortest = std::min(shortest, length);
    longest = std::max(longest, length);
  }
  EXPECT_NEAR(total, expected.total_length_m, kLengthTolerance_m);
  EXPECT_NEAR(shortest, expected.shortest_m, kLengthTolerance_m);
  EXPECT_NEAR(longest, expected.longest_m, kLengthTolerance_m);
}

TEST_P(ReferenceGraph, HasNoValidationErrorsAndOnlyAmbiguityWarnings) {
  const model::Graph graph = io::read_graph(path_of(GetParam().file));
  const validation::Report report = validation::validate(graph);
  EXPECT_FALSE(report.has_errors());
  EXPECT_TRUE(issues_of(report, "topology.unreachable_node").empty());
  for (const validation::Issue& issue : report.issues) {
    EXPECT_NE(issue.severity, validation::Severity::error) << issue.check_id << " " << issue.element_id << ": " << issue.message;
    if (issue.severity == validation::Severity::warning && !(GetParam().legs_as_driven && issue.check_id == "geometry.crossing_without_node")) {
      EXPECT_EQ(issue.check_id, "ambiguity.indistinguishable") << issue.element_id << ": " << issue.message;
    }
  }
}

TEST_P(ReferenceGraph, NativeXmlRoundTripIsByteIdentical) {
  const std::string text = io::read_file(path_of(GetParam().file));
  EXPECT_EQ(io::write_native(io::parse_native(text, GetParam().file)), text);
}

INSTANTIATE_TEST_SUITE_P(Graphs, ReferenceGraph, ::testing::Values(kCampus, kOffice, kWing, kCsail, kIntel, kAces, kFreiburg101),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           std::erase(name, '-');
                           return name;
                         });

TEST(ReferenceGraphs, CampusMatchesTheRouteLocPaper) {
  // RouteLoc, section III/IV-C: 46 nodes, 144 junctions, 102 turn-junctions, corridors 4.3 m
  // to 179 m.
  const model::Graph graph = io::read_graph(path_of(kCampus.file));
  const model::Topology topology(graph);
  EXPECT_EQ(topology.node_count(), 46u);
  EXPECT_EQ(topology.junction_count(), 144u);
  EXPECT_EQ(topology.turn_junction_count(), 102u);
  ASSERT_TRUE(graph.origin.has_value());  // geo-referenced, so GeoJSON export works
  EXPECT_FALSE(io::write_geojson(graph).empty());
}

// The wings are mirror images of each other (and each symmetric about its own axis), so a
// junction inside one wing has a twin in the other that no three corners tell apart.
TEST(ReferenceGraphs, SymmetricWingsAreFlaggedAsIndistinguishable) {
  const model::Graph graph = io::read_graph(path_of(kWing.file));
  const auto flagged = issues_of(validation::validate(graph), "ambiguity.indistinguishable");
  ASSERT_FALSE(flagged.empty());

  std::set<std::string> labels;  // every member of every look-alike group
  for (const validation::Issue& issue : flagged) {
    ASSERT_FALSE(issue.members.empty());
    EXPECT_EQ(issue.members.front(), issue.element_id);
    labels.insert(issue.members.begin(), issue.members.end());
  }
  for (const std::string& label : labels) {
    // Only junctions in or at the foot of a wing are ambiguous; the rest is asymmetric.
    EXPECT_TRUE(label.find("-ring-") != std::string::npos || label.find("wing-foot") != std::string::npos) << label;
    // ... and each comes with its mirror twin.
    const std::string twin = mirrored(label);
    EXPECT_TRUE(labels.count(twin)) << label << " is flagged but its mirror " << twin << " is not";
  }
}

TEST(ReferenceGraphs, CampusAndOfficeAreLessAmbiguousThanTheSymmetricWings) {
  auto flagged_in = [](const Documented& documented) {
    std::size_t junctions = 0;  // members of the look-alike groups
    for (const auto& issue : issues_of(validation::validate(io::read_graph(path_of(documented.file))),
                                       "ambiguity.indistinguishable"))
      junctions += issue.members.size();
    return junctions;
  };
  const std::size_t wing = flagged_in(kWing);
  EXPECT_LT(flagged_in(kCampus), wing);
  EXPECT_LT(flagged_in(kOffice), wing);
}

}  // namespace
}  // namespace routegraph
