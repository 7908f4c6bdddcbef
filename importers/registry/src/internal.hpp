#pragma once
// The importers of registry.cpp's list, one factory each (lines.cpp, occupancy.cpp,
// trajectory.cpp), and the option helpers they share.
#include <string>

#include "routegraph/importers/registry/registry.hpp"

namespace routegraph::importers::detail {

Importer trajectory_importer();
Importer osm_importer();
Importer geojson_importer();
Importer svg_importer();
Importer indoorgml_importer();
Importer occupancy_importer();
Importer walls_importer();
Importer nav2_importer();  // interop_kinds.cpp
Importer rmf_importer();

/// Option helpers: a typed option bound to a member reached by `at`.
template <typename At>
OptionSpec typed(std::string name, std::string value_name, std::string help, At at) {
  OptionSpec spec;
  spec.name = std::move(name);
  spec.value_name = std::move(value_name);
  spec.help = std::move(help);
  spec.target = [at](ImportOptions& o) -> OptionTarget { return at(o); };
  return spec;
}
/// A >= 0 number.
template <typename At>
OptionSpec non_negative(std::string name, std::string value_name, std::string help, At at) {
  OptionSpec spec = typed(std::move(name), std::move(value_name), std::move(help), at);
  spec.min = 0.0;
  return spec;
}
/// A > 0 number.
template <typename At>
OptionSpec positive(std::string name, std::string value_name, std::string help, At at) {
  OptionSpec spec = typed(std::move(name), std::move(value_name), std::move(help), at);
  spec.positive = true;
  return spec;
}
/// The shortest text that reads back as `value` ("0.5", "20").
std::string shortest(double value);
/// --origin LAT,LON (extra_yaw false) or LAT,LON[,YAW_DEG].
OptionSpec origin_option(bool with_yaw, std::string help);

}  // namespace routegraph::importers::detail
