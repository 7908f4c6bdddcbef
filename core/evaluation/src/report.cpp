#include "routegraph/evaluation/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::evaluation {
namespace {

bool starts_with_truth_header(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string first;
  if (!in || !std::getline(in, first)) return false;
  if (!first.empty() && first.back() == '\r') first.pop_back();
  return first.rfind("t,x,y,theta", 0) == 0;
}

drives::Drive read_truth_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  drives::Drive truth;
  truth.source = path.string();
  std::string line;
  std::getline(in, line);  // header
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream fields(line);
    double values[4];
    for (double& v : values) {
      std::string field;
      if (!std::getline(fields, field, ',')) throw InputError(path.string(), number, "", "expected t,x,y,theta");
      char* end = nullptr;
      v = std::strtod(field.c_str(), &end);
      if (field.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(path.string(), number, "", "'" + field + "' is not a finite number");
    }
    if (!truth.samples.empty() && values[0] < truth.samples.back().t)
      throw InputError(path.string(), number, "", "time goes backwards");
    truth.samples.push_back({values[0], values[1], values[2], values[3], std::nullopt, std::nullopt});
  }
  if (truth.samples.empty()) throw InputError(path.string(), "no truth rows after the header");
  return truth;
}

struct Turn {
  double t;
  model::Vec2 where;
};

}  // namespace

drives::Drive read_truth(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string(), "no such file");
  if (starts_with_truth_header(path)) return read_truth_csv(path);
  return drives::read_drive(path);
}

CornerAccuracy corner_accuracy(const model::Topology& topology, const Evaluation& evaluation,
                               const std::vector<double>& corner_times, const CornerAccuracyOptions& options) {
  std::vector<Turn> turns;
  model::DirectedIndex previous = model::kNone;
  for (const RowScore& row : evaluation.rows) {
    const model::DirectedIndex c = row.truth_corridor;
    if (c == model::kNone) continue;
    if (previous != model::kNone && c != previous) {
      const auto& from = topology.corridor(previous);
      const auto& to = topology.corridor(c);
      if (from.reverse == c) {
        turns.push_back({row.t, {row.truth.x, row.truth.y}});
      } else if (std::abs(model::rad_to_deg(model::wrap_angle(to.start_heading - from.end_heading))) >= options.min_turn_deg) {
        turns.push_back({row.t, topology.node_position(to.from)});
      }
    }
    previous = c;
  }
  CornerAccuracy result;
  result.turns = turns.size();
  if (evaluation.rows.empty()) return result;
  const double first_t = evaluation.rows.front().t, last_t = evaluation.rows.back().t;
  std::vector<bool> used(turns.size(), false);
  for (double t : corner_times) {
    if (t < first_t || t > last_t) continue;
    ++result.corners;
    const auto at = std::lower_bound(evaluation.rows.begin(), evaluation.rows.end(), t,
                                     [](const RowScore& r, double value) { return r.t < value; });
    const RowScore& row = at == evaluation.rows.end() ? evaluation.rows.back() : *at;
    const model::Vec2 truth(row.truth.x, row.truth.y);
    for (std::size_t k = 0; k < turns.size(); ++k) {
      if (used[k] || (turns[k].where - truth).norm() > options.match_radius_m) continue;
      used[k] = true;
      ++result.matched;
      break;
    }
  }
  result.precision = result.corners ? static_cast<double>(result.matched) / result.corners : 1.0;
  result.recall = result.turns ? static_cast<double>(result.matched) / result.turns : 1.0;
  return result;
}

