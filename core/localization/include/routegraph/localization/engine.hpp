#pragma once
// The three engines behind one streaming interface, chosen by name: what `localize`, `check`
// and `assist` run (`--engine`). RouteLoc's corner matching (localizer.hpp), the path-shape
// particle filter (shape_localizer.hpp), or both checking each other (cross_check.hpp).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/localization/cross_check.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/localization/shape_localizer.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::localization {

/// "routeloc", "shape", "crosscheck" (engine_name and parse_engine; parse_engine gives nullopt
/// for any other text).
enum class Engine { routeloc, shape, crosscheck };
std::optional<Engine> parse_engine(const std::string& text);
const char* engine_name(Engine engine);

/// One of the engines with its default options, except `confident` (in [0, 1]: the confidence
/// at or above which an estimate counts as localized). Streaming use like RouteLocalizer: add()
/// samples in time order, estimate() at any time. The topology must outlive it; the
/// constructor throws what the engine's does (ContractError on an unusable topology).
class EngineLocalizer {
 public:
  EngineLocalizer(Engine engine, const model::Topology& topology, double confident = 0.5);

  void add(const drives::Sample& sample);
  std::optional<Estimate> estimate() const;
  /// Up to k estimates at distinct places, best first (the engine's alternatives()).
  std::vector<Estimate> alternatives(std::size_t k) const;
  /// The corners of the drive (the trace's corners).
  const RouteGeneralizer& generalizer() const;
  Engine engine() const { return engine_; }
  double confident() const { return confident_; }

 private:
  Engine engine_;
  double confident_;
  std::variant<std::unique_ptr<RouteLocalizer>, std::unique_ptr<ShapeLocalizer>, std::unique_ptr<CrossCheckLocalizer>>
      localizer_;
};

}  // namespace routegraph::localization
