#!/usr/bin/env bash
# One command: installs the Debian packages, builds, and runs the main job on bundled data,
# writing everything to ./out (report.md, JSON, SVG pictures).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
scripts/main-job.sh "${1:-out}"
