#include "routegraph/evaluation/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::evaluation {
namespace {

using model::Vec2;

constexpr double kDefaultWidthM = 2.0;

std::string seconds_span(double a, double b) {
  char text[96];
  std::snprintf(text, sizeof text, "t = [%.3f, %.3f] s", a, b);
  return text;
}

double direction_at(const model::DirectedCorridor& corridor, double offset) {
  const auto& line = corridor.polyline;
  double along = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 d = line[i + 1] - line[i];
    along += d.norm();
    if (along >= offset || i + 2 == line.size()) return std::atan2(d.y(), d.x());
  }
  return corridor.start_heading;
}

/// The shared scoring once every row has its truth (nullopt: outside the truth's time span).
Evaluation score(const model::Topology& topology, const localization::Trace& trace,
                 const std::vector<std::optional<TruthPose>>& truths, const EvaluationOptions& options) {
  Evaluation result;
  std::optional<Vec2> previous;
  double travelled = 0.0;
  for (std::size_t i = 0; i < trace.rows.size(); ++i) {
    if (!truths[i]) {
      ++result.unscored_rows;
      continue;
    }
    const localization::TraceRow& row = trace.rows[i];
    RowScore s;
    s.row = i;
    s.t = row.t;
    s.truth = *truths[i];
    const Vec2 true_position(s.truth.x, s.truth.y);
    if (previous) travelled += (true_position - *previous).norm();
    previous = true_position;
    s.true_distance_m = travelled;
    const auto on = truth_corridor(topology, s.truth, options);
    if (on) {
      s.truth_corridor = on->corridor;
      s.truth_offset = on->offset;
    }
    s.has_estimate = row.estimate.has_value();
    s.localized = row.localized && s.has_estimate;
    if (s.has_estimate) {
      const localization::Estimate& e = *row.estimate;
      const Vec2 error = e.position - true_position;
      double direction = s.truth.theta;
      if (on) direction = direction_at(topology.corridor(on->corridor), on->offset);
      else if (e.corridor < topology.corridors().size()) direction = direction_at(topology.corridor(e.corridor), e.offset);
      const Vec2 unit(std::cos(direction), std::sin(direction));
      s.along = error.dot(unit);
      s.across = unit.x() * error.y() - unit.y() * error.x();
      const bool same_corridor = on && e.corridor == on->corridor;
      s.estimate_right = same_corridor || error.norm() <= options.position_tolerance_m;
      s.right = s.localized && s.estimate_right;
      s.confidence = e.confidence;
    }
    result.rows.push_back(s);
  }
  if (result.rows.empty()) return result;

  const std::size_t n = result.rows.size();
  std::size_t right = 0, confident_wrong = 0;
  for (const RowScore& s : result.rows) {
    right += s.right ? 1 : 0;
    confident_wrong += s.localized && !s.right ? 1 : 0;
  }
  result.share_right = static_cast<double>(right) / n;
  result.share_confident_wrong = static_cast<double>(confident_wrong) / n;
  std::size_t repeated = 0;
  for (std::size_t k = 1; k < n; ++k) repeated += result.rows[k].t == result.rows[k - 1].t;
  result.timestamps_rounded = 2 * repeated > n;

  // Converged: the first right row from which every row within hold_m metres is right.
  // Scanning backwards, `wrong_after` is the true distance of the nearest wrong row after k.
  double wrong_after = std::numeric_limits<double>::infinity();
  for (std::size_t k = n; k-- > 0;) {
    const RowScore& s = result.rows[k];
    if (!s.right) {
      wrong_after = s.true_distance_m;
      continue;
    }
    if (wrong_after - s.true_distance_m >= options.hold_m) result.converged = k;
  }
  if (!result.converged) return result;
  const RowScore& first = result.rows.front();
  const RowScore& at = result.rows[*result.converged];
  if (!result.timestamps_rounded) result.time_to_converge_s = at.t - first.t;
  result.distance_to_converge_m = at.true_distance_m - first.true_distance_m;
  std::size_t right_after = 0;
  std::vector<double> along, across;
  for (std::size_t k = *result.converged; k < n; ++k) {
    const RowScore& s = result.rows[k];
    right_after += s.right ? 1 : 0;
    if (s.localized) {
      along.push_back(s.along);
      across.push_back(s.across);
    }
  }
  result.share_right_after = static_cast<double>(right_after) / (n - *result.converged);
  result.along = error_stats(along);
  result.across = error_stats(across);
  return result;
}

}  // namespace

std::vector<TruthPose> truth_poses(const drives::Drive& drive) {
  std::vector<TruthPose> poses;
  poses.reserve(drive.samples.size());
  for (const drives::Sample& s : drive.samples) poses.push_back({s.t, s.x, s.y, s.theta});
  return poses;
}

TruthPose truth_at(const drives::Drive& truth, double t) {
  const auto& samples = truth.samples;
  if (samples.empty()) throw ContractError("truth_at: the truth " + truth.source + " has no samples");
  if (!(t >= samples.front().t && t <= samples.back().t))
    throw ContractError("truth_at: t = " + std::to_string(t) + " s is outside the truth's " +
                        seconds_span(samples.front().t, samples.back().t));
  // First sample later than t; the one before it is at or before t.
  const auto after = std::upper_bound(samples.begin(), samples.end(), t,
                                      [](double value, const drives::Sample& s) { return value < s.t; });
  if (after == samples.end()) {
    const auto& s = samples.back();
    return {t, s.x, s.y, s.theta};
  }
  const drives::Sample& b = *after;
  const drives::Sample& a = *(after - 1);
  const double u = (t - a.t) / (b.t - a.t);
  return {t, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.theta + u * model::wrap_angle(b.theta - a.theta)};
}

