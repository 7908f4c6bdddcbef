#!/bin/sh
# Whole-command runs of `routegraph` on the reference graphs and real data, timed with
# /usr/bin/time -v (wall, CPU, peak resident memory); prints a markdown table. Builds nothing.
#
# Usage: bench/run-commands.sh BUILD_DIR [RUNS]
#   BUILD_DIR  a build directory holding editor-cli/routegraph (e.g. build-bench)
#   RUNS       runs per command (default 3); the table shows the fastest by wall time
# Needs: /usr/bin/time (Debian package `time`). Real data from ../shared/data beside the
# checkout (ROUTEGRAPH_SHARED_DATA overrides); the MIT CSAIL row is left out if it is absent.
set -eu
if [ $# -lt 1 ]; then
  echo "usage: $0 BUILD_DIR [RUNS]" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
rg=$(cd "$1" && pwd)/editor-cli/routegraph
runs=${2:-3}
shared=${ROUTEGRAPH_SHARED_DATA:-$root/../shared/data}
[ -x "$rg" ] || { echo "error: $rg not found (build the routegraph target first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "error: /usr/bin/time not found (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$root"

# The simulated 1.5 km campus drive (its making is timed too).
drive="$work/campus-1500.log"
sim="$rg simulate graphs/campus.rgx --random-walk 1500 --seed 3 -o $drive --truth $work/campus-1500.truth.csv"
mit="$shared/drives/mit-csail.clf"

# time_command LABEL COMMAND...: runs it $runs times; prints one table row for the fastest run.
time_command() {
  label=$1
  shift
  best=""
  i=0
  while [ "$i" -lt "$runs" ]; do
    rc=0
    /usr/bin/time -v -o "$work/time.txt" "$@" > "$work/out.txt" 2>&1 || rc=$?
    # exit 1 = issues found (validate) is a result, not a failure
    [ "$rc" -le 1 ] || { echo "error: $label failed ($rc):" >&2; cat "$work/out.txt" >&2; exit 1; }
    wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (k = 1; k <= n; k++) s = s * 60 + p[k]; print s }' "$work/time.txt")
    cpu=$(awk -F': ' '/User time/ { u = $2 } /System time/ { s = $2 } END { printf "%.2f", u + s }' "$work/time.txt")
    rss=$(awk -F': ' '/Maximum resident set size/ { printf "%.1f", $2 / 1024 }' "$work/time.txt")
    samples=$(awk '/^samples:/ { print $2 }' "$work/out.txt")
    if [ -z "$best" ] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$wall
      row="| $label | \`$(echo "$*" | sed "s|$rg|routegraph|; s|$work/|/tmp/|g; s|$root/||g")\` | $wall | $cpu | $rss |"
      if [ -n "$samples" ]; then
        row="$row $samples | $(awk -v n="$samples" -v s="$wall" 'BEGIN { printf "%.0f", n / s }') |"
      else
        row="$row | |"
      fi
    fi
    i=$((i + 1))
  done
  echo "$row"
}

echo "| run | command | wall s | CPU s (user+sys) | peak RSS MiB | samples | samples/s (wall) |"
echo "| --- | --- | ---: | ---: | ---: | ---: | ---: |"
time_command "validate campus" "$rg" validate graphs/campus.rgx
# shellcheck disable=SC2086
time_command "simulate 1.5 km campus drive" $sim
time_command "localize simulated 1.5 km campus drive" "$rg" localize graphs/campus.rgx "$drive" -o "$work/campus.trace.csv"
if [ -f "$mit" ]; then
  time_command "localize mit-csail.clf on campus (raw odometry)" "$rg" localize graphs/campus.rgx "$mit" -o "$work/mit.trace.csv"
else
  echo "(skipped: $mit not found)" >&2
fi
