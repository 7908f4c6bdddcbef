#!/usr/bin/env bash
# One command: installs the Debian packages, builds, and runs every test (unit, CLI, install).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${ROUTEGRAPH_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
