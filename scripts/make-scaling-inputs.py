#!/usr/bin/python3
"""Synthetic inputs for scripts/scaling.sh (docs/performance.md, "Scaling table"), deterministic.

Usage (Debian's /usr/bin/python3 with numpy):
  make-scaling-inputs.py map SIDE OUT.yaml
      a SIDE x SIDE occupancy map (ROS map_server YAML + P5 PGM beside it, 0.05 m cells) of a
      building: square rooms 10 m apart with 0.2 m walls, a 1.2 m door in every wall at a
      seeded offset, one 1-2 m box (furniture) in every room, an outer wall. The content per
      cell is the same at every SIDE, so the maps differ only in size.
  make-scaling-inputs.py lines NODES OUT.geojson
      a street network of about NODES shape points as GeoJSON LineStrings (WGS84), the same
      layout as `bench/osm_read_driver streets` (streets crossing every 10 m, a shape point
      every 1 m jittered by about 0.1 m) but without shared crossing nodes: the topology
      builder has to find the crossings (for `routegraph import geojson`).
  make-scaling-inputs.py tile MAP.yaml NX NY OUT.yaml
      MAP's image repeated NX times across and NY times down (same resolution, thresholds
      and origin; for scripts/compare-peers.sh: gdc-2 2 x 2 = 3,600 x 2,800 cells).
"""

import importlib.util
import json
import math
import os
import sys

RESOLUTION = 0.05  # metres per cell
PITCH = 200        # cells between walls (10 m)
WALL = 4           # cells (0.2 m)
DOOR = 24          # cells (1.2 m)


def make_map(side, yaml_path):
    import numpy as np

    rng = np.random.default_rng(18)
    free = np.full((side, side), 254, dtype=np.uint8)
    # walls on the room grid, each wall segment between two corners with one door
    for line in range(0, side, PITCH):
        free[line:line + WALL, :] = 0
        free[:, line:line + WALL] = 0
    for line in range(0, side, PITCH):
        for start in range(0, side, PITCH):
            end = min(start + PITCH, side)
            if end - start < DOOR + 3 * WALL or line == 0:
                continue
            offset = int(rng.integers(start + 2 * WALL, end - DOOR - WALL))
            free[line:line + WALL, offset:offset + DOOR] = 254       # door in a horizontal wall
            offset = int(rng.integers(start + 2 * WALL, end - DOOR - WALL))
            free[offset:offset + DOOR, line:line + WALL] = 254       # door in a vertical wall
    for row in range(0, side - PITCH + 1, PITCH):
        for col in range(0, side - PITCH + 1, PITCH):
            w, h = (int(v) for v in rng.integers(20, 40, size=2))
            y = row + int(rng.integers(3 * WALL + 40, PITCH - h - 40))
            x = col + int(rng.integers(3 * WALL + 40, PITCH - w - 40))
            free[y:y + h, x:x + w] = 0
    free[:WALL, :] = free[-WALL:, :] = 0
    free[:, :WALL] = free[:, -WALL:] = 0
    pgm = yaml_path.rsplit(".", 1)[0] + ".pgm"
    with open(pgm, "wb") as f:
        f.write(f"P5\n{side} {side}\n255\n".encode())
        f.write(free.tobytes())
    with open(yaml_path, "w") as f:
        f.write(f"image: {pgm.rsplit('/', 1)[-1]}\nresolution: {RESOLUTION}\n"
                "origin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    print(f"{yaml_path}: {side} x {side} cells, {int((free > 0).sum())} free")


def make_lines(nodes, path):
    n = max(2, int(math.sqrt(nodes / 20.0)))
    per_street = 10 * (n - 1) + 1
    step = 9e-6  # degrees, about 1 m of latitude
    state = 12345

    def wobble():
        nonlocal state
        state = (state * 1103515245 + 12345) % (1 << 32)
        return (((state >> 8) % 2001) - 1000.0) * 1e-9

    features = []
    for vertical in (False, True):
        for s in range(n):
            coords = []
            for k in range(per_street):
                jitter = wobble() if k % 10 else 0.0
                if vertical:
                    coords.append([round(11.0 + s * 10 * step + jitter, 8), round(48.0 + k * step, 8)])
                else:
                    coords.append([round(11.0 + k * step, 8), round(48.0 + s * 10 * step + jitter, 8)])
            features.append({"type": "Feature", "properties": {"name": f"street {len(features)}"},
                             "geometry": {"type": "LineString", "coordinates": coords}})
    with open(path, "w") as f:
        json.dump({"type": "FeatureCollection", "features": features}, f, separators=(",", ":"))
    print(f"{path}: {len(features)} lines, {len(features) * per_street} points")


def tile_map(yaml_path, nx, ny, out_yaml):
    import numpy as np

    lines = open(yaml_path).read().splitlines()
    image = next(line.split(":", 1)[1].strip().strip("'\"") for line in lines if line.startswith("image:"))
    # the baseline's PGM reader (P5 / P2, 8 or 16 bit), so that both read the map alike
    spec = importlib.util.spec_from_file_location(
        "skeleton_baseline", os.path.join(os.path.dirname(os.path.abspath(__file__)), "skeleton-baseline.py"))
    baseline = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(baseline)
    pixels, maxval = baseline.read_pgm(os.path.join(os.path.dirname(yaml_path), image))
    if maxval > 255:
        sys.exit(f"{image}: only 8-bit maps are tiled")
    pixels = pixels.astype(np.uint8)
    tiled = np.tile(pixels, (ny, nx))
    pgm = out_yaml.rsplit(".", 1)[0] + ".pgm"
    with open(pgm, "wb") as f:
        f.write(f"P5\n{tiled.shape[1]} {tiled.shape[0]}\n255\n".encode())
        f.write(tiled.tobytes())
    with open(out_yaml, "w") as f:
        for line in lines:
            f.write((f"image: {os.path.basename(pgm)}" if line.startswith("image:") else line) + "\n")
    print(f"{out_yaml}: {tiled.shape[1]} x {tiled.shape[0]} cells")


def main():
    if len(sys.argv) == 6 and sys.argv[1] == "tile":
        tile_map(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5])
        return
    if len(sys.argv) != 4 or sys.argv[1] not in ("map", "lines"):
        sys.exit(__doc__)
    size = int(sys.argv[2])
    (make_map if sys.argv[1] == "map" else make_lines)(size, sys.argv[3])


if __name__ == "__main__":
    main()
