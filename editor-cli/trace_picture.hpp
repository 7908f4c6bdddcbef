#pragma once
// The localized estimate drawn over a graph (routegraph localize --svg, check --map-svg).
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/trace.hpp"

namespace routegraph::cli {

/// An empty overlay for the localized estimate (red).
io::SvgOverlay estimate_overlay();

/// Appends a trace row to the estimate overlay: its position when localized, a gap when not,
/// and a gap before a jump of more than 10 m (the belief moved elsewhere: no line across the map).
void add_estimate(io::SvgOverlay& overlay, const localization::TraceRow& row);

}  // namespace routegraph::cli
