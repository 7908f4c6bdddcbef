#!/usr/bin/env bash
# Configures and builds RouteGraph in ./build (Release with debug info, Ninja, ccache if present).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${ROUTEGRAPH_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ${ROUTEGRAPH_CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