namespace {

// The reliability diagram beside the error plot: per confidence bin (x) the share of right
// estimates (y) as a bar, the bin's lower bound (the calibration criterion) as a thin step line;
// bars of bins too small to judge are pale, failing ones red.
void add_reliability_panel(std::string& out, const Calibration& calibration, double left, double top, double width,
                           double height) {
  char buffer[320];
  const auto add = [&](const char* format, auto... values) {
    std::snprintf(buffer, sizeof buffer, format, values...);
    out += buffer;
  };
  const auto x_of = [&](double c) { return left + c * width; };
  const auto y_of = [&](double share) { return top + (1.0 - share) * height; };
  add("<g class=\"reliability\"><text x=\"%.1f\" y=\"%.1f\" font-size=\"12\">share right per confidence "
      "(%s)</text>\n",
      left, top - 12, calibration.calibrated ? "calibrated" : "NOT calibrated");
  add("<g stroke=\"#888\" stroke-width=\"1\"><line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/></g>\n",
      x_of(0), y_of(0), x_of(1), y_of(0), x_of(0), y_of(0), x_of(0), y_of(1));
  for (int k = 0; k <= 4; ++k) {
    add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%d %%</text>\n", x_of(0) - 4, y_of(k / 4.0) + 4, 25 * k);
    add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.2g</text>\n", x_of(k / 4.0), y_of(0) + 16, k / 4.0);
  }
  std::string bound;
  for (const CalibrationBin& bin : calibration.bins) {
    std::snprintf(buffer, sizeof buffer, "%.1f,%.1f %.1f,%.1f ", x_of(bin.lower), y_of(bin.lower), x_of(bin.upper),
                  y_of(bin.lower));
    bound += buffer;
    if (bin.samples == 0) continue;
    const char* fill = !bin.judged ? "#d0d0d0" : bin.failing ? "#d62728" : "#2ca02c";
    add("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"><title>confidence "
        "%.1f-%.1f: %zu of %zu right</title></rect>\n",
        x_of(bin.lower) + 1, y_of(bin.share_right), (bin.upper - bin.lower) * width - 2,
        bin.share_right * height, fill, bin.lower, bin.upper, bin.right, bin.samples);
  }
  out += "<polyline fill=\"none\" stroke=\"#333\" stroke-width=\"0.8\" points=\"" + bound + "\"/>\n";
  add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">confidence</text></g>\n", x_of(0.5), y_of(0) + 30);
}

}  // namespace

std::string deviation_svg(const Evaluation& evaluation, const std::string& title, double mark_t) {
  constexpr double kPanel = 300;  // the reliability diagram on the right
  constexpr double kWidth = 960 + kPanel, kHeight = 320, kLeft = 60, kRight = 20 + kPanel, kTop = 36, kBottom = 40;
  std::string out;
  char buffer[256];
  const auto add = [&](const char* format, auto... values) {
    std::snprintf(buffer, sizeof buffer, format, values...);
    out += buffer;
  };
  add("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" "
      "height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"12\">\n",
      kWidth, kHeight, kWidth, kHeight);
  add("<rect width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", kWidth, kHeight);
  std::string escaped;
  for (char c : title) escaped += c == '<' ? "&lt;" : c == '&' ? "&amp;" : c == '>' ? "&gt;" : std::string(1, c);
  out += "<text x=\"" + std::to_string(static_cast<int>(kLeft)) + "\" y=\"20\" font-size=\"14\">" + escaped + "</text>\n";
  if (evaluation.rows.empty()) return out + "</svg>\n";

  // The x axis is time, unless the timestamps are rounded (most rows share the previous one's,
  // as in the corrected Radish logs): then true metres driven.
  const bool by_distance = evaluation.timestamps_rounded;
  const auto axis = [&](const RowScore& r) { return by_distance ? r.true_distance_m : r.t; };
  if (by_distance && std::isfinite(mark_t)) {  // the mark moves to the first row at or after it
    const auto at = std::find_if(evaluation.rows.begin(), evaluation.rows.end(), [&](const RowScore& r) { return r.t >= mark_t; });
    mark_t = at == evaluation.rows.end() ? std::numeric_limits<double>::quiet_NaN() : at->true_distance_m;
  }
  const char* unit = by_distance ? "m" : "s";
  const double t0 = axis(evaluation.rows.front()), t1 = std::max(axis(evaluation.rows.back()), t0 + 1.0);
  std::vector<double> errors;
  for (const RowScore& r : evaluation.rows)
    if (r.localized && std::isfinite(r.along)) errors.push_back(std::hypot(r.along, r.across));
  double top = 10.0;
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    top = std::max(top, std::ceil(errors[errors.size() * 99 / 100] / 5.0) * 5.0);
  }
  const auto x_of = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * (kWidth - kLeft - kRight); };
  const auto y_of = [&](double e) { return kTop + (1.0 - std::min(e, top) / top) * (kHeight - kTop - kBottom); };
  // Axes and ticks.
  add("<g stroke=\"#888\" stroke-width=\"1\"><line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/></g>\n",
      kLeft, y_of(0), kWidth - kRight, y_of(0), kLeft, y_of(0), kLeft, y_of(top));
  for (int k = 0; k <= 4; ++k) {
    const double e = top * k / 4.0, t = t0 + (t1 - t0) * k / 4.0;
    add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.1f m</text>\n", kLeft - 6, y_of(e) + 4, e);
    add("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.0f %s</text>\n", x_of(t), kHeight - kBottom + 16, t - t0,
        unit);
  }
  // Error as runs of one class: grey = not localized (drawn at 0), green = right, red = wrong.
  const auto klass = [](const RowScore& r) { return !r.localized ? 0 : r.right ? 1 : 2; };
  const char* colours[] = {"#bbbbbb", "#2ca02c", "#d62728"};
  std::size_t i = 0;
  while (i < evaluation.rows.size()) {
    const int k = klass(evaluation.rows[i]);
    std::string points;
    std::size_t j = i;
    for (; j < evaluation.rows.size() && klass(evaluation.rows[j]) == k; ++j) {
      const RowScore& r = evaluation.rows[j];
      const double e = k == 0 || !std::isfinite(r.along) ? 0.0 : std::hypot(r.along, r.across);
      std::snprintf(buffer, sizeof buffer, "%.1f,%.1f ", x_of(axis(r)), y_of(e));
      points += buffer;
    }
    if (j < evaluation.rows.size()) {  // join to the next run
      std::snprintf(buffer, sizeof buffer, "%.1f,%.1f", x_of(axis(evaluation.rows[j])), y_of(0));
      if (k == 0) points += buffer;
    }
    out += std::string("<polyline fill=\"none\" stroke=\"") + colours[k] + "\" stroke-width=\"" +
           (k == 0 ? "3" : "1.5") + "\" points=\"" + points + "\"/>\n";
    i = j;
  }
  if (std::isfinite(mark_t) && mark_t >= t0 && mark_t <= t1)
    add("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#1f77b4\" stroke-dasharray=\"6 4\"/>\n",
        x_of(mark_t), y_of(top), x_of(mark_t), y_of(0));
  add("<g font-size=\"11\"><text x=\"%.0f\" y=\"20\" fill=\"#2ca02c\">right</text><text x=\"%.0f\" y=\"20\" "
      "fill=\"#d62728\">confident but wrong</text><text x=\"%.0f\" y=\"20\" fill=\"#999\">not localized</text></g>\n",
      kWidth - kPanel - 330, kWidth - kPanel - 280, kWidth - kPanel - 150);
  add_reliability_panel(out, calibration(evaluation), kWidth - kPanel + 50, kTop + 10, kPanel - 80,
                        kHeight - kTop - kBottom - 20);
  out += "</svg>\n";
  return out;
}

}  // namespace routegraph::evaluation

