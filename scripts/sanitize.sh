#!/usr/bin/env bash
# The sanitizer stage of scripts/test.sh (docs/robustness.md): an ASan + UBSan build (clang-14,
# -O1, build-asan) of the readers' unit tests (io, drives, osm, geojson, svg, indoorgml,
# occupancy, walls) and of the `routegraph` executable; runs those tests, the bad-input corpus
# (tests/corpus, CTest corpus.bad-input) and the CLI fixtures (tests/cli/*/okay-*, fail-*)
# through the sanitized binary. Any sanitizer report aborts the process that made it and so
# fails the test, the case or the fixture (and this script).
#
#   ROUTEGRAPH_SANITIZE_CLI=0   only the readers' unit tests (the sanitized CLI build and its
#                               runs cost about 10 to 15 minutes more on an idle 2-core
#                               machine, an estimate: docs/robustness.md)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${ROUTEGRAPH_ASAN_BUILD_DIR:-build-asan}
cli=${ROUTEGRAPH_SANITIZE_CLI:-1}
# The readers' own tests (hostile input enters there). The importers' builders, validation and
# localization are left to the normal build (docs/robustness.md says why).
tests=(test_io test_drives test_importers_osm test_importers_geojson test_importers_svg
       test_importers_indoorgml test_importers_occupancy test_importers_walls)
targets=("${tests[@]}")
[[ $cli == 0 ]] || targets+=(routegraph)
CXX=${ROUTEGRAPH_ASAN_CXX:-clang++-14} cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DROUTEGRAPH_SANITIZE=address,undefined \
  -DROUTEGRAPH_BUILD_BENCH=OFF -DROUTEGRAPH_BUILD_EXAMPLES=OFF -DROUTEGRAPH_CLI_TEST_TIMEOUT=300 >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Each test executable as it is (from its CTest working directory): gtest_discover_tests does not
# carry the executable's name as a second label, so `ctest -L` cannot select them.
status=0
for t in "${tests[@]}"; do
  echo "sanitized: $t"
  (cd "$build/tests/unit" && "./$t" --gtest_brief=1) || { echo "sanitized: $t FAILED"; status=1; }
done
if [[ $cli != 0 ]]; then
  # The corpus (exit 1 or 2 and the exact line: a sanitizer abort is neither) and the CLI
  # fixtures; not the end-to-end scripts (main job, independent graphs, levels chain), whose
  # localization runs take minutes under ASan and read no hostile input.
  echo "sanitized: corpus.bad-input and the CLI fixtures"
  ctest --test-dir "$build" -L 'cli|corpus' -E 'cli\.(main-job|independent-graphs|levels-chain)$' \
    -j "$(nproc)" --output-on-failure || { echo "sanitized: CLI FAILED"; status=1; }
fi
exit $status
