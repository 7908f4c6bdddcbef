// OSM XML, plain (importers::parse_osm: the streamed reader over text).
#include "fuzz_input.hpp"
#include "routegraph/importers/osm/osm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return routegraph::fuzz::run([&] { routegraph::importers::parse_osm(routegraph::fuzz::text_of(data, size), "fuzz.osm"); });
}