namespace routegraph::evaluation {

std::string rows_csv(const model::Topology& topology, const localization::Trace& trace, const Evaluation& evaluation) {
  std::string out =
      "t,true_x,true_y,true_corridor_from,true_corridor_to,x,y,corridor_from,corridor_to,offset,confidence,localized,"
      "right,error_m,along_m,across_m,true_distance_m,estimate_right\n";
  const auto corridor = [&](model::DirectedIndex d) {
    if (d == model::kNone) return std::string(",");
    const model::DirectedCorridor& c = topology.corridor(d);
    return localization::csv_field(topology.node_id(c.from)) + "," + localization::csv_field(topology.node_id(c.to));
  };
  const auto number = [](double v, const char* format) {
    if (!std::isfinite(v)) return std::string();
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return std::string(buffer);
  };
  for (const RowScore& row : evaluation.rows) {
    const auto& estimate = trace.rows.at(row.row).estimate;
    out += number(row.t, "%.3f") + "," + number(row.truth.x, "%.3f") + "," + number(row.truth.y, "%.3f") + "," +
           corridor(row.truth_corridor) + ",";
    if (estimate) {
      const double error = std::hypot(estimate->position.x() - row.truth.x, estimate->position.y() - row.truth.y);
      out += number(estimate->position.x(), "%.3f") + "," + number(estimate->position.y(), "%.3f") + "," +
             corridor(estimate->corridor) + "," + number(estimate->offset, "%.3f") + "," +
             number(estimate->confidence, "%.4f") + "," + (row.localized ? "1," : "0,") + (row.right ? "1," : "0,") +
             number(error, "%.3f") + ",";
    } else {
      out += ",,,,,0.0000,0,0,,";
    }
    out += number(row.along, "%.3f") + "," + number(row.across, "%.3f") + "," + number(row.true_distance_m, "%.3f") +
           (row.estimate_right ? ",1\n" : ",0\n");
  }
  return out;
}

}  // namespace routegraph::evaluation
