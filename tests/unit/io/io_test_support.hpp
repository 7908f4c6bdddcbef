#pragma once
// Shared helpers for the io tests: hand-made and random graphs, field-by-field comparison.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "routegraph/model/graph.hpp"

namespace routegraph::io::testing {

/// A small geo-referenced office: an L of corridors, a one-way ramp with inner vertices.
inline model::Graph office_graph() {
  model::Graph graph;
  graph.name = "office & <annex>";
  graph.origin = model::GeoOrigin{30.3863, -97.7285, 150.0};
  graph.nodes = {{"lobby", "Lobby \"main\"", {0.0, 0.0}, "1"},
                 {"east", std::nullopt, {42.5, 0.0}, std::nullopt},
                 {"north", "Stair's top", {42.5, 30.0}, "2"},
                 {"west", std::nullopt, {-12.25, 8.0}, std::nullopt}};
  model::Corridor main_hall;
  main_hall.id = "main";
  main_hall.from = "lobby";
  main_hall.to = "east";
  main_hall.width = 2.4;
  main_hall.measured_length = 43.0;
  main_hall.name = "Main hall";
  main_hall.geometry = {{0.0, 0.0}, {20.0, 0.5}, {42.5, 0.0}};
  main_hall.provenance = {"osm:way/123", "survey:2024"};
  model::Corridor ramp;
  ramp.id = "ramp";
  ramp.from = "east";
  ramp.to = "north";
  ramp.oneway = true;
  ramp.width = 1.5;
  model::Corridor side;
  side.id = "side";
  side.from = "lobby";
  side.to = "west";
  graph.corridors = {main_hall, ramp, side};
  return graph;
}

/// The first ```<language> block of docs/format.md ("xml": native example, "json": GeoJSON).
inline std::string docs_example(const std::string& language) {
  std::ifstream stream(std::string(ROUTEGRAPH_SOURCE_DIR) + "/docs/format.md");
  std::stringstream buffer;
  buffer << stream.rdbuf();
  const std::string text = buffer.str();
  const std::string fence = "```" + language + "\n";
  const auto start = text.find(fence);
  if (start == std::string::npos) return {};
  const auto end = text.find("```", start + fence.size());
  return text.substr(start + fence.size(), end - start - fence.size());
}

/// Random graphs with every optional field, hostile text and awkward doubles.
class RandomGraphs {
 public:
  explicit RandomGraphs(std::uint64_t seed) : rng_(seed) {}

  double any_double() {
    switch (pick(8)) {
      case 0: return std::bit_cast<double>(static_cast<std::uint64_t>(rng_()));  // any bit pattern
      case 1: {
        static const double specials[] = {0.0, -0.0, std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::infinity(),
                                          -std::numeric_limits<double>::infinity(),
                                          std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::max(), 0.1, 1.0 / 3.0, 1e-300, -2.5e21};
        return specials[pick(std::size(specials))];
      }
      default: return std::uniform_real_distribution<double>(-5000.0, 5000.0)(rng_);
    }
  }

  std::string any_text() {
    static const char* pieces[] = {"a", "Z", "7", " ", "&", "<", ">", "\"", "'", "&amp;", "]]>",
                                   "\t", "\n", "\r", "\xc3\xa9", "\xe2\x86\x92", "\x01", "=", "/", "~"};
    std::string text;
    for (std::size_t n = pick(7); n > 0; --n) text += pieces[pick(std::size(pieces))];
    return text;
  }

  std::optional<std::string> maybe_text() { return coin() ? std::optional(any_text()) : std::nullopt; }
  std::optional<double> maybe_double() { return coin() ? std::optional(any_double()) : std::nullopt; }

