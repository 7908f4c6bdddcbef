// OSM XML, gzip (importers::read_osm_lines on a .osm.gz file: the zlib stream under the XML stream).
#include "fuzz_input.hpp"
#include "routegraph/importers/osm/osm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = routegraph::fuzz::as_file(routegraph::fuzz::text_of(data, size), "in.osm.gz");
  return routegraph::fuzz::run([&] { routegraph::importers::read_osm_lines(path); });
}
