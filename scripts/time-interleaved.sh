#!/usr/bin/env bash
# Times whole commands in interleaved rounds (A B C, A B C, ...) so that a shared machine's load
# hits all of them alike, and prints the median of each (docs/performance.md).
# Usage: scripts/time-interleaved.sh ROUNDS 'label::command' ['label::command' ...]
#   Each command runs through bash under /usr/bin/time; its stdout goes to /dev/null.
# Output: a Markdown table: label, median wall s, median CPU s (user+sys), median peak RSS MiB,
# and the range of wall times. Exit status 1 if any run failed.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 ROUNDS 'label::command' ..." >&2
  exit 2
fi
rounds=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
for ((r = 1; r <= rounds; r++)); do
  i=0
  for spec in "$@"; do
    cmd=${spec#*::}
    if ! /usr/bin/time -f "%e %U %S %M" -a -o "$tmp/$i" bash -c "$cmd" > /dev/null 2> "$tmp/err$i"; then
      echo "failed: $cmd" >&2
      cat "$tmp/err$i" >&2
      status=1
    fi
    i=$((i + 1))
  done
done
echo "| run | wall s (median) | wall s (range) | CPU s (median) | peak RSS MiB (median) |"
echo "| --- | ---: | ---: | ---: | ---: |"
i=0
for spec in "$@"; do
  label=${spec%%::*}
  # Lines of "wall user sys maxrss_kb" (time may prepend "Command exited..." lines: skip them).
  grep -E '^[0-9.]+ [0-9.]+ [0-9.]+ [0-9]+$' "$tmp/$i" | awk -v label="$label" '
    { wall[NR] = $1; cpu[NR] = $2 + $3; rss[NR] = $4 / 1024 }
    function median(a, n,   i, j, t, b) {
      for (i = 1; i <= n; i++) b[i] = a[i]
      for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (b[j] < b[i]) { t = b[i]; b[i] = b[j]; b[j] = t }
      return n % 2 ? b[(n + 1) / 2] : (b[n / 2] + b[n / 2 + 1]) / 2
    }
    END {
      lo = wall[1]; hi = wall[1]
      for (i = 1; i <= NR; i++) { if (wall[i] < lo) lo = wall[i]; if (wall[i] > hi) hi = wall[i] }
      printf "| %s | %.2f | %.2f-%.2f | %.2f | %.1f |\n", label, median(wall, NR), lo, hi, median(cpu, NR), median(rss, NR)
    }'
  i=$((i + 1))
done
exit $status
