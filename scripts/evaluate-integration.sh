#!/usr/bin/env bash
# Place integration on simulated and real drives; prints the markdown tables of docs/evaluation.md
# (section "Place integration"). Usage: scripts/evaluate-integration.sh [SEEDS] (default "1 2 3").
# Needs a built build/editor-cli/routegraph and ../shared/data beside the checkout.
set -euo pipefail
cd "$(dirname "$0")/.."
rg=${ROUTEGRAPH_BIN:-build/editor-cli/routegraph}
data=${ROUTEGRAPH_SHARED_DATA:-../shared/data}/drives
seeds=${1:-1 2 3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# drive label, seed, true places, true corridors, integrate stdout, score json, seconds
row() {
  python3 - "$@" <<'PY'
import json, re, sys
label, seed, true_places, true_corridors, summary, score, seconds = sys.argv[1:8]
s = json.load(open(score))
text = open(summary).read()
metres = re.search(r"\(([0-9.]+) m by odometry\)", text).group(1)
made, undone = re.search(r"closures: +(\d+) made, (\d+) undone", text).groups()
def count(v, truth):
    return str(v) if truth == "-" else "{} ({})".format(v, truth)
closed = "-" if not s["real_returns"] else "{}/{} ({:.0f} %)".format(
    s["closed_returns"], s["real_returns"], 100.0 * s["closed_returns"] / s["real_returns"])
err = "-" if s["length_error_median_m"] is None else "{:.2f} m ({:.0f} %)".format(
    s["length_error_median_m"], 100 * s["length_error_median_ratio"])
print("| {} | {} | {:.0f} | {} | {} | {} | {} ({:.0f} %) | {} | {} | {} | {}/{} | {:.2f} s |".format(
    label, seed, float(metres), count(s["places"], true_places), count(s["corridors"], true_corridors),
    s["cycle_rank"], s["wrong_closures"], 100 * s["wrong_closure_share"], s["missed_closures"], closed, err,
    made, undone, float(seconds)))
PY
}

# Integrates $work/drive.log and scores it against truth $1 (extra check-integration args after).
integrate_and_score() {
  local truth=$1
  shift
  local start end
  start=$(date +%s.%N)
  "$rg" integrate "$work/drive.log" -o "$work/grown.rgx" --trace "$work/trace.csv" > "$work/summary.txt"
  end=$(date +%s.%N)
  "$rg" -q check-integration "$work/grown.rgx" "$work/trace.csv" --truth "$truth" --json "$work/score.json" \
    --places "$work/places.csv" "$@"
  seconds=$(python3 -c "print($end - $start)")
}


header() {
  echo "| drive | seed | metres | places (true) | corridors (true) | cycle rank | wrong closures | missed closures | returns closed | corridor length error (median) | closures made/undone | time |"
  echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
}

echo "### Simulated drives (simulator's default error)"
echo
header
for graph in campus office-floor; do
  info=$("$rg" info "graphs/$graph.rgx" --json)
  nodes=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["nodes"])' "$info")
  corridors=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["physical_corridors"])' "$info")
  metres=$([ "$graph" = campus ] && echo 6000 || echo 1500)
  for seed in $seeds; do
    "$rg" -q simulate "graphs/$graph.rgx" --random-walk "$metres" --seed "$seed" -o "$work/drive.log" --truth "$work/truth.csv"
    integrate_and_score "$work/truth.csv"
    row "$graph (simulated)" "$seed" "$nodes" "$corridors" "$work/summary.txt" "$work/score.json" "$seconds"
  done
done

