#include "routegraph/importers/registry/report_json.hpp"

#include <map>

namespace routegraph::importers {
namespace {

ReportJson counts_json(const std::map<std::string, std::size_t>& counts) {
  ReportJson json = ReportJson::object();
  for (const auto& [reason, count] : counts) json[reason] = count;
  return json;
}

}  // namespace

ReportJson to_json(const BuildReport& report) {
  ReportJson dropped = ReportJson::array();
  std::map<std::string, std::size_t> by_reason;
  for (const auto& d : report.dropped) {
    dropped.push_back({{"id", d.id}, {"reason", d.reason}});
    ++by_reason[d.reason];
  }
  ReportJson r = ReportJson::object();
  r["lines_in"] = report.lines_in;
  r["lines_used"] = report.lines_used;
  r["crossings"] = report.crossings;
  r["snapped_ends"] = report.snapped_ends;
  r["consolidated"] = report.consolidated;
  r["bends"] = report.bends;
  r["fragments_dropped"] = report.fragments_dropped;
  r["nodes_in_smaller_components"] = report.nodes_in_smaller_components;
  r["lines_dropped"] = counts_json(by_reason);
  r["dropped"] = dropped;  // every line by id
  return r;
}

ReportJson to_json(const OsmReport& r) {
  return {{"nodes_read", r.nodes_read},
          {"ways_read", r.ways_read},
          {"ways_kept", r.ways_kept},
          {"ways_dropped", counts_json(r.ways_dropped)},
          {"relations_skipped", r.relations_skipped},
          {"missing_node_refs", r.missing_node_refs},
          {"widths_ignored", r.widths_ignored}};
}

ReportJson to_json(const GeojsonLinesReport& r) {
  return {{"features", r.features}, {"lines", r.lines}, {"skipped", counts_json(r.skipped)},
          {"widths_ignored", r.widths_ignored}};
}

ReportJson to_json(const SvgLines& svg) {
  return {{"lines", svg.lines.size()}, {"scale_m_per_unit", svg.scale_m_per_unit}, {"scale_from", svg.scale_from},
          {"rotation_deg", svg.rotation_deg}};
}

ReportJson to_json(const IndoorGmlLines& gml) {
  return {{"states", gml.states}, {"transitions", gml.transitions}, {"merged_reverse", gml.merged_reverse},
          {"lines", gml.lines.size()}, {"level_heights_m", gml.level_heights}};
}

ReportJson to_json(const IndoorGmlGraph& gml) {
  ReportJson levels = ReportJson::array();
  for (const model::Level& level : gml.graph.levels) levels.push_back(level.id);
  return {{"states", gml.states},
          {"transitions", gml.transitions},
          {"merged_reverse", gml.merged_reverse},
          {"isolated_states", gml.isolated_states},
          {"vertical_links", gml.vertical_links},
          {"crossings", gml.crossings},
          {"levels", levels},
          {"level_heights_m", gml.level_heights}};
}

ReportJson to_json(const OccupancyImport& result) {
  const auto& s = result.stats;
  const auto& q = result.quality;
  ReportJson r = ReportJson::object();
  r["free_cells"] = s.free_cells;
  r["occupied_cells"] = s.occupied_cells;
  r["unknown_cells"] = s.unknown_cells;
  r["speckle_removed"] = s.speckle_free_components;
  r["obstacle_islands_filled"] = s.obstacle_islands_filled;
  r["eroded_cells"] = s.eroded_cells;
  r["free_space_rings"] = s.rings;
  r["skeleton_edges"] = s.skeleton_edges;
  r["spurs_pruned"] = s.spurs_pruned;
  r["junctions_merged"] = s.junctions_merged;
  r["widths_capped"] = s.widths_capped;
  r["rooms_collapsed"] = s.rooms_collapsed;
  r["corridor_lines"] = s.corridor_lines;
  r["quality"] = ReportJson{{"free_share", q.free_share},
                            {"worst_free_share", q.worst_free_share},
                            {"worst_free_corridor", q.worst_free_corridor},
                            {"width_consistent_share", q.width_consistent_share},
                            {"band_free_share", q.band_free_share},
                            {"components", q.components},
                            {"coverage", q.coverage},
                            {"passed", q.passed}};
  return r;
}

ReportJson to_json(const WallPlanReport& p) {
  return {{"scale_m_per_unit", p.scale_m_per_unit}, {"scale_from", p.scale_from},
          {"boundary", p.boundary},                 {"boundary_from", p.boundary_from},
          {"boundaries", p.boundaries},             {"walls", p.walls},
          {"obstacles", p.obstacles},               {"ignored", p.ignored},
          {"plan_width_m", p.width_m},              {"plan_height_m", p.height_m}};
}

ReportJson to_json(const TrajectoryReport& r) {
  return {{"samples", r.samples},
          {"legs", r.legs},
          {"corners", r.corners},
          {"dropped_nodes", r.dropped_nodes},
          {"measured_widths", r.measured_widths}};
}

ReportJson to_json(const std::vector<StageRecord>& records) {
  ReportJson json = ReportJson::array();
  for (const StageRecord& r : records)
    json.push_back({{"stage", r.name},
                    {"nodes_before", r.nodes_before},
                    {"nodes_after", r.nodes_after},
                    {"corridors_before", r.corridors_before},
                    {"corridors_after", r.corridors_after}});
  return json;
}

}  // namespace routegraph::importers
