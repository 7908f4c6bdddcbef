#!/usr/bin/env bash
# One command: installs the Debian packages, builds, and runs every test (unit, CLI, install),
# then the sanitizer build of the readers' tests and the bad-input corpus (scripts/sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${ROUTEGRAPH_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
# Sanitizers: ASan + UBSan build of the readers' tests and the bad-input corpus (build-asan;
# docs/robustness.md says which and why). ROUTEGRAPH_SANITIZERS=0 skips it.
[[ ${ROUTEGRAPH_SANITIZERS:-1} == 0 ]] || scripts/sanitize.sh
