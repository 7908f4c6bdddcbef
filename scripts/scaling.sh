#!/usr/bin/env bash
# Scaling table of `routegraph` commands (issue 18, docs/performance.md "Scaling table").
#
# Makes synthetic inputs at three sizes, runs each command under `/usr/bin/time -f` RUNS
# times, one command at a time (under `nice -n 5`), and records CPU seconds (user + sys), wall
# seconds and peak RSS; then scripts/fit-growth.py prints a Markdown table with the medians
# and the growth exponent fitted per command (log-log least squares over the sizes).
#
# Inputs (all deterministic):
#   graphs      bench/grid_driver K: K x K two-way grid, K = 30, 92, 290 (about 10^4, 10^5,
#               10^6 ordinary junctions); read as native and as graph GeoJSON
#   OSM         bench/osm_read_driver streets FILE NODES, NODES = 15,800 / 158,000 / 1,580,000
#               (a street grid; about 10^4 .. 10^6 junctions once imported)
#   lines       scripts/make-scaling-inputs.py lines with the same NODES (GeoJSON LineStrings)
#   maps        scripts/make-scaling-inputs.py map SIDE, SIDE = 1000, 1778, 3162 (10^6,
#               3.2 x 10^6, 10^7 cells of 0.05 m; rooms, doors, furniture)
# Size N in the table: ordinary junctions (`info --json` of the graph the command reads or
# writes) for graph commands, cells for `import occupancy`.
#
# Usage: scripts/scaling.sh BUILD_DIR OUT_DIR [RUNS]
#   BUILD_DIR   holds editor-cli/routegraph, bench/grid_driver, bench/osm_read_driver
#               (ninja -C BUILD_DIR routegraph grid_driver osm_read_driver)
#   OUT_DIR     inputs, outputs and raw.tsv go here (about 1.5 GB at the largest size)
#   RUNS        runs per command and size (default 3; the table gives medians), or one number
#               per size ("3 3 1": one run at the largest size)
# Environment: SCALING_SIZES="0 1 2" picks size indices (0 = smallest); SCALING_ONLY=REGEX runs
# only the commands whose name matches (grep -E); SCALING_LONG_DRIVE_SIZES (default "0 1 2"):
# the sizes at which `localize` (`--engine routeloc`, and `crosscheck`, the default since
# 2026-12-25) also runs a 100 m drive (the 30 m drive has no corner, so the localizer never
# propagates; the 100 m one has 6 corners and costs O(samples x live hypotheses): about 8 and
# 13 s at 10^6 junctions); PYTHON (default /usr/bin/python3, Debian's, numpy).
# Output: OUT_DIR/raw.tsv (one line per run: command, size index, N, wall, cpu, rss KiB, load
# average before the run) and the table on stdout (also OUT_DIR/table.md).
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n '2,33p' "$0" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
mkdir -p "$2"
out=$(cd "$2" && pwd)
runs_list=(${3:-3})
py=${PYTHON:-/usr/bin/python3}
rg=$build/editor-cli/routegraph
for tool in "$rg" "$build/bench/grid_driver" "$build/bench/osm_read_driver" /usr/bin/time; do
  [[ -x $tool ]] || { echo "error: $tool not found (build it / apt-get install time)" >&2; exit 2; }
done
sizes=(${SCALING_SIZES:-0 1 2})
grid_k=(30 92 290)
osm_nodes=(15800 158000 1580000)
map_side=(1000 1778 3162)
raw=$out/raw.tsv
: > "$raw"

progress() { [[ -t 2 ]] && echo "scaling: $*" >&2 || true; }

junctions() {  # junctions GRAPH: ordinary junctions from `info --json`
  "$rg" info "$1" --json | "$py" -c 'import json, sys; print(json.load(sys.stdin)["junctions"])'
}

# measure NAME SIZE_INDEX N COMMAND...: RUNS timed runs; exit status 1 (issues found) is a result
measure() {
  local name=$1 s=$2 n=$3
  shift 3
  if [[ -n ${SCALING_ONLY:-} ]] && ! grep -qE -- "$SCALING_ONLY" <<< "$name"; then return 0; fi
  progress "$name, size $s (N = $n)"
  local runs=${runs_list[$s]:-${runs_list[0]}}
  for ((r = 0; r < runs; r++)); do
    local load rc=0
    load=$(cut -d' ' -f1 /proc/loadavg)
    nice -n 5 /usr/bin/time -f "%e %U %S %M" -o "$out/time.txt" "$@" > "$out/stdout.txt" 2> "$out/stderr.txt" || rc=$?
    if ((rc > 1)); then
      echo "error: $name failed ($rc): $*" >&2
      cat "$out/stderr.txt" >&2
      exit 1
    fi
    tail -n 1 "$out/time.txt" | awk -v name="$name" -v s="$s" -v n="$n" -v load="$load" \
      '{ printf "%s\t%s\t%s\t%s\t%.2f\t%s\t%s\n", name, s, n, $1, $2 + $3, $4, load }' >> "$raw"
  done
}

