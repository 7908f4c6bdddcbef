#pragma once
// Writes small map_server maps (PGM + YAML) into a fresh temporary folder for the tests.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace routegraph::test {

/// A raster drawn in metres: starts all wall (value 0), carve() makes rectangles free (254).
class MapWriter {
 public:
  MapWriter(double width_m, double height_m, double resolution_m = 0.05)
      : resolution_(resolution_m),
        width_(static_cast<int>(width_m / resolution_m + 0.5)),
        height_(static_cast<int>(height_m / resolution_m + 0.5)),
        pixels_(static_cast<std::size_t>(width_) * height_, 0) {}

  /// Sets the cells whose centres lie in [x0, x1] x [y0, y1] (metres, y up) to `value`.
  MapWriter& carve(double x0, double y0, double x1, double y1, unsigned char value = 254) {
    for (int row = 0; row < height_; ++row)
      for (int column = 0; column < width_; ++column) {
        const double x = (column + 0.5) * resolution_, y = (row + 0.5) * resolution_;
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
          pixels_[static_cast<std::size_t>(height_ - 1 - row) * width_ + column] = value;  // image rows top-down
      }
    return *this;
  }

  /// Writes NAME.pgm (P5) and NAME.yaml into a temporary folder; returns the YAML path.
  std::string write(const std::string& name, const std::string& extra_yaml = "") const {
    const auto folder = folder_for(name);
    {
      std::ofstream pgm(folder / (name + ".pgm"), std::ios::binary);
      pgm << "P5\n# test map\n" << width_ << " " << height_ << "\n255\n";
      pgm.write(reinterpret_cast<const char*>(pixels_.data()), static_cast<std::streamsize>(pixels_.size()));
    }
    return write_yaml(folder, name, "image: " + name + ".pgm\nresolution: " + std::to_string(resolution_) +
                                        "\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                                        extra_yaml);
  }

  /// A fresh folder under the temp directory for one test's files.
  static std::filesystem::path folder_for(const std::string& name) {
    const auto folder = std::filesystem::temp_directory_path() /
                        ("routegraph-occupancy-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                         "-" + name);
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
  }

  static std::string write_yaml(const std::filesystem::path& folder, const std::string& name, const std::string& text) {
    const auto path = folder / (name + ".yaml");
    std::ofstream(path) << text;
    return path.string();
  }

 private:
  double resolution_;
  int width_, height_;
  std::vector<unsigned char> pixels_;
};

}  // namespace routegraph::test
