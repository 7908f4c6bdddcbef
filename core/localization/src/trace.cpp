#include "routegraph/localization/trace.hpp"

#include <cmath>
#include <cstdio>

#include "routegraph/error.hpp"

namespace routegraph::localization {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

namespace {
template <typename Localizer>
Trace run_drive(Localizer& localizer, double confident, const drives::Drive& drive, std::size_t every,
                const std::function<void(std::size_t)>& progress) {
  if (every == 0) throw ContractError("localize_drive: every must be at least 1");
  if (drive.samples.empty()) throw ContractError("localize_drive: the drive has no samples");
  Trace trace;
  double odometer = 0.0;
  for (std::size_t i = 0; i < drive.samples.size(); ++i) {
    const drives::Sample& sample = drive.samples[i];
    if (i > 0) odometer += std::hypot(sample.x - drive.samples[i - 1].x, sample.y - drive.samples[i - 1].y);
    localizer.add(sample);
    const bool keep = i % every == 0;
    if (!keep && trace.first_localized) continue;
    TraceRow row{i, sample.t, odometer, localizer.estimate(), false};
    row.localized = row.estimate && row.estimate->confidence >= confident;
    if (!keep && !row.localized) continue;
    if (row.localized && !trace.first_localized) trace.first_localized = trace.rows.size();
    trace.rows.push_back(std::move(row));
    if (progress && i % 1000 == 0) progress(i);
  }
  trace.samples = drive.samples.size();
  trace.corners = localizer.generalizer().corners().size();
  for (const Corner& corner : localizer.generalizer().corners())
    if (!corner.first) trace.corner_times.push_back(corner.t);
  trace.seconds = drive.samples.back().t - drive.samples.front().t;
  trace.driven_m = odometer;
  return trace;
}
}  // namespace

Trace localize_drive(const model::Topology& topology, const drives::Drive& drive, const LocalizerOptions& options,
                     std::size_t every, const std::function<void(std::size_t)>& progress) {
  if (drive.samples.empty()) throw ContractError("localize_drive: the drive has no samples");
  RouteLocalizer localizer(topology, options);
  return run_drive(localizer, options.confident, drive, every, progress);
}

Trace localize_drive(const model::Topology& topology, const drives::Drive& drive, Engine engine, double confident,
                     std::size_t every, const std::function<void(std::size_t)>& progress) {
  if (drive.samples.empty()) throw ContractError("localize_drive: the drive has no samples");
  EngineLocalizer localizer(engine, topology, confident);
  return run_drive(localizer, confident, drive, every, progress);
}

std::string trace_csv(const model::Topology& topology, const Trace& trace) {
  std::string out = "t,x,y,corridor_from,corridor_to,offset,confidence\n";
  char buffer[160];
  for (const TraceRow& row : trace.rows) {
    std::snprintf(buffer, sizeof buffer, "%.3f,", row.t);
    out += buffer;
    if (row.estimate) {
      std::snprintf(buffer, sizeof buffer, "%.3f,%.3f,", row.estimate->position.x(), row.estimate->position.y());
      out += buffer;
    } else {
      out += ",,";
    }
    if (row.localized) {
      const model::DirectedCorridor& c = topology.corridor(row.estimate->corridor);
      out += csv_field(topology.node_id(c.from)) + "," + csv_field(topology.node_id(c.to)) + ",";
      std::snprintf(buffer, sizeof buffer, "%.3f,", row.estimate->offset);
      out += buffer;
    } else {
      out += ",,,";
    }
    std::snprintf(buffer, sizeof buffer, "%.4f\n", row.estimate ? row.estimate->confidence : 0.0);
    out += buffer;
  }
  return out;
}

}  // namespace routegraph::localization
