// Graph GeoJSON (io::parse_geojson).
#include "fuzz_input.hpp"
#include "routegraph/io/formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return routegraph::fuzz::run([&] { routegraph::io::parse_geojson(routegraph::fuzz::text_of(data, size), "fuzz.geojson"); });
}
