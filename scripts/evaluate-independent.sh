#!/usr/bin/env bash
# Localization on graphs that were NOT made from the drive being localized: the honest matrix of
# docs/evaluation.md ("Independent graphs"). For every drive of ../shared/data/drives/ and every
# graph origin it has (the occupancy importer's default graph of the building's map; a graph
# authored by hand under graphs/; the trajectory graph of the same drive as a baseline), SEEDS
# degraded drives per error model are localized with `routegraph check` and summed up in one
# markdown row per (building, graph origin, error model).
#
# Usage: scripts/evaluate-independent.sh [SEEDS] [WORKDIR]     (default "1 2 3 4 5 6 7 8 9 10")
#   ROUTEGRAPH_BIN (build/editor-cli/routegraph), ROUTEGRAPH_SHARED_DATA (../shared/data),
#   EVALUATE_BUILDINGS (all: csail intel aces freiburg-101 freiburg-campus),
#   EVALUATE_MODELS ("acceptance b21"), EVALUATE_ORIGINS ("map authored trajectory"),
#   EVALUATE_ENGINE (routeloc: the paper's corner matching; shape: the path-shape filter),
#   EVALUATE_ROWS=1 also writes each run's scored samples (`check --rows`) beside its JSON report,
#   for scripts/confident-wrong.py.
# Maps of the buildings without one are ray-traced from their corrected logs by
# ../shared/tools/gridmap.py (needs Debian's python3 with python3-numpy) and kept in WORKDIR, so
# a second run with the same WORKDIR skips them. Per-run JSON reports stay in WORKDIR/runs.
set -euo pipefail
cd "$(dirname "$0")/.."
rg=${ROUTEGRAPH_BIN:-build/editor-cli/routegraph}
shared=${ROUTEGRAPH_SHARED_DATA:-../shared/data}
data=$shared/drives
seeds=${1:-1 2 3 4 5 6 7 8 9 10}
work=${2:-$(mktemp -d)}
buildings=${EVALUATE_BUILDINGS:-csail intel aces freiburg-101 freiburg-campus}
models=${EVALUATE_MODELS:-acceptance b21}
origins=${EVALUATE_ORIGINS:-map authored trajectory}
engine=${EVALUATE_ENGINE:-routeloc}
rows_of() { [ "${EVALUATE_ROWS:-0}" = 1 ] && echo "--rows ${1%.json}.rows.csv"; true; }
python=/usr/bin/python3  # Debian's, which has numpy (a python3 earlier on PATH may not)
mkdir -p "$work/maps" "$work/graphs" "$work/runs"

map_of() {  # building -> map YAML in the drive's frame
  local b=$1
  if [ "$b" = intel ]; then echo "$shared/maps/intel.yaml"; return; fi
  if [ ! -f "$work/maps/$b.yaml" ]; then
    "$python" "$shared/../tools/gridmap.py" "$data/$b-corrected.log.gz" -o "$work/maps/$b" >/dev/null
  fi
  echo "$work/maps/$b.yaml"
}

graph_of() {  # building origin -> graph path, or empty when that origin has no graph
  local b=$1 origin=$2 g
  case $origin in
    map)
      g=$work/graphs/$b-map.rgx
      [ -f "$g" ] || "$rg" -q import occupancy "$(map_of "$b")" -o "$g" >/dev/null
      ;;
    authored)
      g=graphs/$b-authored.rgx
      [ -f "$g" ] || g=
      ;;
    trajectory)
      g=graphs/$b.rgx
      if [ ! -f "$g" ]; then
        g=$work/graphs/$b-trajectory.rgx
        [ -f "$g" ] || "$rg" -q import trajectory "$data/$b-corrected.log.gz" -o "$g" >/dev/null
      fi
      ;;
  esac
  echo "$g"
}

degrade_options() {  # error model -> degrade options
  case $1 in
    acceptance) echo "--turn-noise 0.5" ;;  # "several degrees per turn" (docs/evaluation.md)
    b21) echo "" ;;                         # degrade's default: the b21's own turn noise
  esac
}

summarise() {  # building origin model label json... -> one markdown row
  "$python" - "$@" <<'PY'
import json, math, statistics, sys
building, origin, model, label, *paths = sys.argv[1:]
runs = [json.load(open(p)) for p in paths]
def meets(r):
    return (r["localized"] and r["distance_to_localize_m"] <= r["driven_m"] / 2
            and (r["share_right_after"] or 0) >= 0.9
            and r["error_along_m"]["median"] is not None and r["error_along_m"]["median"] <= 3.0)
def med(values, fmt):
    values = [v for v in values if v is not None and math.isfinite(v)]
    return fmt.format(statistics.median(values)) if values else "-"
localized = [r for r in runs if r["localized"]]
never = len(runs) - len(localized)
dist = med([r["distance_to_localize_m"] for r in localized], "{:.0f} m")
if never and localized: dist += " ({} never)".format(never)
elif never: dist = "never"
cbw = [100 * r["share_confident_wrong"] for r in runs]
calibrated = sum(1 for r in runs if r["calibration"]["calibrated"])
print("| {} | {} | {} | {} | {}/{} | {} | {} | {} | {} | {} | {}/{} |".format(
    building, origin, model, label, sum(map(meets, runs)), len(runs), dist,
    med([r["share_right_after"] and 100 * r["share_right_after"] for r in localized], "{:.1f} %"),
    med([r["error_along_m"]["median"] for r in localized], "{:.2f} m"),
    med([r["error_along_m"]["p95"] for r in localized], "{:.2f} m"),
    "{:.1f} % (max {:.1f} %)".format(statistics.mean(cbw), max(cbw)), calibrated, len(runs)))
PY
}

echo "| building | graph origin | error model | drive | seeds meeting the criterion | median distance to localize | right after (median) | median error | p95 error | confident but wrong (mean, max) | calibrated |"
echo "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for b in $buildings; do
  log=$data/$b-corrected.log.gz
  [ -f "$log" ] || { echo "| $b | (log missing) | | | | | | | | | |"; continue; }
  for origin in $origins; do
    graph=$(graph_of "$b" "$origin")
    [ -n "$graph" ] || continue
    label=$origin; [ "$origin" = trajectory ] && label="trajectory (baseline: made from this drive)"
    [ "$engine" = routeloc ] || label="$label, $engine engine"
    for model in $models; do
      reports=()
      for seed in $seeds; do
        drive=$work/runs/$b-$model-$seed.log
        [ -f "$drive" ] || "$rg" -q degrade "$log" --seed "$seed" $(degrade_options "$model") -o "$drive"
        report=$work/runs/$b-$origin-$model-$seed-$engine.json
        "$rg" -q check "$graph" "$drive" --truth "$log" --engine "$engine" --json "$report" $(rows_of "$report") || true
        reports+=("$report")
      done
      summarise "$b" "$label" "$model" "corrected log + degrade, seeds $(echo $seeds | tr ' ' ',')" "${reports[@]}"
    done
    if [ "$b" = csail ] && [ -f "$data/mit-csail.clf" ]; then
      report=$work/runs/csail-$origin-raw-$engine.json
      "$rg" -q check "$graph" "$data/mit-csail.clf" --truth "$log" --pair scans --engine "$engine" --json "$report" \
        $(rows_of "$report") || true
      summarise "$b" "$label" "real b21 odometry" "raw mit-csail.clf" "$report"
    fi
  done
done
