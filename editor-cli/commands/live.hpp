#pragma once
// Shared by `localize --stream` and `assist --stream`: drive lines read as they arrive, and an
// estimate as one JSON object.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/localization/trace.hpp"

namespace routegraph::cli {

/// Reads DRIVE ("-": standard input; else a file, gzip allowed) line by line through
/// drives::IncrementalReader and calls on_sample for each sample as soon as it is complete.
/// Throws InputError for a malformed line (unless options.skip_bad_lines) or an input without
/// samples.
void stream_drive(const std::string& drive, const drives::ReadOptions& options,
                  const std::function<void(const drives::Sample&)>& on_sample);

/// Keys: corridor, from, to, offset_m, x, y, confidence, localized, node (the corridor end
/// nearest along it), node_distance_m, at_node (within 2 m), alternatives [{corridor, offset_m,
/// x, y, confidence}] (the best places, best first). Metres rounded to mm, confidence to 1e-4.
Json estimate_json(const model::Topology& topology, const localization::Estimate& estimate,
                   const std::vector<localization::Estimate>& alternatives, double confident);

/// `--engine crosscheck|routeloc|shape` for localize, check (default crosscheck) and assist
/// (default routeloc); the help text names crosscheck as the default.
void add_engine_option(CLI::App& sub, std::string& engine);

/// The engine named by `--engine`, fed one sample at a time (localize --stream, assist).
class LiveLocalizer {
 public:
  /// engine: "crosscheck", "routeloc" or "shape" (anything else: crosscheck); `confident` its
  /// threshold. The topology must outlive it.
  LiveLocalizer(const std::string& engine, double confident, const model::Topology& topology);
  void add(const drives::Sample& sample);
  std::optional<localization::Estimate> estimate() const;
  std::vector<localization::Estimate> alternatives(std::size_t k) const;

 private:
  std::variant<std::unique_ptr<localization::CrossCheckLocalizer>, std::unique_ptr<localization::RouteLocalizer>,
               std::unique_ptr<localization::ShapeLocalizer>>
      engine_;
};

/// Localizes `drive` with the named engine ("crosscheck", "routeloc" or "shape"), `confident` its threshold.
localization::Trace run_engine(const std::string& engine, double confident, const model::Topology& topology,
                               const drives::Drive& drive, std::size_t every,
                               const std::function<void(std::size_t)>& progress);

/// Writes one JSON line and flushes it.
void print_json_line(const Json& json);

}  // namespace routegraph::cli
