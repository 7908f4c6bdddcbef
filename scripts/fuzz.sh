#!/usr/bin/env bash
# Fuzzes every reader and the topology builder for a bounded time each (docs/robustness.md).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     default 60 s per target, every target
#   scripts/fuzz.sh --runs N [--max-time SECONDS] [TARGET...]
#                                             N executions per target (at most SECONDS each)
#
# Builds the libFuzzer targets (fuzz/, clang-14, ASan + UBSan) in build-fuzz, seeds each
# target's corpus from the fixtures (tests/) and ../shared/data, and runs the targets one at a
# time under `nice -n 15` (ROUTEGRAPH_FUZZ_NICE; the CPU is shared). Corpora grow in build-fuzz/corpus/TARGET;
# crashes, timeouts (10 s per input) and out-of-memory inputs (2 GB) land in
# build-fuzz/findings/TARGET/ and make the script exit 1. One summary line per target:
# executions, wall seconds, corpus files, findings.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=0
seconds=60
if [[ ${1:-} == --runs ]]; then
  runs=${2:?--runs needs a count}
  shift 2
  seconds=0  # no time limit unless --max-time
  if [[ ${1:-} == --max-time ]]; then
    seconds=${2:?--max-time needs seconds}
    shift 2
  fi
else
  seconds=${1:-60}
  shift || true
fi
build=${ROUTEGRAPH_FUZZ_BUILD_DIR:-build-fuzz}
shared=${ROUTEGRAPH_SHARED_DATA:-../shared/data}
all=(native_xml graph_geojson geojson_lines osm_xml osm_gzip svg_lines wall_plan indoorgml map_yaml map_pgm carmen csv_drive topology_builder)
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")

CXX=${CXX:-clang++-14} cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DROUTEGRAPH_FUZZ=ON -DROUTEGRAPH_SANITIZE=address,undefined -DROUTEGRAPH_BUILD_TESTS=OFF \
  -DROUTEGRAPH_BUILD_BENCH=OFF -DROUTEGRAPH_BUILD_EXAMPLES=OFF >/dev/null
nice -n 10 cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

# Seeds: files of the kind the target reads, below 256 KB (libFuzzer mutates small inputs best).
seeds_of() {
  case $1 in
    native_xml) find graphs tests -name '*.rgx' ;;
    graph_geojson) find tests -name '*.geojson' -path '*graph*'; find tests/cli -name '*.geojson' ;;
    geojson_lines) find tests -name '*.geojson'; find "$shared" -name '*.geojson' 2>/dev/null ;;
    osm_xml) find tests -name '*.osm'; find "$shared" -name '*.osm' 2>/dev/null ;;
    osm_gzip) find tests "$shared" -name '*.osm.gz' 2>/dev/null ;;
    svg_lines | wall_plan) find tests -name '*.svg' -not -path '*/expected*' ;;
    indoorgml) find tests "$shared" -name '*.gml' 2>/dev/null ;;
    map_yaml) find tests "$shared" -name '*.yaml' 2>/dev/null ;;
    map_pgm) find tests "$shared" -name '*.pgm' 2>/dev/null ;;
    carmen) find tests "$shared" \( -name '*.log' -o -name '*.clf' \) 2>/dev/null ;;
    csv_drive) find tests -name '*.csv' ;;
    topology_builder) ;;
  esac
}

status=0
for target in "${targets[@]}"; do
  corpus=$build/corpus/$target
  seeds=$build/seeds/$target
  findings=$build/findings/$target
  mkdir -p "$corpus" "$seeds" "$findings"
  seeds_of "$target" | while read -r f; do
    if [[ -f $f && $(stat -c %s "$f") -le 262144 ]]; then cp "$f" "$seeds/$(echo "$f" | tr '/' '_')"; fi
  done  # (an if: a last seed above the size must not end the loop with status 1 under set -e)
  [[ -n $(ls -A "$seeds") ]] || printf 'seed' > "$seeds/empty"
  log=$build/fuzz-$target.log
  limits=(-max_total_time="$seconds")
  [[ $runs == 0 ]] || limits+=(-runs="$runs")
  start=$(date +%s)
  nice -n "${ROUTEGRAPH_FUZZ_NICE:-15}" "$build/fuzz/fuzz_$target" "$corpus" "$seeds" "${limits[@]}" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$findings/" -print_final_stats=1 > "$log" 2>&1 || true
  wall=$(($(date +%s) - start))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  found=$(find "$findings" -type f | wc -l)
  files=$(find "$corpus" -type f | wc -l)
  echo "$target: $execs executions in $wall s, corpus $files files, $found finding(s) (log $log)"
  [[ $found == 0 ]] || status=1
done
rm -rf /tmp/routegraph-fuzz-*
exit $status
