#pragma once
// Shared by `localize --stream` and `assist --stream`: drive lines read as they arrive, and an
// estimate as one JSON object.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/localization/engine.hpp"
#include "routegraph/localization/localizer.hpp"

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

/// `--engine crosscheck|routeloc|shape` for localize, check and assist; the help text names
/// the default (`engine` as given, crosscheck for all three).
void add_engine_option(CLI::App& sub, std::string& engine);

/// The engine named by `--engine` (add_engine_option checked the name; ContractError if not one).
localization::Engine engine_named(const std::string& name);

/// Writes one JSON line and flushes it.
void print_json_line(const Json& json);

}  // namespace routegraph::cli
