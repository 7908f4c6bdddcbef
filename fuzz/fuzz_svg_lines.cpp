// SVG centre lines (importers::parse_svg_shapes + svg_lines_from_shapes, as read_svg_lines).
#include "fuzz_input.hpp"
#include "routegraph/importers/svg/svg_lines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return routegraph::fuzz::run([&] {
    const auto drawing = routegraph::importers::parse_svg_shapes(routegraph::fuzz::text_of(data, size), "fuzz.svg");
    routegraph::importers::svg_lines_from_shapes(drawing, "fuzz.svg");
  });
}
