#!/usr/bin/env bash
# The main job: validate, summarise and picture the bundled graphs, localize a simulated drive,
# import a real building from ../shared/data and localize its recorded drive; write a report.
# Usage: scripts/main-job.sh [OUT_DIR]   (needs a built ./build/editor-cli/routegraph)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
rg=${ROUTEGRAPH_BIN:-build/editor-cli/routegraph}
data=${ROUTEGRAPH_SHARED_DATA:-../shared/data}
mkdir -p "$out"
report="$out/report.md"
tmp_report=$(mktemp "$out/.report.XXXXXX")
trap 'rm -f "$tmp_report"' EXIT
{
  echo "# RouteGraph main job — $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo
  for graph in graphs/*.rgx; do
    name=$(basename "$graph" .rgx)
    echo "## $name"
    echo
    "$rg" --quiet info "$graph" --json > "$out/$name.info.json"
    "$rg" --quiet validate "$graph" --json > "$out/$name.validation.json" || {
      echo "validation of $graph found errors" >&2; exit 1; }
    "$rg" --quiet export svg "$graph" -o "$out/$name.svg" --junction-angles
    echo '```'
    "$rg" info "$graph"
    "$rg" validate "$graph" | tail -n 3
    echo '```'
    echo
    echo "Picture: [$name.svg]($name.svg); validation: [$name.validation.json]($name.validation.json)"
    echo
  done
  echo "## Localizing a simulated drive on the campus"
  echo
  echo "A 1.5 km random walk with odometry error (seed 3), localized from a uniform belief:"
  echo
  "$rg" --quiet simulate graphs/campus.rgx --random-walk 1500 --seed 3 \
        -o "$out/campus-drive.log" --truth "$out/campus-drive.truth.csv"
  echo '```'
  "$rg" localize graphs/campus.rgx "$out/campus-drive.log" -o "$out/campus-drive.trace.csv" \
        --svg "$out/campus-drive.svg" --every 10
  echo '```'
  echo
  echo "Trace: [campus-drive.trace.csv](campus-drive.trace.csv); picture: [campus-drive.svg](campus-drive.svg)"
  echo
  drives=$data/drives
  if [ -f "$drives/csail-corrected.log.gz" ] && [ -f "$drives/mit-csail.clf" ]; then
    echo "## A real building: MIT CSAIL"
    echo
    echo "Graph imported from the corrected trajectory, validated, then the robot's recorded raw"
    echo "odometry (mit-csail.clf) localized on it and scored against the corrected poses. This is a"
    echo "baseline, not evidence: the graph comes from the same recording as the drive. The graph a"
    echo "user would have follows below."
    echo
    echo '```'
    "$rg" import trajectory "$drives/csail-corrected.log.gz" -o "$out/csail-imported.rgx" --name csail | tail -n 4
    "$rg" validate "$out/csail-imported.rgx" | tail -n 2
    "$rg" localizability "$out/csail-imported.rgx" --svg "$out/csail-localizability.svg" --top 0 | tail -n 4
    "$rg" check "$out/csail-imported.rgx" "$drives/mit-csail.clf" --truth "$drives/csail-corrected.log.gz" \
          --pair scans --json "$out/csail-check.json" --svg "$out/csail-error.svg" --map-svg "$out/csail-map.svg" || true
    echo '```'
    echo
    echo "Results: [csail-check.json](csail-check.json); error over time: [csail-error.svg](csail-error.svg);"
    echo "map: [csail-map.svg](csail-map.svg); where the graph alone is ambiguous:"
    echo "[csail-localizability.svg](csail-localizability.svg)."
    echo
    if [ -f graphs/csail-authored.rgx ]; then
      echo "The same drive on a graph drawn by hand over the building's map (graphs/csail-authored.rgx,"
      echo "graphs/README.md), as a user would have it:"
      echo
      echo '```'
      "$rg" check graphs/csail-authored.rgx "$drives/mit-csail.clf" --truth "$drives/csail-corrected.log.gz" \
            --pair scans --json "$out/csail-authored-check.json" --svg "$out/csail-authored-error.svg" || true
      echo '```'
      echo
      echo "Results: [csail-authored-check.json](csail-authored-check.json); error over time:"
      echo "[csail-authored-error.svg](csail-authored-error.svg). docs/evaluation.md has all buildings and graph origins."
      echo
    fi
  fi
  if [ -f "$data/maps/gdc-2.yaml" ]; then
    echo "## A floor plan: the GDC floor's occupancy-grid map"
    echo
    echo "SLAM map (ROS map_server) -> free space -> medial axis -> corridors with widths, with the"
    echo "importer's quality report (docs/importers.md):"
    echo
    echo '```'
    "$rg" import occupancy "$data/maps/gdc-2.yaml" -o "$out/gdc-2.rgx" --svg "$out/gdc-2.svg" \
          --report-json "$out/gdc-2.import.json" --force | grep -E '^(nodes|corridors|total length|validation|quality):'
    echo '```'
    echo
    echo "Picture: [gdc-2.svg](gdc-2.svg); report: [gdc-2.import.json](gdc-2.import.json)"
    echo
  fi
  if [ -f "$data/osm/pickle-research-campus.osm" ]; then
    echo "## A campus: OpenStreetMap paths, geo-referenced"
    echo
    echo '```'
    "$rg" --quiet import osm "$data/osm/pickle-research-campus.osm" -o "$out/campus-osm.geojson" --tags highway \
          --svg "$out/campus-osm.svg" --force
    "$rg" info "$out/campus-osm.geojson" | head -n 5
    echo '```'
    echo
    echo "Graph (GeoJSON, WGS84): [campus-osm.geojson](campus-osm.geojson); picture: [campus-osm.svg](campus-osm.svg)"
    echo
  fi
} > "$tmp_report"
mv "$tmp_report" "$report"
trap - EXIT
echo "wrote $report"
