#!/usr/bin/env bash
# Issue 18, graph I/O: loading a 300 x 300 grid (90,000 nodes, 179,400 corridors) from native
# XML and from graph GeoJSON with `routegraph info`, whole process, interleaved rounds; the
# same as instruction counts (callgrind) on a 100 x 100 grid; and the native/GeoJSON read and
# write micro benchmarks (316 x 316 grid). Figures in docs/performance.md ("Graph I/O").
# Usage: scripts/perf-io.sh BUILD_DIR [ROUNDS] [OLD_ROUTEGRAPH]
#   BUILD_DIR needs the targets routegraph, grid_driver and bench_model; OLD_ROUTEGRAPH, if
#   given, is a routegraph binary of an earlier commit, timed in the same rounds.
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [ROUNDS] [OLD_ROUTEGRAPH]}
rounds=${2:-5}
old=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
rg=$build/editor-cli/routegraph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for k in 100 300; do
  "$build/bench/grid_driver" "$k" "$work/grid$k.rgx" > /dev/null
  "$build/bench/grid_driver" "$k" "$work/grid$k.geojson" > /dev/null
done
ls -l "$work"/grid300.* | awk '{ print $5, $NF }'
runs=("info native::$rg -q info $work/grid300.rgx" "info GeoJSON::$rg -q info $work/grid300.geojson")
if [[ -n "$old" ]]; then
  runs+=("info native, old::$old -q info $work/grid300.rgx" "info GeoJSON, old::$old -q info $work/grid300.geojson")
fi
"$here/time-interleaved.sh" "$rounds" "${runs[@]}"
counts=("info native 100x100::$rg -q info $work/grid100.rgx" "info GeoJSON 100x100::$rg -q info $work/grid100.geojson")
if [[ -n "$old" ]]; then
  counts+=("info native 100x100, old::$old -q info $work/grid100.rgx" "info GeoJSON 100x100, old::$old -q info $work/grid100.geojson")
fi
"$here/count-instructions.sh" "${counts[@]}"
"$build/bench/bench_model" --benchmark_filter='BM_(Native|Geojson)' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true 2>&1 | grep -E '_median|^BM' || true
