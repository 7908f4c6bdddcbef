// Times the streaming OSM reader on a synthetic file (not a Google Benchmark: the point is the
// wall time and peak memory of one whole read, measured with /usr/bin/time -v).
// Usage: osm_read_driver generate FILE NODES   writes a grid of NODES nodes (about 180 bytes
//                                             each, like API output) and footways of 10 nodes
//        osm_read_driver read FILE             reads it, prints counts and wall seconds
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/importers/osm.hpp"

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

int read(const char* path) {
  const auto start = std::chrono::steady_clock::now();
  const auto result = routegraph::importers::read_osm(path);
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
    if (argc == 3 && std::strcmp(argv[1], "read") == 0) return read(argv[2]);
  } catch (const routegraph::Error& error) {
    std::fprintf(stderr, "osm_read_driver: %s\n", error.what());
    return 1;
  }
  std::fprintf(stderr, "usage: osm_read_driver generate FILE NODES | read FILE\n");
  return 2;
}
