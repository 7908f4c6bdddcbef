// deviation_svg: the error plot's x axis is time, or true metres when timestamps are rounded.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "routegraph/evaluation/report.hpp"

using namespace routegraph;

namespace {

// 200 rows, 0.5 m apart, localized and right from row 50 on with a 1 m error.
evaluation::Evaluation rows_with_times(bool rounded) {
  evaluation::Evaluation e;
  e.timestamps_rounded = rounded;  // as evaluate() finds it for such rows
  for (std::size_t k = 0; k < 200; ++k) {
    evaluation::RowScore r;
    r.row = k;
    r.t = rounded ? 1.13486e9 + 10.0 * static_cast<double>(k / 150) : 0.25 * static_cast<double>(k);
    r.true_distance_m = 0.5 * static_cast<double>(k);
    r.localized = r.right = k >= 50;
    r.has_estimate = r.localized;
    if (r.localized) r.along = 1.0, r.across = 0.0;
    e.rows.push_back(r);
  }
  return e;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(DeviationPlot, TimeAxisForIncreasingTimestamps) {
  const std::string svg = evaluation::deviation_svg(rows_with_times(false), "t", 25.0);
  EXPECT_EQ(count(svg, " s</text>"), 5u);  // five ticks, 0..50 s
  EXPECT_NE(svg.find(">50 s</text>"), std::string::npos);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 1u);  // the mark
  EXPECT_GE(count(svg, "<polyline"), 2u);         // not localized, then right
}

TEST(DeviationPlot, DistanceAxisForRoundedTimestamps) {
  // Rounded timestamps (as in the corrected Radish logs) would squeeze the plot into two
  // columns; the true distance spreads it.
  const std::string svg = evaluation::deviation_svg(rows_with_times(true), "d", 1.13486e9 + 5.0);
  EXPECT_EQ(count(svg, " m</text>"), 10u);  // five error ticks and five distance ticks
  EXPECT_NE(svg.find(">100 m</text>"), std::string::npos);
  EXPECT_EQ(count(svg, " s</text>"), 0u);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 1u);  // the mark, at the first row after it (75 m)
}
