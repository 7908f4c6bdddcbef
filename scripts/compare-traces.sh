#!/usr/bin/env bash
# Does a localizer change alter what `routegraph localize` writes? Localizes one degraded drive
# of every building (seed 3, `--turn-noise 0.5`) and the raw b21 log with two builds of the
# CLI on every graph of the evaluation matrix, compares the traces byte for byte and prints each
# pair's user CPU seconds (docs/localization.md "Speed", docs/performance.md "Localization").
#
# Usage: scripts/compare-traces.sh OLD_ROUTEGRAPH NEW_ROUTEGRAPH MATRIX_WORKDIR [OUT_DIR]
#   MATRIX_WORKDIR: the WORKDIR of scripts/evaluate-independent.sh, whose graphs/ holds the map
#   graphs (BUILDING-map.rgx) and the campus trajectory graph; the authored and trajectory graphs
#   come from graphs/. OUT_DIR (default a temporary folder) keeps drives and traces.
#   COMPARE_ENGINE (routeloc): the `--engine` both builds run (`check` and `localize` default to
#   crosscheck since 2026-12-25; binaries before the path-shape engine know no --engine: set it
#   empty for those).
# Exit status: 0 every trace identical, 1 some differ (named on stdout), 2 usage.
set -euo pipefail
if [[ $# -lt 3 ]]; then
  sed -n '2,15p' "$0" >&2
  exit 2
fi
cd "$(dirname "$0")/.."
old=$1 new=$2 matrix=$3
out=${4:-$(mktemp -d)}
mkdir -p "$out"
data=${ROUTEGRAPH_SHARED_DATA:-../shared/data}/drives
engine=${COMPARE_ENGINE-routeloc}
engine=${engine:+--engine $engine}
status=0
compare() {  # name graph drive
  local name=$1 graph=$2 drive=$3 tag cpu=()
  for tag in old new; do
    local rg=$old
    [[ $tag == new ]] && rg=$new
    cpu+=("$( { /usr/bin/time -f "%U" "$rg" -q localize "$graph" "$drive" -o "$out/$name.$tag.csv" $engine >/dev/null; } 2>&1 | tail -1)")
  done
  if cmp -s "$out/$name.old.csv" "$out/$name.new.csv"; then
    echo "identical  $name  old ${cpu[0]} s  new ${cpu[1]} s  ($(wc -l < "$out/$name.new.csv") rows)"
  else
    echo "DIFFERENT  $name"
    status=1
  fi
}
for b in csail intel freiburg-101 aces freiburg-campus; do
  drive=$out/$b-seed3.log
  [[ -f $drive ]] || "$new" -q degrade "$data/$b-corrected.log.gz" --seed 3 --turn-noise 0.5 -o "$drive"
  for graph in "$matrix/graphs/$b-map.rgx" "graphs/$b-authored.rgx" "graphs/$b.rgx" "$matrix/graphs/$b-trajectory.rgx"; do
    [[ -f $graph ]] && compare "$(basename "$graph" .rgx)-on-$b" "$graph" "$drive"
  done
done
for graph in graphs/csail.rgx graphs/csail-authored.rgx "$matrix/graphs/csail-map.rgx"; do
  [[ -f $graph ]] && compare "$(basename "$graph" .rgx)-on-mit-csail.clf" "$graph" "$data/mit-csail.clf"
done
exit $status
