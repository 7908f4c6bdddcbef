#!/usr/bin/env bash
# Runs two routegraph binaries (old, new) on the same inputs and compares what they produce:
# output file bytes, standard output, standard error and exit status (docs/performance.md,
# issue 18: "graphs read identical", "validation output unchanged").
#
# Usage: scripts/compare-outputs.sh MODE OLD_ROUTEGRAPH NEW_ROUTEGRAPH WORKDIR [FILE ...]
#   MODE geojson   `convert FILE -o OUT.rgx` of every graph GeoJSON: every .geojson under tests/,
#                  every graph of graphs/ with an origin written as GeoJSON (by NEW; the writer
#                  is not what is compared), the grids of bench/grid_driver 30, 92 and 290 as
#                  GeoJSON (the scaling inputs), and the FILEs
#        validate  `validate FILE` and `validate FILE --json` of every graph of graphs/, every
#                  .rgx and .geojson under tests/, the grids 30 and 92, and the FILEs
#   The grid driver is taken from NEW's build directory (NEW/../../bench/grid_driver).
# Output: one line per difference and a count; exit status 1 if anything differs.
set -euo pipefail
if [[ $# -lt 4 ]]; then
  sed -n '2,15p' "$0" >&2
  exit 2
fi
mode=$1 old=$2 new=$3 work=$4
shift 4
root=$(cd "$(dirname "$0")/.." && pwd)
grid_driver=$(dirname "$new")/../bench/grid_driver
mkdir -p "$work"
inputs=()
case $mode in
  geojson)
    while IFS= read -r f; do inputs+=("$f"); done < <(find "$root/tests" -name '*.geojson' | sort)
    for g in "$root"/graphs/*.rgx; do
      out=$work/$(basename "${g%.rgx}").geojson
      if "$new" convert "$g" -o "$out" > /dev/null 2>&1; then inputs+=("$out"); fi
    done
    for k in 30 92 290; do
      [[ -f $work/grid$k.geojson ]] || "$grid_driver" "$k" "$work/grid$k.geojson" > /dev/null
      inputs+=("$work/grid$k.geojson")
    done
    ;;
  validate)
    inputs+=("$root"/graphs/*.rgx)
    while IFS= read -r f; do inputs+=("$f"); done < <(find "$root/tests" \( -name '*.rgx' -o -name '*.geojson' \) | sort)
    for k in 30 92; do
      [[ -f $work/grid$k.rgx ]] || "$grid_driver" "$k" "$work/grid$k.rgx" > /dev/null
      inputs+=("$work/grid$k.rgx")
    done
    ;;
  *)
    echo "error: unknown MODE '$mode' (geojson or validate)" >&2
    exit 2
    ;;
esac
inputs+=("$@")

differences=0 compared=0
# run_both LABEL OUTPUT_SUFFIX ARGS...: ARGS with @OUT@ replaced by the output path
run_both() {
  local label=$1 suffix=$2
  shift 2
  local side rc
  for side in old new; do
    local bin=$old
    [[ $side == new ]] && bin=$new
    local args=("${@//@OUT@/$work/out$suffix}")  # the same path for both: messages may name it
    rm -f "$work/out$suffix" "$work/out.$side$suffix"
    rc=0
    "$bin" "${args[@]}" > "$work/stdout.$side" 2> "$work/stderr.$side" || rc=$?
    echo "$rc" > "$work/rc.$side"
    if [[ -n $suffix && -f $work/out$suffix ]]; then mv "$work/out$suffix" "$work/out.$side$suffix"; fi
  done
  compared=$((compared + 1))
  local what
  for what in rc stdout stderr; do
    if ! cmp -s "$work/$what.old" "$work/$what.new"; then
      echo "differs ($what): $label"
      differences=$((differences + 1))
    fi
  done
  if [[ -n $suffix ]] && { [[ -f $work/out.old$suffix ]] || [[ -f $work/out.new$suffix ]]; }; then
    if ! cmp -s "$work/out.old$suffix" "$work/out.new$suffix"; then
      echo "differs (output file): $label"
      differences=$((differences + 1))
    fi
  fi
}

for f in "${inputs[@]}"; do
  case $mode in
    geojson) run_both "convert $f" .rgx convert "$f" -o @OUT@ ;;
    validate)
      run_both "validate $f" "" validate "$f"
      run_both "validate $f --json" "" validate "$f" --json
      ;;
  esac
done
echo "$compared runs compared on ${#inputs[@]} inputs, $differences differences"
((differences == 0))
