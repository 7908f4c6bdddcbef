// SVG wall plans (importers::parse_svg_shapes + rasterize_wall_plan, as read_wall_plan), at a
// coarse raster so that one input stays fast.
#include "fuzz_input.hpp"
#include "routegraph/importers/walls/walls.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return routegraph::fuzz::run([&] {
    routegraph::importers::WallPlanOptions options;
    options.resolution_m = 0.25;
    const auto drawing = routegraph::importers::parse_svg_shapes(routegraph::fuzz::text_of(data, size), "fuzz.svg", options.read);
    routegraph::importers::rasterize_wall_plan(drawing, "fuzz.svg", options);
  });
}