  model::Graph graph() {
    model::Graph graph;
    if (coin()) graph.name = any_text();
    if (coin()) {
      graph.origin = model::GeoOrigin{std::uniform_real_distribution<double>(-90.0, 90.0)(rng_),
                                      std::uniform_real_distribution<double>(-180.0, 180.0)(rng_),
                                      coin() ? 0.0 : any_double()};
      if (graph.origin->alt == 0.0) graph.origin->alt = 0.0;  // -0 is written as the default
    }
    const std::size_t nodes = pick(7), corridors = pick(7);
    for (std::size_t i = 0; i < nodes; ++i)
      graph.nodes.push_back({coin() ? "n" + std::to_string(i) : any_text(), maybe_text(), {any_double(), any_double()},
                             maybe_text()});
    for (std::size_t i = 0; i < corridors; ++i) {
      model::Corridor corridor;
      corridor.id = coin() ? "c" + std::to_string(i) : any_text();
      corridor.from = "n" + std::to_string(pick(nodes + 2));  // sometimes dangling
      corridor.to = "n" + std::to_string(pick(nodes + 2));
      corridor.oneway = coin();
      corridor.width = maybe_double();
      corridor.measured_length = maybe_double();
      corridor.name = maybe_text();
      for (std::size_t n = pick(5); n > 0; --n) corridor.geometry.emplace_back(any_double(), any_double());
      for (std::size_t n = pick(3); n > 0; --n) corridor.provenance.push_back(any_text());
      graph.corridors.push_back(std::move(corridor));
    }
    return graph;
  }

  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  bool coin() { return pick(2) == 1; }
  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

/// Same value, bit for bit except that any NaN equals any NaN.
inline bool same_double(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline bool same_double(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same_double(*a, *b));
}

/// Compares everything; positions with `tolerance` metres (0: exact, bit for bit).
inline void expect_same_graph(const model::Graph& expected, const model::Graph& actual, double tolerance = 0.0) {
  auto same_point = [&](const model::Vec2& a, const model::Vec2& b) {
    if (tolerance == 0.0) return same_double(a.x(), b.x()) && same_double(a.y(), b.y());
    return (a - b).norm() <= tolerance;
  };
  EXPECT_EQ(expected.name, actual.name);
  ASSERT_EQ(expected.origin.has_value(), actual.origin.has_value());
  if (expected.origin) {
    EXPECT_TRUE(same_double(expected.origin->lat, actual.origin->lat));
    EXPECT_TRUE(same_double(expected.origin->lon, actual.origin->lon));
    EXPECT_TRUE(same_double(expected.origin->alt, actual.origin->alt));
  }
  ASSERT_EQ(expected.nodes.size(), actual.nodes.size());
  for (std::size_t i = 0; i < expected.nodes.size(); ++i) {
    const auto &a = expected.nodes[i], &b = actual.nodes[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.name, b.name) << "node " << a.id;
    EXPECT_EQ(a.level, b.level) << "node " << a.id;
    EXPECT_TRUE(same_point(a.position, b.position)) << "node " << a.id << ": " << a.position.transpose()
                                                    << " vs " << b.position.transpose();
  }
  ASSERT_EQ(expected.corridors.size(), actual.corridors.size());
  for (std::size_t i = 0; i < expected.corridors.size(); ++i) {
    const auto &a = expected.corridors[i], &b = actual.corridors[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.from, b.from);
    EXPECT_EQ(a.to, b.to);
    EXPECT_EQ(a.oneway, b.oneway);
    EXPECT_TRUE(same_double(a.width, b.width)) << "corridor " << a.id;
    EXPECT_TRUE(same_double(a.measured_length, b.measured_length)) << "corridor " << a.id;
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.provenance, b.provenance);
    ASSERT_EQ(a.geometry.size(), b.geometry.size()) << "corridor " << a.id;
    for (std::size_t k = 0; k < a.geometry.size(); ++k)
      EXPECT_TRUE(same_point(a.geometry[k], b.geometry[k])) << "corridor " << a.id << " point " << k;
  }
}

}  // namespace routegraph::io::testing
