#pragma once
// Running the localizer over a whole recorded drive, and the trace it leaves: one row per
// odometry sample (or every N-th), as written by `routegraph localize`.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/localization/engine.hpp"
#include "routegraph/localization/localizer.hpp"

namespace routegraph::localization {

struct TraceRow {
  std::size_t sample = 0;            ///< index into the drive's samples
  double t = 0.0;                    ///< seconds, the sample's time
  double odometer_m = 0.0;           ///< metres driven (odometry) up to this sample
  std::optional<Estimate> estimate;  ///< best estimate, if the belief has any shape yet
  bool localized = false;            ///< estimate confidence >= LocalizerOptions::confident
};

struct Trace {
  std::vector<TraceRow> rows;
  std::size_t samples = 0;                        ///< samples fed
  std::size_t corners = 0;                        ///< corners the generalizer confirmed
  std::vector<double> corner_times;               ///< seconds: t of every confirmed corner after C_1
  std::optional<std::size_t> first_localized;     ///< index into rows of the first localized row
  double seconds = 0.0;                           ///< drive duration (last t - first t)
  double driven_m = 0.0;                          ///< odometry metres of the whole drive
};

/// Feeds every sample of `drive` to a fresh localizer; keeps every `every`-th row (>= 1) and
/// always the first localized one. `progress(done)` is called now and then. Throws
/// ContractError for every == 0 or an empty drive.
Trace localize_drive(const model::Topology& topology, const drives::Drive& drive, const LocalizerOptions& options,
                     std::size_t every = 1, const std::function<void(std::size_t)>& progress = {});

/// The same with the engine chosen by name (engine.hpp) and its default options but
/// `confident`: what `localize` and `check` run.
Trace localize_drive(const model::Topology& topology, const drives::Drive& drive, Engine engine, double confident,
                     std::size_t every = 1, const std::function<void(std::size_t)>& progress = {});

/// The trace as CSV: header `t,x,y,corridor_from,corridor_to,offset,confidence`; x, y in metres
/// in the graph's local frame (empty while there is no estimate); corridor_from/corridor_to
/// (node ids of the directed corridor) and offset (metres along it) empty while not localized;
/// confidence in [0, 1].
std::string trace_csv(const model::Topology& topology, const Trace& trace);

/// A CSV field as RFC 4180 wants it: as it is, or quoted (quotes doubled) when it holds a comma,
/// a quote or a line break (node ids may).
std::string csv_field(const std::string& text);

}  // namespace routegraph::localization
