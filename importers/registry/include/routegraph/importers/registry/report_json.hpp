#pragma once
// Import reports as JSON data: one to_json per report type, keys in report order (the keys are
// the public contract of `routegraph import --report-json`, docs/man/routegraph-import.md).
#include "routegraph/importers/geojson/geojson_lines.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"
#include "routegraph/importers/registry/registry.hpp"

namespace routegraph::importers {

/// lines_in, lines_used, crossings, snapped_ends, consolidated, bends, fragments_dropped,
/// nodes_in_smaller_components, lines_dropped (reason -> count), dropped ([{id, reason}]).
ReportJson to_json(const BuildReport& report);
/// nodes_read, ways_read, ways_kept, ways_dropped (reason -> count), relations_skipped,
/// missing_node_refs, widths_ignored (tag_filter is the import's, see the osm importer).
ReportJson to_json(const OsmReport& report);
/// features, lines, skipped (geometry type -> count), widths_ignored.
ReportJson to_json(const GeojsonLinesReport& report);
/// lines, scale_m_per_unit, scale_from, rotation_deg.
ReportJson to_json(const SvgLines& lines);
/// states, transitions, merged_reverse, lines, level_heights_m.
ReportJson to_json(const IndoorGmlLines& lines);
/// indoorgml (as authored): states, transitions, merged_reverse, isolated_states,
/// vertical_links, crossings (made by --node-crossings), levels [ids], level_heights_m.
ReportJson to_json(const IndoorGmlGraph& graph);
/// free_cells ... corridor_lines (the stats), then quality {free_share, ..., passed}.
ReportJson to_json(const OccupancyImport& result);
/// scale_m_per_unit, scale_from, boundary, boundary_from, boundaries, walls, obstacles,
/// ignored, plan_width_m, plan_height_m.
ReportJson to_json(const WallPlanReport& report);
/// samples, legs, corners, dropped_nodes, measured_widths (corner_finder, merge_radius_m and
/// skipped_lines are the import's, see the trajectory importer).
ReportJson to_json(const TrajectoryReport& report);
/// [{stage, nodes_before, nodes_after, corridors_before, corridors_after}], in pipeline order.
ReportJson to_json(const std::vector<StageRecord>& records);

}  // namespace routegraph::importers
