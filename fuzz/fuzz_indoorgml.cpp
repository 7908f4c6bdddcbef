// IndoorGML navigation networks (importers::parse_indoorgml_network).
#include "fuzz_input.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return routegraph::fuzz::run(
      [&] { routegraph::importers::parse_indoorgml_network(routegraph::fuzz::text_of(data, size), "fuzz.gml"); });
}
