#!/usr/bin/env bash
# The sanitizer stage of scripts/test.sh (docs/robustness.md): an ASan + UBSan build (clang-14,
# -O1, build-asan) of the readers' unit tests (io, drives, osm, geojson, svg, indoorgml,
# occupancy); runs them. Any
# sanitizer report fails the test that triggered it.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${ROUTEGRAPH_ASAN_BUILD_DIR:-build-asan}
# The readers' own tests (hostile input enters there). The CLI and the importers' builders are
# left to the normal build: their clang -O1 sanitizer build did not fit CI's time (docs/robustness.md).
tests=(test_io test_drives test_importers_osm test_importers_geojson test_importers_svg
       test_importers_indoorgml test_importers_occupancy)
CXX=${ROUTEGRAPH_ASAN_CXX:-clang++-14} cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DROUTEGRAPH_SANITIZE=address,undefined \
  -DROUTEGRAPH_BUILD_BENCH=OFF -DROUTEGRAPH_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${tests[@]}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Each test executable as it is (from its CTest working directory): gtest_discover_tests does not
# carry the executable's name as a second label, so `ctest -L` cannot select them.
status=0
for t in "${tests[@]}"; do
  echo "sanitized: $t"
  (cd "$build/tests/unit" && "./$t" --gtest_brief=1) || { echo "sanitized: $t FAILED"; status=1; }
done
exit $status
