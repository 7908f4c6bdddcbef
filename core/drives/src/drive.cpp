#include "routegraph/drives/drive.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <ostream>

#include "routegraph/error.hpp"

namespace routegraph::drives {
namespace {

/// Shortest text that reads back as the same double.
void put_number(std::ostream& out, double value) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, end - buffer);
}

/// The sample's pose "x<sep>y<sep>theta", each in shortest round-trip form.
void put_pose(std::ostream& out, const Sample& s, char separator) {
  put_number(out, s.x);
  out << separator;
  put_number(out, s.y);
  out << separator;
  put_number(out, s.theta);
}

}  // namespace

double path_length(std::span<const Sample> samples) {
  double length = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i)
    length += std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
  return length;
}

double Drive::driven_distance() const { return path_length(samples); }

std::size_t Drive::samples_with_both_ranges() const {
  std::size_t count = 0;
  for (const Sample& s : samples) count += (s.left && s.right) ? 1 : 0;
  return count;
}

void write_csv(const Drive& drive, std::ostream& out) {
  out << "t,x,y,theta,left,right\n";
  for (const Sample& s : drive.samples) {
    put_number(out, s.t);
    out << ',';
    put_pose(out, s, ',');
    out << ',';
    if (s.left) put_number(out, *s.left);
    out << ',';
    if (s.right) put_number(out, *s.right);
    out << '\n';
  }
  if (!out) throw Error("write_csv: cannot write the drive " + drive.source);
}

void write_csv(const Drive& drive, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("write_csv: cannot open " + path.string() + " for writing");
  write_csv(drive, out);
  out.flush();
  if (!out) throw Error("write_csv: cannot write " + path.string());
}



void write_carmen(const Drive& drive, std::ostream& out, int beams, double max_range_m) {
  if (beams < 3 || beams % 2 == 0) throw ContractError("write_carmen: beams must be odd and at least 3");
  if (!(max_range_m > 0.0)) throw ContractError("write_carmen: max_range_m must be positive");
  out << "# CARMEN log written by routegraph from " << drive.source << "\n";
  out << "PARAM robot_front_laser_max ";
  put_number(out, max_range_m);
  out << " nohost 0\n";
  char range[32];
  for (const Sample& s : drive.samples) {
    out << "FLASER " << beams;
    for (int b = 0; b < beams; ++b) {
      // Angle from -90 (right) to +90 degrees (left); walls parallel to the heading.
      const double angle = -std::numbers::pi / 2.0 + std::numbers::pi * b / (beams - 1);
      const std::optional<double>& side = angle < 0.0 ? s.right : s.left;
      double r = max_range_m;
      if (side && std::abs(std::sin(angle)) > 1e-9) r = std::min(max_range_m, *side / std::abs(std::sin(angle)));
      std::snprintf(range, sizeof range, " %.3f", r);
      out << range;
    }
    for (int twice = 0; twice < 2; ++twice) {  // laser pose, then odometry pose: the same here
      out << ' ';
      put_pose(out, s, ' ');
    }
    out << ' ';
    put_number(out, s.t);
    out << " routegraph ";
    put_number(out, s.t);
    out << '\n';
  }
  if (!out) throw Error("write_carmen: cannot write the drive " + drive.source);
}

}  // namespace routegraph::drives