std::optional<model::CorridorPoint> truth_corridor(const model::Topology& topology, const TruthPose& pose,
                                                   const EvaluationOptions& options) {
  const Vec2 p(pose.x, pose.y);
  std::optional<model::CorridorPoint> best;
  for (model::DirectedIndex c = 0; c < topology.corridors().size(); ++c) {
    const model::DirectedCorridor& corridor = topology.corridor(c);
    const model::PolylinePoint q = model::nearest_on_polyline(p, corridor.polyline);
    const double reach = corridor.width.value_or(kDefaultWidthM) / 2.0 + options.corridor_margin_m;
    if (q.distance > reach) continue;
    const Vec2 d = corridor.polyline[q.segment + 1] - corridor.polyline[q.segment];
    const double direction = std::atan2(d.y(), d.x());
    if (std::abs(model::wrap_angle(direction - pose.theta)) > model::deg_to_rad(options.heading_tolerance_deg)) continue;
    if (!best || q.distance < best->distance) best = model::CorridorPoint{c, q.offset, q.distance, q.point};
  }
  return best;
}

Calibration calibration(const Evaluation& evaluation, const CalibrationOptions& options) {
  if (options.bins == 0) throw ContractError("calibration: at least one confidence bin is needed");
  Calibration result;
  result.min_samples = options.min_samples;
  const double n = static_cast<double>(options.bins);
  for (std::size_t b = 0; b < options.bins; ++b) result.bins.push_back({b / n, (b + 1) / n, 0, 0});
  for (const RowScore& s : evaluation.rows) {
    if (!s.has_estimate) continue;
    const auto b = std::min(options.bins - 1, static_cast<std::size_t>(std::clamp(s.confidence, 0.0, 1.0) * n));
    ++result.bins[b].samples;
    result.bins[b].right += s.estimate_right ? 1 : 0;
  }
  for (CalibrationBin& bin : result.bins) {
    if (bin.samples == 0) continue;
    bin.share_right = static_cast<double>(bin.right) / static_cast<double>(bin.samples);
    bin.judged = bin.samples >= options.min_samples;
    bin.failing = bin.judged && bin.share_right < bin.lower;
    if (bin.failing) {
      result.calibrated = false;
      result.failing_bins.push_back(bin.lower);
    }
  }
  return result;
}

ErrorStats error_stats(std::span<const double> values) {
  std::vector<double> sorted;
  for (double v : values)
    if (!std::isnan(v)) sorted.push_back(std::abs(v));
  ErrorStats stats;
  stats.count = sorted.size();
  if (sorted.empty()) return stats;
  std::sort(sorted.begin(), sorted.end());
  const auto quantile = [&](double q) {
    const double rank = q * static_cast<double>(sorted.size() - 1);
    const auto low = static_cast<std::size_t>(std::floor(rank));
    const std::size_t high = std::min(low + 1, sorted.size() - 1);
    return sorted[low] + (rank - static_cast<double>(low)) * (sorted[high] - sorted[low]);
  };
  stats.median = quantile(0.5);
  stats.p95 = quantile(0.95);
  stats.max = sorted.back();
  return stats;
}

Evaluation evaluate(const model::Topology& topology, const localization::Trace& trace, const drives::Drive& truth,
                    const EvaluationOptions& options) {
  const auto& samples = truth.samples;
  if (samples.size() < 2 || !(samples.back().t > samples.front().t))
    throw ContractError("evaluate: the truth " + truth.source +
                        " spans no time (fewer than 2 samples or equal timestamps); pair it per sample instead");
  const double t0 = samples.front().t, t1 = samples.back().t;
  std::vector<std::optional<TruthPose>> truths(trace.rows.size());
  bool any = false;
  for (std::size_t i = 0; i < trace.rows.size(); ++i) {
    const double t = trace.rows[i].t;
    if (t < t0 - options.time_slack_s || t > t1 + options.time_slack_s) continue;
    TruthPose pose = truth_at(truth, std::clamp(t, t0, t1));
    pose.t = t;
    truths[i] = pose;
    any = true;
  }
  if (!any) {
    const std::string trace_span = trace.rows.empty() ? std::string("no rows")
                                                      : seconds_span(trace.rows.front().t, trace.rows.back().t);
    throw ContractError("evaluate: the truth " + truth.source + " (" + seconds_span(t0, t1) +
                        ") does not overlap the drive in time (trace " + trace_span + ")");
  }
  return score(topology, trace, truths, options);
}

Evaluation evaluate(const model::Topology& topology, const localization::Trace& trace,
                    std::span<const TruthPose> truth_per_sample, const EvaluationOptions& options) {
  if (truth_per_sample.size() != trace.samples)
    throw ContractError("evaluate: " + std::to_string(truth_per_sample.size()) + " true poses for a drive of " +
                        std::to_string(trace.samples) + " samples");
  std::vector<std::optional<TruthPose>> truths(trace.rows.size());
  for (std::size_t i = 0; i < trace.rows.size(); ++i) {
    const std::size_t sample = trace.rows[i].sample;
    if (sample >= truth_per_sample.size())
      throw ContractError("evaluate: trace row " + std::to_string(i) + " refers to sample " + std::to_string(sample) +
                          " beyond the truth");
    truths[i] = truth_per_sample[sample];
  }
  return score(topology, trace, truths, options);
}

}  // namespace routegraph::evaluation
