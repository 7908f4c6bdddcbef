#!/usr/bin/env bash
# CTest interop.osmnx: the GraphML and node-link exports of the three-level building (and, with
# ../shared/data, of the OSM campus imported with --network walk) load in Debian's OSMnx and
# networkx with the same counts and total length. Skips (exit 77) without python3-osmnx.
# Usage: osmnx-load-test.sh ROUTEGRAPH SOURCE_DIR SHARED_DATA OUT_DIR
set -euo pipefail
rg=$1 src=$2 shared=$3 out=$4
python=/usr/bin/python3
if ! "$python" -c 'import osmnx, networkx' 2>/dev/null; then
  echo "skipped: Debian's python3-osmnx / python3-networkx are not installed (scripts/install-deps.sh)"
  exit 77
fi
rm -rf "$out" && mkdir -p "$out"
check() {  # GRAPH NAME
  "$rg" info "$1" --json > "$out/$2.info.json"
  "$rg" --quiet export graphml "$1" -o "$out/$2.graphml"
  "$rg" --quiet export node-link "$1" -o "$out/$2.node-link.json"
  "$python" "$src/tests/interop/load_graph.py" "$out/$2.info.json" "$out/$2.graphml" "$out/$2.node-link.json"
}
check "$src/tests/fixtures/levels/three-level-building.rgx" building
campus=$shared/osm/pickle-research-campus.osm
if [ -f "$campus" ]; then
  "$rg" --quiet import osm "$campus" -o "$out/campus.rgx" --network walk
  check "$out/campus.rgx" campus
else
  echo "note: $campus absent: the campus part is skipped"
fi