echo
echo "### Real drives: degraded corrected logs (\`degrade --turn-noise 0.5\`) and the raw CSAIL log"
echo
header
for log in "$data"/*-corrected.log.gz; do
  building=$(basename "$log" -corrected.log.gz)
  for seed in $seeds; do
    "$rg" -q degrade "$log" --seed "$seed" --turn-noise 0.5 -o "$work/drive.log"
    integrate_and_score "$log"
    row "$building (degraded)" "$seed" - - "$work/summary.txt" "$work/score.json" "$seconds"
  done
done
if [ -f "$data/mit-csail.clf" ]; then
  cp "$data/mit-csail.clf" "$work/drive.log"
  integrate_and_score "$data/csail-corrected.log.gz" --raw "$data/mit-csail.clf"
  row "mit-csail.clf (raw odometry)" - - - "$work/summary.txt" "$work/score.json" "$seconds"
fi

# Use: localize a second degraded drive (seed 2) on the graph grown from the first (seed 1).
# The grown graph is in drive 1's odometry frame; drive 2's truth is in the corrected log's
# frame. The first trace's visits relate the two: every grown place has its grown position and
# the mean true position of its visits (check-integration --places). A rigid transform fitted
# to those pairs (least squares), plus the residual of the three nearest places (inverse
# distance weighted), maps each true pose of drive 2 into the grown graph's frame.
echo
echo "### Use: a second degraded drive (seed 2) localized on the graph grown from seed 1"
echo
echo "| building | places used for the mapping | time to localize | localized after | right after | median error | p95 error | confident but wrong |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for log in "$data"/*-corrected.log.gz; do
  building=$(basename "$log" -corrected.log.gz)
  "$rg" -q degrade "$log" --seed 1 --turn-noise 0.5 -o "$work/drive.log"
  integrate_and_score "$log"
  "$rg" -q degrade "$log" --seed 2 --turn-noise 0.5 -o "$work/drive2.log"
  "$rg" -q degrade "$log" --error-scale 0 --csv -o "$work/truth-own.csv"
  used=$(python3 - "$work/places.csv" "$work/truth-own.csv" "$work/truth2.csv" <<'PY'
import csv, math, sys
places = [r for r in csv.DictReader(open(sys.argv[1])) if int(r["visits"]) > 0 and float(r["spread"]) <= 5.0]
src = [(float(r["true_x"]), float(r["true_y"])) for r in places]
dst = [(float(r["x"]), float(r["y"])) for r in places]
n = len(src)
sx, sy = sum(p[0] for p in src) / n, sum(p[1] for p in src) / n
dx, dy = sum(p[0] for p in dst) / n, sum(p[1] for p in dst) / n
a = b = 0.0
for (x, y), (u, v) in zip(src, dst):
    x, y, u, v = x - sx, y - sy, u - dx, v - dy
    a += x * u + y * v
    b += x * v - y * u
phi = math.atan2(b, a)
c, s = math.cos(phi), math.sin(phi)
def rigid(x, y):
    x, y = x - sx, y - sy
    return c * x - s * y + dx, s * x + c * y + dy
residual = [(u - rigid(x, y)[0], v - rigid(x, y)[1]) for (x, y), (u, v) in zip(src, dst)]
out = open(sys.argv[3], "w")
out.write("t,x,y,theta\n")
for r in csv.DictReader(open(sys.argv[2])):
    x, y = float(r["x"]), float(r["y"])
    near = sorted(range(n), key=lambda i: (src[i][0] - x) ** 2 + (src[i][1] - y) ** 2)[:3]
    w = [1.0 / (1.0 + math.hypot(src[i][0] - x, src[i][1] - y)) ** 2 for i in near]
    ex = sum(wi * residual[i][0] for wi, i in zip(w, near)) / sum(w)
    ey = sum(wi * residual[i][1] for wi, i in zip(w, near)) / sum(w)
    u, v = rigid(x, y)
    out.write("{},{},{},{}\n".format(r["t"], u + ex, v + ey, float(r["theta"]) + phi))
print(n)
PY
)
  "$rg" -q check "$work/grown.rgx" "$work/drive2.log" --truth "$work/truth2.csv" --pair sample --json "$work/use.json" || true
  python3 - "$building" "$used" "$work/use.json" <<'PY'
import json, sys
building, used, path = sys.argv[1:4]
r = json.load(open(path))
def f(v, fmt):
    return "-" if v is None else fmt.format(v)
when = "never" if not r["localized"] else "{:.0f} m".format(r["distance_to_localize_m"])
time = "-" if not r["localized"] else ("n/a" if r["timestamps_rounded"] else "{:.0f} s".format(r["time_to_localize_s"]))
print("| {} | {} | {} | {} | {} | {} | {} | {:.1f} % |".format(
    building, used, time, when, f(r["share_right_after"] and 100 * r["share_right_after"], "{:.1f} %"),
    f(r["error_along_m"]["median"], "{:.2f} m"), f(r["error_along_m"]["p95"], "{:.2f} m"),
    100 * r["share_confident_wrong"]))
PY
done
