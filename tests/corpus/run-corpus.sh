#!/usr/bin/env bash
# Runs the bad-input corpus (tests/corpus/README.md) against the routegraph binary.
#
#   run-corpus.sh ROUTEGRAPH [--print]
#
# For every case of cases.txt: a fresh output folder holding earlier outputs (out.rgx,
# report.json, out.svg, out.log, out.geojson), then the command with a time limit. Checks: exit 1
# or 2 as the case says (never a signal or a timeout), stderr exactly the expected line (with
# $F for the input path, $CORPUS for this folder), every earlier output byte-identical and nothing else left in the folder.
# --print: prints each case's actual stderr line instead of checking (to write new cases).
set -u
ROUTEGRAPH=$1
PRINT=${2:-}
HERE=$(cd "$(dirname "$0")" && pwd)
LIMIT=${CORPUS_TIME_LIMIT:-60}
failures=0
cases=0
while IFS='|' read -r file expected_exit args expected; do
  file=$(echo "$file" | xargs)
  [[ -z $file || $file == \#* ]] && continue
  expected_exit=$(echo "$expected_exit" | xargs)
  args=$(echo "$args" | sed 's/^ *//; s/ *$//')
  expected=$(echo "$expected" | sed 's/^ *//; s/ *$//')
  cases=$((cases + 1))
  F=$HERE/$file
  OUT=$(mktemp -d "${TMPDIR:-/tmp}/routegraph-corpus.XXXXXX")
  printf '<?xml version="1.0" encoding="UTF-8"?>\n<routegraph version="1"/>\n' > "$OUT/out.rgx"
  echo '{"earlier": "report"}' > "$OUT/report.json"
  echo '<svg>earlier</svg>' > "$OUT/out.svg"
  echo 'ODOM 0 0 0 0 0 0 1' > "$OUT/out.log"
  echo '{"type": "FeatureCollection", "features": []}' > "$OUT/out.geojson"
  before=$(cd "$OUT" && find . -type f | sort | xargs sha256sum)
  eval "set -- $args"
  timeout -s KILL "$LIMIT" "$ROUTEGRAPH" "$@" > "$OUT/.stdout" 2> "$OUT/.stderr" < /dev/null
  code=$?
  actual=$(cat "$OUT/.stderr")
  lines=$(wc -l < "$OUT/.stderr")
  rm -f "$OUT/.stdout" "$OUT/.stderr"
  after=$(cd "$OUT" && find . -type f | sort | xargs sha256sum)
  rm -rf "$OUT"
  shown=${actual//$F/\$F}
  shown=${shown//$HERE/\$CORPUS}
  if [[ $PRINT == --print ]]; then
    printf '%s | %s | %s | %s\n' "$file" "$code" "$args" "$shown"
    continue
  fi
  problems=()
  [[ $code == 1 || $code == 2 ]] || problems+=("exit $code (a signal or timeout if above 128)")
  [[ $code == "$expected_exit" ]] || problems+=("exit $code, expected $expected_exit")
  [[ $lines -le 1 && -n $actual ]] || problems+=("stderr is not one line")
  # The file itself, or the file it names beside it (a map YAML's image).
  [[ $actual == *"$F"* || $actual == *"$(dirname "$F")/"* ]] || problems+=("the error does not name the file")
  [[ $shown == "$expected" ]] || problems+=("stderr differs: got '$shown', expected '$expected'")
  [[ $before == "$after" ]] || problems+=("earlier outputs changed or files left behind")
  if [[ ${#problems[@]} -gt 0 ]]; then
    failures=$((failures + 1))
    echo "FAIL $file: ${problems[*]}"
  fi
done < "$HERE/cases.txt"
[[ $PRINT == --print ]] && exit 0
echo "$cases cases, $failures failed"
[[ $cases -ge 50 && $failures == 0 ]]
