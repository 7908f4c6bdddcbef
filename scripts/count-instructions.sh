#!/usr/bin/env bash
# Counts the instructions a command executes (valgrind's callgrind, "I refs"): a measure of
# work that the load of a shared machine does not change, for comparisons where wall time is
# unreliable (docs/performance.md). Cache misses and page faults are not in it.
# Usage: scripts/count-instructions.sh 'label::command' ['label::command' ...]
# Output: a Markdown table of label and instructions (millions).
set -euo pipefail
if [[ $# -lt 1 ]]; then
  echo "usage: $0 'label::command' ..." >&2
  exit 2
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| run | instructions (M) |"
echo "| --- | ---: |"
for spec in "$@"; do
  label=${spec%%::*}
  cmd=${spec#*::}
  # shellcheck disable=SC2086  # the command is word-split on purpose
  valgrind --tool=callgrind --callgrind-out-file="$tmp/out" --log-file="$tmp/log" $cmd > /dev/null 2> "$tmp/err" || true
  refs=$(sed -n 's/.*I *refs: *\([0-9,]*\).*/\1/p' "$tmp/log" | tr -d ,)
  if [[ -z "$refs" ]]; then
    echo "failed: $cmd" >&2
    cat "$tmp/log" "$tmp/err" >&2
    exit 1
  fi
  awk -v label="$label" -v refs="$refs" 'BEGIN { printf "| %s | %.0f |\n", label, refs / 1e6 }'
done
