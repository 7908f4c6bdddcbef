// Map YAML (importers::read_occupancy_map): the input is the YAML; its image, if it names
// "fuzz.pgm", is a fixed 4 x 4 map beside it.
#include "fuzz_input.hpp"
#include "routegraph/importers/occupancy/occupancy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string pgm = routegraph::fuzz::as_file(std::string("P5\n4 4\n255\n") + std::string(16, '\xfe'), "fuzz.pgm");
  const std::string yaml = routegraph::fuzz::as_file(routegraph::fuzz::text_of(data, size), "map.yaml");
  return routegraph::fuzz::run([&] { routegraph::importers::read_occupancy_map(yaml); });
}
