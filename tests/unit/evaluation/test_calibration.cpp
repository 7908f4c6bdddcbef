// calibration(): the reliability table of `check` (share right per confidence bin) and its
// verdict; the reliability panel of deviation_svg.
#include <gtest/gtest.h>

#include <string>

#include "routegraph/error.hpp"
#include "routegraph/evaluation/evaluate.hpp"
#include "routegraph/evaluation/report.hpp"

using namespace routegraph;

namespace {

// `n` rows at confidence c, the first `right` of them right.
void add_rows(evaluation::Evaluation& e, double c, std::size_t n, std::size_t right) {
  for (std::size_t k = 0; k < n; ++k) {
    evaluation::RowScore r;
    r.row = e.rows.size();
    r.t = static_cast<double>(r.row);
    r.has_estimate = true;
    r.confidence = c;
    r.estimate_right = k < right;
    r.localized = c >= 0.5;
    r.right = r.localized && r.estimate_right;
    e.rows.push_back(r);
  }
}

}  // namespace

TEST(Calibration, BinsCountRowsAndRightShares) {
  evaluation::Evaluation e;
  add_rows(e, 0.05, 40, 4);   // bin 0: 10 % right
  add_rows(e, 0.95, 50, 49);  // bin 9: 98 % right
  add_rows(e, 1.0, 10, 10);   // confidence 1 belongs to the last bin
  evaluation::RowScore none;  // rows without an estimate are not binned
  e.rows.push_back(none);
  const auto c = evaluation::calibration(e);
  ASSERT_EQ(c.bins.size(), 10u);
  EXPECT_EQ(c.bins[0].samples, 40u);
  EXPECT_EQ(c.bins[0].right, 4u);
  EXPECT_DOUBLE_EQ(c.bins[0].share_right, 0.1);
  EXPECT_EQ(c.bins[9].samples, 60u);
  EXPECT_EQ(c.bins[9].right, 59u);
  EXPECT_DOUBLE_EQ(c.bins[9].lower, 0.9);
  EXPECT_DOUBLE_EQ(c.bins[9].upper, 1.0);
  EXPECT_EQ(c.bins[5].samples, 0u);
  EXPECT_TRUE(std::isnan(c.bins[5].share_right));
  EXPECT_TRUE(c.calibrated);
  EXPECT_TRUE(c.failing_bins.empty());
}

TEST(Calibration, AConfidentBinThatIsOftenWrongFails) {
  evaluation::Evaluation e;
  add_rows(e, 0.75, 100, 60);  // says 0.7-0.8, right 60 %
  add_rows(e, 0.35, 100, 40);  // says 0.3-0.4, right 40 %: fine
  const auto c = evaluation::calibration(e);
  EXPECT_FALSE(c.calibrated);
  ASSERT_EQ(c.failing_bins.size(), 1u);
  EXPECT_DOUBLE_EQ(c.failing_bins[0], 0.7);
}

TEST(Calibration, BinsWithTooFewSamplesAreNotJudged) {
  evaluation::Evaluation e;
  add_rows(e, 0.85, 29, 0);  // all wrong, but 29 < min_samples
  EXPECT_TRUE(evaluation::calibration(e).calibrated);
  evaluation::CalibrationOptions strict;
  strict.min_samples = 10;
  EXPECT_FALSE(evaluation::calibration(e, strict).calibrated);
  strict.bins = 0;
  EXPECT_THROW(evaluation::calibration(e, strict), ContractError);
}

TEST(Calibration, DeviationPlotShowsTheReliabilityPanel) {
  evaluation::Evaluation e;
  add_rows(e, 0.75, 100, 60);
  const std::string svg = evaluation::deviation_svg(e, "c", 0.0);
  EXPECT_NE(svg.find("class=\"reliability\""), std::string::npos);
  EXPECT_NE(svg.find("NOT calibrated"), std::string::npos);
  EXPECT_NE(svg.find("confidence 0.7-0.8: 60 of 100 right"), std::string::npos);
}
