#!/usr/bin/env bash
# Issue 14's chain end to end: the three-level building (a lift over three floors, stairs between
# two) as IndoorGML -> import (as authored) -> validate -> every export -> back where the target
# can be read back, keeping its levels and vertical links. Usage: levels-chain-test.sh ROUTEGRAPH OUT
set -euo pipefail
rg=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
gml=$here/../fixtures/levels/three-level-building.gml
python=/usr/bin/python3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "levels chain: $*" >&2; exit 1; }

"$rg" -q import indoorgml "$gml" -o "$out/b.rgx"
"$rg" -q validate "$out/b.rgx" --json > "$out/validation.json" || fail "the imported building does not validate"
"$rg" -q info "$out/b.rgx" --json > "$out/info.json"
grep -q '"levels"' "$out/info.json" || fail "info reports no levels"
count() {  # FILE -> "levels vertical-links lifts stairs nodes" of a native graph
  "$python" - "$1" <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
levels = {n.get("level") for n in root.iter("node") if n.get("level") is not None}
vertical = [c for c in root.iter("corridor") if c.get("vertical")]
print(len(levels), len(vertical), sum(c.get("vertical") == "lift" for c in vertical),
      sum(c.get("vertical") == "stairs" for c in vertical), len(list(root.iter("node"))))
PY
}
[ "$(count "$out/b.rgx")" = "3 3 2 1 12" ] || fail "import: $(count "$out/b.rgx") (want 3 levels, 2 lift links, 1 stairs, 12 States)"

# Nav2 keeps everything (ids, levels, links in its metadata).
"$rg" -q export nav2 "$out/b.rgx" -o "$out/b.nav2.geojson"
"$rg" -q import nav2 "$out/b.nav2.geojson" -o "$out/nav2.rgx" --force
[ "$(count "$out/nav2.rgx")" = "3 3 2 1 12" ] || fail "nav2 round trip: $(count "$out/nav2.rgx")"
# Open-RMF changes level only by lift: the stairs are lost (docs/interop.md), the lift kept.
"$rg" -q export rmf "$out/b.rgx" -o "$out/b.nav.yaml"
"$rg" -q import rmf "$out/b.nav.yaml" -o "$out/rmf.rgx" --force
[ "$(count "$out/rmf.rgx")" = "3 2 2 0 12" ] || fail "rmf round trip: $(count "$out/rmf.rgx")"
# Written for tools that are not read back here: GraphML (OSMnx), LIF, the RMF building map.
"$rg" -q export graphml "$out/b.rgx" -o "$out/b.graphml" --local  # the IndoorGML has no geo origin
"$rg" -q export lif "$out/b.rgx" -o "$out/b.lif.json"
"$python" - "$out/b.lif.json" <<'PY' || fail "LIF: not one layout per level"
import json, sys
doc = json.load(open(sys.argv[1]))
layouts = doc["layouts"]
assert len(layouts) == 3, len(layouts)
assert sum(len(l["nodes"]) for l in layouts) == 12
PY
grep -q "<graphml" "$out/b.graphml" || fail "no GraphML"
exit 0
