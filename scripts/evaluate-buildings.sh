#!/usr/bin/env bash
# Localization checks on real buildings and simulated drives; prints the markdown table of
# docs/evaluation.md. Usage: scripts/evaluate-buildings.sh [SEEDS] [DEGRADE OPTIONS]
# (default "1 2 3"; e.g. "1 2 3 4 5" "--turn-noise 0.5").
# Needs a built build/editor-cli/routegraph and ../shared/data beside the checkout.
# EVALUATE_ENGINE (routeloc: the corner matching these tables were made with; crosscheck, shape).
set -euo pipefail
cd "$(dirname "$0")/.."
rg=${ROUTEGRAPH_BIN:-build/editor-cli/routegraph}
data=${ROUTEGRAPH_SHARED_DATA:-../shared/data}/drives
seeds=${1:-1 2 3}
degrade_options=${2:-}
engine=${EVALUATE_ENGINE:-routeloc}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

row() {  # building, drive label, seed, json
  python3 - "$@" <<'PY'
import json, sys
building, drive, seed, path = sys.argv[1:5]
r = json.load(open(path))
def f(v, fmt):
    return "-" if v is None else fmt.format(v)
when = "never" if not r["localized"] else "{:.0f} m".format(r["distance_to_localize_m"])
time = "-" if not r["localized"] else ("n/a" if r["timestamps_rounded"] else "{:.0f} s".format(r["time_to_localize_s"]))
print("| {} | {} | {} | {:.0f} | {} | {} | {} | {} | {} | {} | {:.0f}/{:.0f} % |".format(
    building, drive, seed, r["driven_m"], time, when,
    f(r["share_right_after"] and 100 * r["share_right_after"], "{:.1f} %"),
    f(r["error_along_m"]["median"], "{:.2f} m"), f(r["error_along_m"]["p95"], "{:.2f} m"),
    "{:.1f} %".format(100 * r["share_confident_wrong"]),
    100 * r["corners"]["precision"], 100 * r["corners"]["recall"]))
PY
}

echo "| building | drive | seed | metres | time to localize | localized after | right after | median error | p95 error | confident but wrong | corners precision/recall |"
echo "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for building in csail intel aces freiburg-101; do
  log="$data/$building-corrected.log.gz"
  [ -f "$log" ] || { echo "| $building | (log missing) | | | | | | | | | |"; continue; }
  for seed in $seeds; do
    "$rg" -q degrade "$log" --seed "$seed" $degrade_options -o "$work/drive.log"
    "$rg" -q check "graphs/$building.rgx" "$work/drive.log" --truth "$log" --engine "$engine" --json "$work/r.json" || true
    row "$building" "corrected log + degrade" "$seed" "$work/r.json"
  done
done
if [ -f "$data/mit-csail.clf" ]; then
  "$rg" -q check graphs/csail.rgx "$data/mit-csail.clf" --truth "$data/csail-corrected.log.gz" --pair scans --engine "$engine" \
        --json "$work/r.json" || true
  row csail "raw mit-csail.clf" "-" "$work/r.json"
fi
for graph in campus office-floor; do
  for seed in $seeds; do
    metres=$([ "$graph" = campus ] && echo 1500 || echo 600)
    "$rg" -q simulate "graphs/$graph.rgx" --random-walk "$metres" --seed "$seed" -o "$work/sim.log" --truth "$work/truth.csv"
    "$rg" -q check "graphs/$graph.rgx" "$work/sim.log" --truth "$work/truth.csv" --engine "$engine" --json "$work/r.json" || true
    row "$graph (graphs/)" "simulated random walk" "$seed" "$work/r.json"
  done
done
