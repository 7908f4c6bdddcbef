#!/usr/bin/env bash
# Runs one CLI fixture directory against the routegraph binary. See tests/cli/README.md.
#
#   run-fixture.sh ROUTEGRAPH FIXTURE_DIR
#
# Files in FIXTURE_DIR (only `args` is required):
#   args                 the command line after `routegraph`, one line of shell words; $IN is the
#                        fixture dir, $OUT a fresh empty temp dir, $GRAPHS tests/cli/graphs
#   setup                bash, sourced before the run (same variables), e.g. to put files in $OUT
#   expected-exit        exit code; default 0 for okay-*, 1 for fail-*
#   expected-stdout      exact stdout, with the paths of $OUT, $IN and $GRAPHS written as those names
#   stdout-contains      each non-empty line must occur in stdout (fixed string)
#   stderr-contains      each non-empty line must occur in stderr (fixed string)
#   stdout-lacks         no non-empty line may occur in stdout
#   files-exist          paths relative to $OUT that must exist afterwards
#   files-absent         paths relative to $OUT that must not exist afterwards
#   files-unchanged      paths relative to $OUT whose bytes the run must not change (after setup)
#   expected-files       lines "OUTPATH EXPECTED": $OUT/OUTPATH must equal $IN/EXPECTED byte for byte
#   check                bash, run afterwards (same variables, plus ROUTEGRAPH, STDOUT, STDERR files);
#                        must exit 0
# Always checked: on exit 0 stderr is empty; otherwise stderr is at most one line, starting with
# "routegraph: error: ".
set -u

if [[ $# -ne 2 ]]; then
  echo "usage: $0 ROUTEGRAPH FIXTURE_DIR" >&2
  exit 2
fi
ROUTEGRAPH=$1
IN=$(cd "$2" && pwd)
GRAPHS=$(cd "$(dirname "$0")/graphs" && pwd)
OUT=$(mktemp -d "${TMPDIR:-/tmp}/routegraph-cli.XXXXXX")
STDOUT=$OUT/.stdout
STDERR=$OUT/.stderr
export ROUTEGRAPH IN OUT GRAPHS STDOUT STDERR
trap 'rm -rf "$OUT"' EXIT

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
# Non-empty lines of a fixture file.
lines_of() { grep -v '^[[:space:]]*$' "$1" || true; }

[[ -f $IN/args ]] || { echo "fixture $IN has no args file"; exit 1; }
case $(basename "$IN") in
  okay-*) expected_exit=0 ;;
  fail-*) expected_exit=1 ;;
  *) echo "fixture directory names start with okay- or fail-: $IN"; exit 1 ;;
esac
[[ -f $IN/expected-exit ]] && expected_exit=$(tr -d '[:space:]' < "$IN/expected-exit")

if [[ -f $IN/setup ]]; then
  # shellcheck disable=SC1091
  source "$IN/setup" || { echo "setup failed"; exit 1; }
fi

declare -A checksum_before
if [[ -f $IN/files-unchanged ]]; then
  while read -r path; do
    [[ -f $OUT/$path ]] || { echo "files-unchanged: $OUT/$path does not exist after setup"; exit 1; }
    checksum_before[$path]=$(sha256sum < "$OUT/$path")
  done < <(lines_of "$IN/files-unchanged")
fi

args_line=$(head -n 1 "$IN/args")
eval "set -- $args_line"
echo "+ routegraph $*"
"$ROUTEGRAPH" "$@" > "$STDOUT" 2> "$STDERR"
exit_code=$?

echo "--- stdout"; cat "$STDOUT"
echo "--- stderr"; cat "$STDERR"
echo "--- exit $exit_code"

[[ $exit_code == "$expected_exit" ]] || fail "exit code $exit_code, expected $expected_exit"

stderr_lines=$(wc -l < "$STDERR")
if [[ $exit_code == 0 ]]; then
  [[ $stderr_lines == 0 ]] || fail "stderr not empty on success"
else
  [[ $stderr_lines -le 1 ]] || fail "stderr has $stderr_lines lines, errors must be one line"
  if [[ $stderr_lines == 1 ]] && ! grep -q '^routegraph: error: ' "$STDERR"; then
    fail "stderr does not start with 'routegraph: error: '"
  fi
fi

if [[ -f $IN/expected-stdout ]]; then
  # Paths vary between runs: write them as $OUT, $IN and $GRAPHS before comparing.
  normalised=$(sed -e "s|$OUT|\$OUT|g" -e "s|$IN|\$IN|g" -e "s|$GRAPHS|\$GRAPHS|g" "$STDOUT")
  if [[ $normalised != "$(cat "$IN/expected-stdout")" ]]; then
    fail "stdout differs from expected-stdout:"
    diff <(cat "$IN/expected-stdout") <(printf '%s\n' "$normalised")
  fi
fi
contains() {  # contains FIXTURE_FILE OUTPUT_FILE NAME
  [[ -f $1 ]] || return 0
  while IFS= read -r needle; do
    grep -qF -- "$needle" "$2" || fail "$3 lacks: $needle"
  done < <(lines_of "$1")
}
contains "$IN/stdout-contains" "$STDOUT" stdout
contains "$IN/stderr-contains" "$STDERR" stderr
if [[ -f $IN/stdout-lacks ]]; then
  while IFS= read -r needle; do
    ! grep -qF -- "$needle" "$STDOUT" || fail "stdout contains: $needle"
  done < <(lines_of "$IN/stdout-lacks")
fi

if [[ -f $IN/files-exist ]]; then
  while read -r path; do [[ -e $OUT/$path ]] || fail "missing output file $path"; done < <(lines_of "$IN/files-exist")
fi
if [[ -f $IN/files-absent ]]; then
  while read -r path; do [[ ! -e $OUT/$path ]] || fail "output file $path should not exist"; done < <(lines_of "$IN/files-absent")
fi
for path in "${!checksum_before[@]}"; do
  if [[ ! -f $OUT/$path ]] || [[ $(sha256sum < "$OUT/$path") != "${checksum_before[$path]}" ]]; then
    fail "$path was changed by the run"
  fi
done
# Also no temporary files may be left beside the outputs.
leftovers=$(find "$OUT" -mindepth 1 -name '*.tmp*' -print)
[[ -z $leftovers ]] || fail "temporary files left behind: $leftovers"
if [[ -f $IN/expected-files ]]; then
  while read -r produced expected; do
    cmp -s "$OUT/$produced" "$IN/$expected" || {
      fail "$produced differs from $expected"
      diff "$IN/$expected" "$OUT/$produced" | head -n 20
    }
  done < <(lines_of "$IN/expected-files")
fi
if [[ -f $IN/check ]]; then
  bash -e "$IN/check" || fail "check script failed"  # -e: every line of a check counts
fi

if [[ $failures -gt 0 ]]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "ok"
