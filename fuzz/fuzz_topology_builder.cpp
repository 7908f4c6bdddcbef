// The topology builder (importers::build_graph) fed line sets made from the input: each line
// is a flag byte (one-way, level, width), a point count byte, then two bytes per point: the low
// nibble the metre (0..15), the high nibble sixteenths, so that points on a small grid make
// shared vertices, crossings, collinear overlaps and lines running back and forth over
// themselves frequent.
#include <vector>

#include "fuzz_input.hpp"
#include "routegraph/importers/polylines/polylines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<routegraph::importers::SourceLine> lines;
  std::size_t at = 0;
  while (at + 2 <= size && lines.size() < 64) {
    routegraph::importers::SourceLine line;
    const std::uint8_t flags = data[at++];
    const std::size_t points = 2 + data[at++] % 30;
    line.id = "l" + std::to_string(lines.size());
    line.oneway = flags & 1;
    if (flags & 2) line.level = (flags & 4) ? "1" : "0";
    if (flags & 8) line.width = 1.0 + (flags >> 4);
    for (std::size_t k = 0; k < points && at + 2 <= size; ++k, at += 2)
      line.points.emplace_back((data[at] & 15) + (data[at] >> 4) / 16.0, (data[at + 1] & 15) + (data[at + 1] >> 4) / 16.0);
    lines.push_back(std::move(line));
  }
  return routegraph::fuzz::run([&] { routegraph::importers::build_graph(lines); });
}
