// The reference graphs in graphs/: each must read, have exactly the counts documented in
// graphs/README.md, carry no error-level validation issue, and show the intended ambiguity
// (symmetric-wing) or clearly less of it (campus, office floor).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph {
namespace {

// One row of the table in graphs/README.md. Lengths are documented to 0.01 m.
struct Documented {
  const char* file;
  std::size_t nodes, corridors, directed, junctions, turn_junctions, components;
  double total_length_m, shortest_m, longest_m;
};

constexpr Documented kCampus{"campus.rgx", 46, 51, 102, 144, 102, 1, 2148.28, 4.30, 179.08};
constexpr Documented kOffice{"office-floor.rgx", 15, 16, 31, 48, 30, 1, 208.41, 4.30, 35.59};
constexpr Documented kWing{"symmetric-wing.rgx", 17, 18, 36, 48, 36, 1, 330.31, 6.00, 40.05};
// Made from the corrected Radish logs by `routegraph import trajectory` (graphs/README.md).
constexpr Documented kCsail{"csail.rgx", 29, 34, 68, 112, 68, 1, 230.67, 3.18, 17.97};
constexpr Documented kIntel{"intel.rgx", 25, 28, 56, 112, 56, 1, 147.50, 3.08, 15.65};
constexpr Documented kAces{"aces.rgx", 9, 12, 24, 44, 24, 1, 242.16, 17.52, 23.84};
constexpr Documented kFreiburg101{"freiburg-101.rgx", 18, 23, 46, 84, 46, 1, 127.88, 3.30, 23.68};
constexpr double kLengthTolerance_m = 0.005;  // half the documented precision

std::string path_of(const char* file) { return std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/" + file; }

// Weakly connected components of the directed corridor graph (union-find over nodes).
std::size_t count_components(const model::Topology& topology) {
  std::vector<std::size_t> parent(topology.node_count());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t n) {
    while (parent[n] != n) n = parent[n] = parent[parent[n]];
    return n;
  };
  for (const model::DirectedCorridor& c : topology.corridors()) parent[root(c.from)] = root(c.to);
  std::size_t components = 0;
  for (std::size_t n = 0; n < parent.size(); ++n) components += root(n) == n;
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
  for (const validation::Issue& issue : report.issues) {
    EXPECT_NE(issue.severity, validation::Severity::error) << issue.check_id << " " << issue.element_id << ": " << issue.message;
    if (issue.severity == validation::Severity::warning) {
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

  std::set<std::string> labels;
  for (const validation::Issue& issue : flagged) labels.insert(issue.element_id);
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
    return issues_of(validation::validate(io::read_graph(path_of(documented.file))), "ambiguity.indistinguishable").size();
  };
  const std::size_t wing = flagged_in(kWing);
  EXPECT_LT(flagged_in(kCampus), wing);
  EXPECT_LT(flagged_in(kOffice), wing);
}

}  // namespace
}  // namespace routegraph
