// GeoJSON lines (importers::parse_geojson_lines).
#include "fuzz_input.hpp"
#include "routegraph/importers/geojson/geojson_lines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return routegraph::fuzz::run(
      [&] { routegraph::importers::parse_geojson_lines(routegraph::fuzz::text_of(data, size), "fuzz.geojson"); });
}
