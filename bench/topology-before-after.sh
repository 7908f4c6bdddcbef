#!/bin/sh
# Topology construction time before and after the rewrite of core/model/src/topology.cpp:
# compiles bench/topology_build_driver.cpp (-O2, as RelWithDebInfo) against the topology
# sources at BASE (default 052af0e, before the rewrite) and at the working tree, and runs both
# on k x k grids. Usage: bench/topology-before-after.sh [BASE] [K...]   (default K: 32 100 316)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
base=${1:-052af0e}
[ $# -gt 0 ] && shift
sizes=${*:-32 100 316}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/before/include/routegraph/model"
git -C "$root" show "$base:core/model/include/routegraph/model/topology.hpp" \
  > "$work/before/include/routegraph/model/topology.hpp"
git -C "$root" show "$base:core/model/src/topology.cpp" > "$work/before/topology.cpp"
cp "$root/core/model/src/topology.cpp" "$work/after.cpp"
mkdir -p "$work/after"
flags="-std=c++20 -O2 -DNDEBUG -I$root/bench -I/usr/include/eigen3"
common="$root/core/model/src/graph.cpp $root/core/model/src/error.cpp"
g++ $flags -I"$work/before/include" -I"$root/core/model/include" "$root/bench/topology_build_driver.cpp" \
  "$work/before/topology.cpp" $common -o "$work/before/driver"
g++ $flags -I"$root/core/model/include" "$root/bench/topology_build_driver.cpp" "$work/after.cpp" $common \
  -o "$work/after/driver"
for k in $sizes; do
  for version in before after; do
    printf '%s ' "$version"
    "$work/$version/driver" "$k" 5 | sort -t= -k8 -n | head -1   # fastest of 5 by CPU time
  done
done
