#!/usr/bin/env bash
# The README's main job (scripts/main-job.sh) end to end: every section of the report is written
# and the pictures and JSON it links exist. Usage: main-job-test.sh ROUTEGRAPH OUT_DIR
set -euo pipefail
export ROUTEGRAPH_BIN=$1
out=$2
rm -rf "$out"
"$(dirname "$0")/../../scripts/main-job.sh" "$out" > /dev/null
report="$out/report.md"
fail() { echo "main job: $*" >&2; exit 1; }
[ -f "$report" ] || fail "no report.md"
for graph in campus office-floor csail; do
  [ -s "$out/$graph.svg" ] && [ -s "$out/$graph.validation.json" ] || fail "no picture or validation of $graph"
done
grep -q "## Localizing a simulated drive on the campus" "$report" || fail "no simulated drive section"
grep -q "^localized: " "$report" || fail "the simulated drive did not localize"
data=$(cd "$(dirname "$0")/../.." && cd "${ROUTEGRAPH_SHARED_DATA:-../shared/data}" 2>/dev/null && pwd || true)
if [ -n "$data" ] && [ -f "$data/drives/mit-csail.clf" ]; then
  grep -q "then right" "$report" || fail "the MIT CSAIL drive was not localized"
  [ -s "$out/csail-map.svg" ] && [ -s "$out/csail-check.json" ] || fail "no CSAIL check results"
fi
if [ -n "$data" ] && [ -f "$data/maps/gdc-2.yaml" ]; then
  grep -q "^quality: .*passed true" "$report" || fail "the GDC occupancy import did not pass its quality check"
  [ -s "$out/gdc-2.svg" ] || fail "no GDC picture"
fi
if [ -n "$data" ] && [ -f "$data/osm/pickle-research-campus.osm" ]; then
  grep -q '"type": *"FeatureCollection"' "$out/campus-osm.geojson" || fail "no campus GeoJSON"
fi
ls "$out"/.report.* > /dev/null 2>&1 && fail "a temporary report was left behind"
exit 0
