#!/usr/bin/python3
"""Pixel-skeleton baseline for `routegraph import occupancy` (issue 6, docs/performance.md).

Reads a ROS map_server map (YAML + PGM P5/P2), classifies cells with map_server semantics
(occupancy p = (maxval - v) / maxval, or v / maxval with negate: 1; free if p < free_thresh,
occupied if p > occupied_thresh, else unknown; unknown counts as wall, as in RouteGraph),
skeletonizes the free space with skimage.morphology.skeletonize and builds a graph from the
skeleton pixels: nodes are clusters of 8-connected junction pixels (more than 2 skeleton
neighbours) and end pixels (1 neighbour, or 0 for an isolated pixel); edges are the chains of
2-neighbour pixels between them (a closed chain without a node counts as one node and one
loop edge). No spur pruning, no straightening, no widths: this is the baseline's whole job.

Usage, from the checkout root:
  /usr/bin/python3 scripts/skeleton-baseline.py ../shared/data/maps/gdc-2.yaml [--clean]
--clean first removes free components under 1 m^2 and obstacle islands under 0.05 m^2
(RouteGraph's defaults), so the counts compare with the importer's cleaning.
Prints one JSON line: nodes, edges, skeleton pixels, edge length (m), seconds per stage, and
work_wall_s / work_cpu_s: the work from reading the map to the pixel graph, timed inside the
process (time.perf_counter, time.process_time) without Python's start-up and imports
(imports_cpu_s), for scripts/compare-peers.sh.
"""

import argparse
import json
import math
import os
import time

T0 = time.monotonic()
T0_CPU = time.process_time()
import numpy as np  # noqa: E402
from scipy import ndimage  # noqa: E402
from skimage import morphology  # noqa: E402

T_IMPORTS = time.monotonic() - T0
T_IMPORTS_CPU = time.process_time() - T0_CPU


def read_yaml(path):
    values = {}
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if ":" in line:
                key, _, value = line.partition(":")
                values[key.strip()] = value.strip().strip("'\"")
    return values


def read_pgm(path):
    """PGM P5 (8 or 16 bit) or P2 -> (array with the top row first, maxval)."""
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end].decode())
        pos = end
    magic, width, height, maxval = fields[0], int(fields[1]), int(fields[2]), int(fields[3])
    if magic == "P5":
        dtype = np.uint8 if maxval < 256 else np.dtype(">u2")
        pixels = np.frombuffer(data, dtype=dtype, count=width * height, offset=pos + 1)
    elif magic == "P2":
        pixels = np.array(data[pos:].split()[:width * height], dtype=np.int64)
    else:
        raise SystemExit(f"{path}: not a PGM (magic {magic!r})")
    return pixels.reshape(height, width).astype(np.float64), maxval


def free_cells(yaml_path):
    meta = read_yaml(yaml_path)
    image = os.path.join(os.path.dirname(yaml_path), meta["image"])
    pixels, maxval = read_pgm(image)
    p = pixels / maxval if int(meta.get("negate", "0")) else (maxval - pixels) / maxval
    return p < float(meta["free_thresh"]), float(meta["resolution"])


def clean(free, resolution):
    cell_area = resolution * resolution
    free = morphology.remove_small_objects(free, min_size=max(1, int(1.0 / cell_area)),
                                           connectivity=1)
    return morphology.remove_small_holes(free, area_threshold=max(1, int(0.05 / cell_area)),
                                         connectivity=2)


NEIGHBOURS = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]


def skeleton_graph(skeleton, resolution):
    """Nodes and edges of a pixel skeleton (see the module docstring)."""
    padded = np.pad(skeleton, 1)
    count = ndimage.convolve(padded.astype(np.uint8), np.ones((3, 3), np.uint8),
                             mode="constant") - padded
    node_mask = padded & (count != 2)
    labels, node_count = ndimage.label(node_mask, structure=np.ones((3, 3)))
    chain = padded & (count == 2)
    visited = np.zeros_like(padded)
    edges, length_px = 0, 0.0

    def walk(prev, cur):
        """Follow a chain from node pixel prev through chain pixel cur; returns (end label, px)."""
        steps = math.hypot(cur[0] - prev[0], cur[1] - prev[1])
        while True:
            visited[cur] = True
            nxt = None
            for dy, dx in NEIGHBOURS:
                q = (cur[0] + dy, cur[1] + dx)
                if q != prev and padded[q]:
                    nxt = q
                    break
            steps += math.hypot(nxt[0] - cur[0], nxt[1] - cur[1])
            if labels[nxt]:
                return labels[nxt], steps
            if visited[nxt]:  # ran into a chain already walked from its other end
                return None, steps
            prev, cur = cur, nxt

    for y, x in zip(*np.nonzero(node_mask)):
        for dy, dx in NEIGHBOURS:
            q = (y + dy, x + dx)
            if chain[q] and not visited[q]:
                end, steps = walk((y, x), q)
                if end is None:
                    continue
                if end == labels[y, x] and steps < 3:
                    continue  # a pixel bridging two pixels of one junction cluster
                edges += 1
                length_px += steps
    # closed chains that no node touches: one node and one loop edge each
    rings, ring_count = ndimage.label(chain & ~visited, structure=np.ones((3, 3)))
    for ring in range(1, ring_count + 1):
        length_px += float(np.count_nonzero(rings == ring))
    return {"nodes": int(node_count + ring_count), "edges": int(edges + ring_count),
            "rings": int(ring_count), "skeleton_pixels": int(np.count_nonzero(skeleton)),
            "edge_length_m": round(length_px * resolution, 1)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("yaml")
    parser.add_argument("--clean", action="store_true",
                        help="remove free speckle < 1 m^2 and obstacle islands < 0.05 m^2 first")
    args = parser.parse_args()
    times = {"imports": round(T_IMPORTS, 3)}
    work_wall, work_cpu = time.perf_counter(), time.process_time()
    t = time.monotonic()
    free, resolution = free_cells(args.yaml)
    times["read"] = round(time.monotonic() - t, 3)
    if args.clean:
        t = time.monotonic()
        free = clean(free, resolution)
        times["clean"] = round(time.monotonic() - t, 3)
    t = time.monotonic()
    skeleton = morphology.skeletonize(free)
    times["skeletonize"] = round(time.monotonic() - t, 3)
    t = time.monotonic()
    result = skeleton_graph(skeleton, resolution)
    times["graph"] = round(time.monotonic() - t, 3)
    result["cells"] = f"{free.shape[1]} x {free.shape[0]}"
    result["free_cells"] = int(np.count_nonzero(free))
    result["seconds"] = times
    result["total_s"] = round(time.monotonic() - T0, 3)
    # the work alone (reading the map to the pixel graph), timed inside this process
    result["work_wall_s"] = round(time.perf_counter() - work_wall, 3)
    result["work_cpu_s"] = round(time.process_time() - work_cpu, 3)
    result["imports_cpu_s"] = round(T_IMPORTS_CPU, 3)
    print(json.dumps(result))


if __name__ == "__main__":
    main()
