#pragma once
// Small SVG fixtures written to temporary files, and point comparisons.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "routegraph/model/graph.hpp"

namespace routegraph::svg_test {

/// Writes `text` to a fresh file in the temporary directory and returns its path.
inline std::filesystem::path write_svg(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("routegraph-svg-test-" + name + ".svg");
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// A root <svg> around `body`, no viewBox: root user units are the element coordinates.
inline std::string svg(const std::string& body, const std::string& root_attributes = "") {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" " + root_attributes + ">\n" + body +
         "\n</svg>\n";
}

inline ::testing::AssertionResult near(const model::Vec2& actual, const model::Vec2& expected, double tolerance = 1e-9) {
  if ((actual - expected).norm() <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << actual.x() << ", " << actual.y() << ") is not within " << tolerance
                                       << " of (" << expected.x() << ", " << expected.y() << ")";
}

}  // namespace routegraph::svg_test
