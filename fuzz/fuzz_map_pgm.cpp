// PGM images (importers::read_occupancy_map): the input is the image of a fixed YAML.
#include "fuzz_input.hpp"
#include "routegraph/importers/occupancy/occupancy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string pgm = routegraph::fuzz::as_file(routegraph::fuzz::text_of(data, size), "image.pgm");
  static const std::string yaml = routegraph::fuzz::as_file(
      "image: " + pgm + "\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
      "image.yaml");
  return routegraph::fuzz::run([&] { routegraph::importers::read_occupancy_map(yaml); });
}
