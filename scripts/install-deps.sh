#!/usr/bin/env bash
# Installs every Debian package RouteGraph needs to build, test and benchmark.
# Idempotent; needs root (uses sudo when not root). No other network access is used.
set -euo pipefail
packages=(
  build-essential cmake ninja-build ccache pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libgeographiclib-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  python3-numpy
  libyaml-cpp-dev                          # core/interop: reads Open-RMF nav graphs as the fleet adapter does
  python3-networkx python3-osmnx           # tests/interop: OSMnx and networkx load the GraphML and node-link exports
  clang-14 libclang-rt-14-dev  # the sanitizer build (scripts/sanitize.sh) and the fuzz targets (scripts/fuzz.sh)
  libcpp-httplib-dev chromium chromium-driver python3-selenium  # routegraph edit and its browser test
  time python3-scipy python3-skimage       # scripts/scaling.sh, scripts/compare-peers.sh (/usr/bin/time; the skeleton baseline)
)
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
