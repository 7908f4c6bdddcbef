// pair_by_scans on the raw and corrected MIT CSAIL logs (shared data README: 406 pairs).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "routegraph/error.hpp"
#include "routegraph/evaluation/pairing.hpp"

namespace routegraph::evaluation {
namespace {

const std::filesystem::path kDrives = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives";
const std::filesystem::path kRaw = kDrives / "mit-csail.clf";
const std::filesystem::path kCorrected = kDrives / "csail-corrected.log.gz";

#define SKIP_WITHOUT_CSAIL()                                                                  \
  if (!std::filesystem::exists(kRaw) || !std::filesystem::exists(kCorrected))                  \
  GTEST_SKIP() << "shared data files absent: " << kRaw << ", " << kCorrected

TEST(PairByScans, EveryCorrectedCsailScanPairsWithOneRawScan) {
  SKIP_WITHOUT_CSAIL();
  const ScanPairing pairing = pair_by_scans(kRaw, kCorrected);
  EXPECT_EQ(pairing.raw_scans, 1988u);
  EXPECT_EQ(pairing.corrected_scans, 406u);
  ASSERT_EQ(pairing.pairs.size(), 406u);
  EXPECT_EQ(pairing.ambiguous, 0u);
  for (std::size_t i = 1; i < pairing.pairs.size(); ++i) {
    EXPECT_GT(pairing.pairs[i].raw_scan, pairing.pairs[i - 1].raw_scan);
    EXPECT_GT(pairing.pairs[i].t, pairing.pairs[i - 1].t);  // real raw timestamps
  }
  // The first corrected scan (line 65 of the corrected log) is the raw log's 62nd scan.
  const ScanPair& first = pairing.pairs.front();
  EXPECT_EQ(first.raw_scan, 61u);
  EXPECT_NEAR(first.x, 0.154, 1e-9);
  EXPECT_NEAR(first.y, 0.068, 1e-9);
  EXPECT_NEAR(first.theta, 0.562729, 1e-9);
  EXPECT_NEAR(first.raw_x, 576.48068, 1e-6);
  const drives::Drive truth = pairing.truth_drive();
  ASSERT_EQ(truth.samples.size(), 406u);
  EXPECT_DOUBLE_EQ(truth.samples[0].t, first.t);
  EXPECT_GT(truth.driven_distance(), 350.0);
}

TEST(PairByScans, UnknownScanNamesItsLine) {
  SKIP_WITHOUT_CSAIL();
  const auto path = std::filesystem::temp_directory_path() / "routegraph-eval-unpaired.log";
  {
    std::ofstream out(path);
    out << "# one scan no raw log has\nFLASER 3 1.5 2.5 3.5 0 0 0 0 0 0 12.0 host 12.0\n";
  }
  try {
    pair_by_scans(kRaw, path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("has these 3 range readings"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(PairByScans, MissingFileIsAnInputError) {
  EXPECT_THROW(pair_by_scans("/nonexistent/raw.clf", "/nonexistent/corrected.log"), InputError);
}

}  // namespace
}  // namespace routegraph::evaluation
