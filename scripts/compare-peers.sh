#!/usr/bin/env bash
# Honest ratios against the Python peers (issue 18, docs/performance.md "Against the Python
# peers"): RouteGraph and its peer in interleaved pairs, ROUNDS rounds, one process at a time
# (under `nice -n 5`), medians.
#
# Each peer is measured twice in the same run: as a whole process (`/usr/bin/time -f`: CPU
# user + sys, wall, peak RSS; Python's start-up and imports included) and in-process, from the
# JSON line it prints (time.process_time / time.perf_counter around the work only, imports
# left out). RouteGraph is always the whole process (its start-up is a few milliseconds).
#
# Pairs:
#   osm campus     `routegraph import osm` vs `scripts/compare-osmnx.py --osmnx-only --time-json`
#                  (OSMnx: graph_from_xml + simplify, largest component, project_graph) on
#                  ../shared/data/osm/pickle-research-campus.osm, the default walk network
#   osm city 1M    the same on `bench/osm_read_driver streets FILE 1070000` (1,009,701 nodes)
#   occupancy MAP  `routegraph import occupancy` vs `scripts/skeleton-baseline.py` (numpy
#                  threshold, skimage skeletonize, pixel graph) on every map in
#                  ../shared/data/maps and on gdc-2 tiled 2 x 2 (3,600 x 2,800 cells)
#
# Usage: scripts/compare-peers.sh BUILD_DIR OUT_DIR [ROUNDS] [PAIRS]
#   BUILD_DIR  holds editor-cli/routegraph and bench/osm_read_driver
#   OUT_DIR    inputs, outputs and raw.tsv
#   ROUNDS     default 3
#   PAIRS      space-separated subset of: campus city maps (default all three)
# Environment: PYTHON (default /usr/bin/python3: Debian's, with osmnx, numpy, scipy, skimage),
# ROUTEGRAPH_SHARED_DATA (default ../shared/data beside the checkout), COMPARE_PEERS_APPEND=1
# (add to OUT_DIR/raw.tsv instead of starting it anew: more rounds of an interrupted run).
# Output: OUT_DIR/raw.tsv, and a Markdown table on stdout (also OUT_DIR/table.md).
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n '2,31p' "$0" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
mkdir -p "$2"
out=$(cd "$2" && pwd)
rounds=${3:-3}
pairs=${4:-campus city maps}
py=${PYTHON:-/usr/bin/python3}
shared=${ROUTEGRAPH_SHARED_DATA:-$root/../shared/data}
rg=$build/editor-cli/routegraph
for tool in "$rg" "$build/bench/osm_read_driver" /usr/bin/time "$py"; do
  [[ -x $tool ]] || { echo "error: $tool not found" >&2; exit 2; }
done
raw=$out/raw.tsv
[[ ${COMPARE_PEERS_APPEND:-0} == 1 ]] || : > "$raw"
progress() { [[ -t 2 ]] && echo "compare-peers: $*" >&2 || true; }

# run LABEL SIDE COMMAND...: one timed run; the peer's last stdout line is its JSON
run() {
  local label=$1 side=$2 load json rc=0
  shift 2
  progress "$label: $side"
  load=$(cut -d' ' -f1 /proc/loadavg)
  nice -n 5 /usr/bin/time -f "%e %U %S %M" -o "$out/time.txt" "$@" > "$out/stdout.txt" 2> "$out/stderr.txt" || rc=$?
  if ((rc > 1)); then
    echo "error: $label ($side) failed ($rc): $*" >&2
    cat "$out/stderr.txt" >&2
    exit 1
  fi
  json=$(if [[ $side == peer ]]; then tail -n 1 "$out/stdout.txt"; else echo '{}'; fi)
  tail -n 1 "$out/time.txt" | awk -v l="$label" -v s="$side" -v load="$load" -v j="$json" \
    '{ printf "%s\t%s\t%s\t%.2f\t%s\t%s\t%s\n", l, s, $1, $2 + $3, $4, load, j }' >> "$raw"
}

