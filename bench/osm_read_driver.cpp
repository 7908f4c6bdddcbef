// Times the streaming OSM reader on a synthetic file (not a Google Benchmark: the point is the
// wall time and peak memory of one whole read, measured with /usr/bin/time -v).
// Usage: osm_read_driver generate FILE NODES   writes a grid of NODES nodes (about 180 bytes
//                                             each, like API output) and footways of 10 nodes
//        osm_read_driver streets FILE NODES    writes a street network of about NODES nodes: a
//                                             grid of footways crossing every 10 m at shared
//                                             nodes, shape points every 1 m in between (jittered
//                                             by ~0.1 m), for timing the whole `routegraph import osm`
//        osm_read_driver read FILE             reads it, prints counts and wall seconds
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/importers/osm/osm.hpp"

namespace {

int generate(const char* path, long nodes) {
  std::FILE* out = std::fopen(path, "wb");
  if (!out) return std::perror(path), 1;
  std::fprintf(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<osm version=\"0.6\" generator=\"osm_read_driver\">\n");
  const long side = static_cast<long>(std::sqrt(static_cast<double>(nodes)));
  for (long i = 0; i < nodes; ++i)  // a grid with 1e-4 degree (about 10 m) spacing near 48 N
    std::fprintf(out,
                 " <node id=\"%ld\" lat=\"%.7f\" lon=\"%.7f\" user=\"synthetic mapper\" uid=\"147510\" visible=\"true\" "
                 "version=\"3\" changeset=\"2185759\" timestamp=\"2009-08-18T07:24:17Z\"/>\n",
                 i + 1, 48.0 + (i / side) * 1e-4, 11.0 + (i % side) * 1e-4);
  long way_id = 1;
  for (long first = 1; first + 9 <= nodes; first += 10, ++way_id) {  // rows of the grid, 10 nodes a way
    std::fprintf(out, " <way id=\"%ld\" version=\"1\" user=\"synthetic mapper\" uid=\"147510\">\n", way_id);
    for (long k = first; k < first + 10; ++k) std::fprintf(out, "  <nd ref=\"%ld\"/>\n", k);
    std::fprintf(out, "  <tag k=\"highway\" v=\"%s\"/>\n  <tag k=\"name\" v=\"Way %ld\"/>\n </way>\n",
                 way_id % 3 == 0 ? "primary" : "footway", way_id);
  }
  std::fprintf(out, "</osm>\n");
  return std::fclose(out) == 0 ? 0 : 1;
}

// Streets: n horizontal and n vertical footways of 10 (n - 1) + 1 nodes each, crossing at
// shared nodes every 10 nodes; about 2 * 10 n^2 nodes in all.
int streets(const char* path, long nodes) {
  std::FILE* out = std::fopen(path, "wb");
  if (!out) return std::perror(path), 1;
  const long n = std::max(2L, static_cast<long>(std::sqrt(static_cast<double>(nodes) / 20.0)));
  const long per_street = 10 * (n - 1) + 1;
  const double step = 9e-6;  // degrees: about 1 m of latitude
  std::fprintf(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<osm version=\"0.6\" generator=\"osm_read_driver\">\n");
  // Node ids: horizontal street r, point k -> 1 + r * per_street + k; vertical street c, point k
  // -> the crossing's id when k % 10 == 0, else its own id after all horizontal ones.
  const auto horizontal_id = [&](long r, long k) { return 1 + r * per_street + k; };
  const long vertical_base = 1 + n * per_street;
  const auto vertical_id = [&](long c, long k) {
    return k % 10 == 0 ? horizontal_id(k / 10, 10 * c) : vertical_base + c * per_street + k;
  };
  unsigned jitter = 12345;
  const auto wobble = [&] {  // deterministic +-1e-6 degree
    jitter = jitter * 1103515245u + 12345u;
    return (static_cast<double>((jitter >> 8) % 2001) - 1000.0) * 1e-9;
  };
  for (long r = 0; r < n; ++r)
    for (long k = 0; k < per_street; ++k)
      std::fprintf(out, " <node id=\"%ld\" lat=\"%.8f\" lon=\"%.8f\" version=\"1\"/>\n", horizontal_id(r, k),
                   48.0 + r * 10 * step + (k % 10 ? wobble() : 0.0), 11.0 + k * step);
  for (long c = 0; c < n; ++c)
    for (long k = 0; k < per_street; ++k)
      if (k % 10 != 0)
        std::fprintf(out, " <node id=\"%ld\" lat=\"%.8f\" lon=\"%.8f\" version=\"1\"/>\n", vertical_id(c, k),
                     48.0 + k * step, 11.0 + c * 10 * step + wobble());
  long way_id = 1;
  for (int vertical = 0; vertical < 2; ++vertical)
    for (long s = 0; s < n; ++s, ++way_id) {
      std::fprintf(out, " <way id=\"%ld\" version=\"1\">\n", way_id);
      for (long k = 0; k < per_street; ++k)
        std::fprintf(out, "  <nd ref=\"%ld\"/>\n", vertical ? vertical_id(s, k) : horizontal_id(s, k));
      std::fprintf(out, "  <tag k=\"highway\" v=\"footway\"/>\n </way>\n");
    }
  std::fprintf(out, "</osm>\n");
  return std::fclose(out) == 0 ? 0 : 1;
}

int read(const char* path) {
  const auto start = std::chrono::steady_clock::now();
  const auto result = routegraph::importers::read_osm_lines(path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t points = 0;
  for (const auto& line : result.lines) points += line.points.size();
  std::printf("nodes=%zu ways=%zu lines=%zu points=%zu filtered=%zu wall_s=%.2f\n", result.report.nodes_read,
              result.report.ways_read, result.lines.size(), points,
              result.report.ways_dropped.count(routegraph::importers::osm_drop::filtered_by_tags)
                  ? result.report.ways_dropped.at(routegraph::importers::osm_drop::filtered_by_tags)
                  : 0,
              seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 4 && std::strcmp(argv[1], "generate") == 0) return generate(argv[2], std::atol(argv[3]));
    if (argc == 4 && std::strcmp(argv[1], "streets") == 0) return streets(argv[2], std::atol(argv[3]));
    if (argc == 3 && std::strcmp(argv[1], "read") == 0) return read(argv[2]);
  } catch (const routegraph::Error& error) {
    std::fprintf(stderr, "osm_read_driver: %s\n", error.what());
    return 1;
  }
  std::fprintf(stderr, "usage: osm_read_driver generate FILE NODES | streets FILE NODES | read FILE\n");
  return 2;
}
