#!/usr/bin/env bash
# The visible rows of the independent-graph matrix (scripts/evaluate-independent.sh, issue 11)
# on a few seeds. With both engines checking each other (`--engine crosscheck`, the default of
# `check`) the robot is confident but wrong on at most 5 % of the samples of every run, on every
# graph origin: the occupancy importer's graph of a map, a graph authored over the map, and the
# trajectory graph (measured 0-2.7 % on 2026-12-25; corner matching alone 2-12 %). With corner
# matching alone (`--engine routeloc`) the CSAIL seeds on the trajectory graph (the baseline) still
# meet the localization criterion, as before. Usage: independent-graphs-test.sh ROUTEGRAPH WORK
set -euo pipefail
export ROUTEGRAPH_BIN=$1
work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
data=${ROUTEGRAPH_SHARED_DATA:-$root/../shared/data}
if [ ! -f "$data/drives/csail-corrected.log.gz" ] || [ ! -f "$data/maps/intel.yaml" ]; then
  echo "SKIP: ../shared/data (drives, maps) is not beside the checkout"; exit 0
fi
if ! /usr/bin/python3 -c "import numpy" 2>/dev/null; then
  echo "SKIP: Debian's python3 with python3-numpy is needed for ../shared/tools/gridmap.py"; exit 0
fi
rm -rf "$work"
mkdir -p "$work"
EVALUATE_BUILDINGS="csail intel" EVALUATE_MODELS=acceptance EVALUATE_ENGINE=crosscheck \
  "$root/scripts/evaluate-independent.sh" "1 2" "$work" > "$work/table.md"
EVALUATE_BUILDINGS=csail EVALUATE_MODELS=acceptance EVALUATE_ORIGINS=trajectory EVALUATE_ENGINE=routeloc \
  "$root/scripts/evaluate-independent.sh" "1 2" "$work" | tail -n +3 >> "$work/table.md"
cat "$work/table.md"
/usr/bin/python3 - "$work/runs" <<'PY'
import glob, json, os, sys
runs = sys.argv[1]
failures = []
def meets(r):
    return (r["localized"] and r["distance_to_localize_m"] <= r["driven_m"] / 2
            and r["share_right_after"] >= 0.9 and r["error_along_m"]["median"] <= 3.0)
seen = 0
for path in sorted(glob.glob(os.path.join(runs, "*.json"))):
    name = os.path.basename(path)[:-5]
    r = json.load(open(path))
    seen += 1
    if name.endswith("-crosscheck") and r["share_confident_wrong"] > 0.05:
        failures.append("%s: confident but wrong %.1f %% of the samples (at most 5 %%)" % (name, 100 * r["share_confident_wrong"]))
    if name.startswith("csail-trajectory-acceptance-") and name.endswith("-routeloc") and not meets(r):
        failures.append("%s: the trajectory baseline no longer meets the localization criterion" % name)
    if "calibration" not in r or len(r["calibration"]["bins"]) != 10:
        failures.append("%s: no calibration table" % name)
if seen < 15:
    failures.append("only %d runs were made" % seen)
for f in failures: print("FAIL:", f)
sys.exit(1 if failures else 0)
PY