# The drives are simulated once, on the smallest grid, and localized on every size: the grids
# share their 10 m lattice, so the same odometry is a drive on each of them, and only the graph
# grows from one size to the next (a walk simulated per size turns at other times and counts
# other corners, which moved the localize rows by more than the size did).
drives=$out/drives
mkdir -p "$drives"
"$build/bench/grid_driver" "${grid_k[0]}" "$drives/grid.rgx" > /dev/null
"$rg" simulate "$drives/grid.rgx" --random-walk 30 --seed 3 -o "$drives/drive.log" --truth "$drives/drive.truth.csv" > /dev/null
"$rg" simulate "$drives/grid.rgx" --random-walk 100 --seed 3 -o "$drives/drive100.log" --truth "$drives/drive100.truth.csv" > /dev/null

for s in "${sizes[@]}"; do
  d=$out/size$s
  mkdir -p "$d"
  k=${grid_k[$s]}
  progress "making inputs of size $s"
  "$build/bench/grid_driver" "$k" "$d/grid.rgx" > /dev/null
  "$build/bench/grid_driver" "$k" "$d/grid.geojson" > /dev/null
  "$build/bench/osm_read_driver" streets "$d/streets.osm" "${osm_nodes[$s]}"
  "$py" "$root/scripts/make-scaling-inputs.py" lines "${osm_nodes[$s]}" "$d/lines.geojson" > /dev/null
  "$py" "$root/scripts/make-scaling-inputs.py" map "${map_side[$s]}" "$d/map.yaml" > /dev/null
  n=$(junctions "$d/grid.rgx")
  last="n$((k - 1))_$((k - 1))"

  measure "info" "$s" "$n" "$rg" -q info "$d/grid.rgx"
  measure "info (GeoJSON graph)" "$s" "$n" "$rg" -q info "$d/grid.geojson"
  measure "validate" "$s" "$n" "$rg" validate "$d/grid.rgx"
  measure "validate --json" "$s" "$n" "$rg" validate "$d/grid.rgx" --json
  measure "convert native -> native" "$s" "$n" "$rg" convert "$d/grid.rgx" -o "$d/copy.rgx"
  measure "convert native -> GeoJSON" "$s" "$n" "$rg" convert "$d/grid.rgx" -o "$d/copy.geojson"
  measure "convert GeoJSON -> native" "$s" "$n" "$rg" convert "$d/grid.geojson" -o "$d/back.rgx"
  measure "export svg" "$s" "$n" "$rg" export svg "$d/grid.rgx" -o "$d/grid.svg"
  measure "export graphml" "$s" "$n" "$rg" export graphml "$d/grid.rgx" -o "$d/grid.graphml"
  measure "route (corner to corner)" "$s" "$n" "$rg" route "$d/grid.rgx" --from n0_0 --to "$last"
  measure "simulate (100 m walk)" "$s" "$n" "$rg" simulate "$d/grid.rgx" --random-walk 100 --seed 3 \
    -o "$d/sim.log" --truth "$d/sim.truth.csv"
  # Corner matching (the rows before 2026-12-25, when it was the default), then the default.
  measure "localize (30 m simulated drive)" "$s" "$n" "$rg" localize "$d/grid.rgx" "$drives/drive.log" -o "$d/trace.csv" \
    --engine routeloc
  if grep -qw "$s" <<< "${SCALING_LONG_DRIVE_SIZES:-0 1 2}"; then
    measure "localize (100 m simulated drive)" "$s" "$n" "$rg" localize "$d/grid.rgx" "$drives/drive100.log" \
      -o "$d/trace100.csv" --engine routeloc
    measure "localize (100 m simulated drive, crosscheck)" "$s" "$n" "$rg" localize "$d/grid.rgx" "$drives/drive100.log" \
      -o "$d/trace100c.csv" --engine crosscheck
  fi

  # imports: N = junctions of the result (the input grows with it)
  "$rg" import osm "$d/streets.osm" -o "$d/streets.rgx" > /dev/null
  n=$(junctions "$d/streets.rgx")
  measure "import osm (street grid)" "$s" "$n" "$rg" import osm "$d/streets.osm" -o "$d/streets.rgx"
  measure "validate (imported streets)" "$s" "$n" "$rg" validate "$d/streets.rgx"
  "$rg" import geojson "$d/lines.geojson" -o "$d/lines.rgx" > /dev/null
  n=$(junctions "$d/lines.rgx")
  measure "import geojson (street lines)" "$s" "$n" "$rg" import geojson "$d/lines.geojson" -o "$d/lines.rgx"
  side=${map_side[$s]}
  measure "import occupancy (cells)" "$s" "$((side * side))" "$rg" import occupancy "$d/map.yaml" -o "$d/map.rgx"
done
rm -f "$out/time.txt" "$out/stdout.txt" "$out/stderr.txt"
"$py" "$root/scripts/fit-growth.py" "$raw" | tee "$out/table.md"