campus=$shared/osm/pickle-research-campus.osm
declare -a labels=() ours=() theirs=()
add_pair() { labels+=("$1"); ours+=("$2"); theirs+=("$3"); }
for pair in $pairs; do
  case $pair in
    campus)
      [[ -f $campus ]] || { echo "skipped: $campus not found" >&2; continue; }
      add_pair "OSM Pickle campus (11,866 nodes)" "$rg import osm $campus -o $out/campus.rgx" \
        "$py $root/scripts/compare-osmnx.py --osmnx-only --time-json --osm $campus" ;;
    city)
      [[ -f $out/streets-1m.osm ]] || "$build/bench/osm_read_driver" streets "$out/streets-1m.osm" 1070000
      add_pair "OSM city 1M (1,009,701 nodes)" "$rg import osm $out/streets-1m.osm -o $out/city.rgx" \
        "$py $root/scripts/compare-osmnx.py --osmnx-only --time-json --osm $out/streets-1m.osm" ;;
    maps)
      for yaml in "$shared"/maps/*.yaml; do
        name=$(basename "$yaml" .yaml)
        add_pair "occupancy $name" "$rg import occupancy $yaml -o $out/$name.rgx" \
          "$py $root/scripts/skeleton-baseline.py $yaml"
      done
      if [[ -f $shared/maps/gdc-2.yaml ]]; then
        "$py" "$root/scripts/make-scaling-inputs.py" tile "$shared/maps/gdc-2.yaml" 2 2 "$out/gdc-2-x4.yaml" > /dev/null
        add_pair "occupancy gdc-2 tiled 2 x 2" "$rg import occupancy $out/gdc-2-x4.yaml -o $out/gdc-2-x4.rgx" \
          "$py $root/scripts/skeleton-baseline.py $out/gdc-2-x4.yaml"
      fi ;;
    *) echo "error: unknown pair '$pair' (campus, city, maps)" >&2; exit 2 ;;
  esac
done

for ((r = 0; r < rounds; r++)); do
  for i in "${!labels[@]}"; do
    # alternate which side goes first, so that neither always follows the other
    if (((r + i) % 2)); then
      run "${labels[$i]}" peer ${theirs[$i]}
      run "${labels[$i]}" routegraph ${ours[$i]}
    else
      run "${labels[$i]}" routegraph ${ours[$i]}
      run "${labels[$i]}" peer ${theirs[$i]}
    fi
  done
done
rm -f "$out/time.txt" "$out/stdout.txt" "$out/stderr.txt"

"$py" - "$raw" <<'EOF' | tee "$out/table.md"
import collections, json, statistics, sys
rows = collections.defaultdict(list)
order, loads = [], []
for line in open(sys.argv[1]):
    label, side, wall, cpu, rss, load, js = line.rstrip("\n").split("\t", 6)
    if label not in order:
        order.append(label)
    rows[(label, side)].append((float(wall), float(cpu), int(rss) / 1024.0, json.loads(js)))
    loads.append(float(load))
med = lambda xs: statistics.median(xs)
print("| comparison | RouteGraph CPU s / wall s / MiB | peer whole process CPU s / wall s / MiB "
      "| peer in-process CPU s / wall s | ratio whole (CPU, wall) | ratio in-process (CPU, wall) | memory ratio |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
for label in order:
    ours, theirs = rows[(label, "routegraph")], rows[(label, "peer")]
    o = [med(v[k] for v in ours) for k in range(3)]
    t = [med(v[k] for v in theirs) for k in range(3)]
    wc = med(v[3]["work_cpu_s"] for v in theirs)
    ww = med(v[3]["work_wall_s"] for v in theirs)
    n = len(ours)
    print(f"| {label} (median of {n}) | {o[1]:.2f} / {o[0]:.2f} / {o[2]:.0f} | {t[1]:.2f} / {t[0]:.2f} / {t[2]:.0f} "
          f"| {wc:.2f} / {ww:.2f} | {t[1] / o[1]:.1f}x, {t[0] / o[0]:.1f}x | {wc / o[1]:.1f}x, {ww / o[0]:.1f}x "
          f"| {t[2] / o[2]:.1f}x |")
print()
print(f"Load average (1 min) before the runs: {min(loads):.1f}-{max(loads):.1f}, median {statistics.median(loads):.1f}.")
EOF
