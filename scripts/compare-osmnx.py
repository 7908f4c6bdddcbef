#!/usr/bin/python3
"""Compare `routegraph import osm` with OSMnx on one OSM XML file (issue 4, docs/importers.md).

Both sides get the same ways: the script applies RouteGraph's tag filter and closed-area rule
(importers/osm/README.md) to the file and hands OSMnx the ways that pass, so the comparison is
about the graph building, not the way selection. OSMnx pipeline: graph_from_xml (simplify=True,
bidirectional=False), largest weakly connected component unless --keep-all-components,
project to UTM, consolidate_intersections(tolerance, rebuild_graph=True, dead_ends=True).
Counts: nodes, undirected edges (ox.get_undirected), total length in metres of the projected
edge geometries, and nodes by degree (1 = dead end, 2 = pass-through, 3+ = intersection).

Usage, from the checkout root:
  /usr/bin/python3 scripts/compare-osmnx.py                      # the full table
  /usr/bin/python3 scripts/compare-osmnx.py --osmnx-only          # one OSMnx run (for timing)
  /usr/bin/python3 scripts/compare-osmnx.py --tags highway --consolidate 10 --osmnx-only
Options: --osm FILE, --routegraph BIN, --tags FILTER, --consolidate METRES,
--keep-all-components, --osmnx-only, --tolerances 0,5,10.
"""

import argparse
import collections
import json
import os
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

DEFAULT_TAGS = ("highway=footway|path|pedestrian|steps|corridor|living_street|service|residential,"
                "indoor=corridor")
AREA_KEYS = {"building", "building:part", "landuse", "leisure", "natural", "amenity",
             "area:highway", "place", "parking"}
AREA_INDOOR = {"room", "area", "corridor", "level", "yes"}


def parse_filter(text):
    """'key=v1|v2,key2' -> {key: set of values or None (any value)}."""
    rules = {}
    for rule in text.split(","):
        key, _, values = rule.partition("=")
        values = values.strip()
        rules[key.strip()] = None if values in ("", "*") else {v.strip() for v in values.split("|")}
    return rules


def way_passes(tags, refs, rules):
    """RouteGraph's way selection: tag filter, >= 2 distinct nodes, closed areas dropped."""
    if not any(k in tags and (v is None or tags[k] in v) for k, v in rules.items()):
        return False
    if len(set(refs)) < 2:
        return False
    if refs[0] == refs[-1]:
        if tags.get("area") == "yes":
            return False
        if tags.get("area") != "no" and (AREA_KEYS & tags.keys()
                                         or tags.get("indoor") in AREA_INDOOR):
            return False
    return True


def filtered_osm(path, keep):
    """Write a copy of the OSM file with only the ways for which keep(tags, refs) is true (no
    relations, only the nodes of those ways); return its path (the caller removes it).
    Also used by scripts/compare-osmnx-networks.py."""
    tree = ET.parse(path)
    root = tree.getroot()
    for way in root.findall("way"):
        tags = {t.get("k"): t.get("v") for t in way.findall("tag")}
        refs = [nd.get("ref") for nd in way.findall("nd")]
        if keep(tags, refs):
            # OSMnx builds edges from ways with a highway tag only in some versions: make sure
            # every kept way (e.g. indoor=corridor alone) carries one.
            if "highway" not in tags:
                ET.SubElement(way, "tag", k="highway", v="corridor")
        else:
            root.remove(way)
    for relation in root.findall("relation"):
        root.remove(relation)
    # only the nodes of kept ways: with retain_all OSMnx would keep every other node of the
    # file (buildings, points of interest) as an isolated graph node
    used = {nd.get("ref") for way in root.findall("way") for nd in way.findall("nd")}
    for node in root.findall("node"):
        if node.get("id") not in used:
            root.remove(node)
    handle, out = tempfile.mkstemp(suffix=".osm")
    os.close(handle)
    tree.write(out, encoding="utf-8", xml_declaration=True)
    return out


def degree_histogram(degrees):
    hist = collections.Counter(min(d, 3) for d in degrees)
    return hist[1], hist[2], hist[3]


def osmnx_counts(path, tags, tolerance, keep_all):
    import osmnx as ox
    from shapely.geometry import LineString

    rules = parse_filter(tags)
    work = filtered_osm(path, lambda way_tags, refs: way_passes(way_tags, refs, rules))
    try:
        graph = ox.graph_from_xml(work, bidirectional=False, simplify=True, retain_all=keep_all)
    finally:
        os.remove(work)
    graph = ox.project_graph(graph)  # UTM zone of the data's centre
    if tolerance > 0:
        graph = ox.consolidate_intersections(graph, tolerance=tolerance, rebuild_graph=True,
                                             dead_ends=True, reconnect_edges=True)
    undirected = ox.get_undirected(graph)
    length = 0.0
    for u, v, data in undirected.edges(data=True):
        geometry = data.get("geometry")
        if geometry is None:
            a, b = undirected.nodes[u], undirected.nodes[v]
            geometry = LineString([(a["x"], a["y"]), (b["x"], b["y"])])
        length += geometry.length
    dead, through, junction = degree_histogram(d for _, d in undirected.degree())
    return {"nodes": undirected.number_of_nodes(), "edges": undirected.number_of_edges(),
            "length_m": length, "dead_ends": dead, "degree2": through, "junctions": junction}


def routegraph_counts(binary, path, tags, consolidate, keep_all):
    with tempfile.TemporaryDirectory() as tmp:
        out, report = os.path.join(tmp, "out.rgx"), os.path.join(tmp, "report.json")
        command = [binary, "import", "osm", path, "-o", out, "--report-json", report,
                   "--tags", tags, "--consolidate", str(consolidate)]
        if keep_all:
            command.append("--keep-all-components")
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        with open(report) as f:
            data = json.load(f)
        degree = collections.Counter()
        for corridor in ET.parse(out).getroot().iter("corridor"):
            degree[corridor.get("from")] += 1
            degree[corridor.get("to")] += 1
        nodes = [n.get("id") for n in ET.parse(out).getroot().iter("node")]
    dead, through, junction = degree_histogram(degree[n] for n in nodes)
    return {"nodes": data["nodes"], "edges": data["corridors"], "length_m": data["total_length_m"],
            "dead_ends": dead, "degree2": through, "junctions": junction,
            "bends": data["bends"], "consolidated": data["consolidated"]}


def row(name, counts):
    return (f"| {name} | {counts['nodes']:,} | {counts['edges']:,} | {counts['length_m'] / 1000:.1f} "
            f"| {counts['junctions']:,} | {counts['degree2']:,} | {counts['dead_ends']:,} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--osm", default="../shared/data/osm/pickle-research-campus.osm")
    parser.add_argument("--routegraph", default="build/editor-cli/routegraph")
    parser.add_argument("--tags", default=DEFAULT_TAGS)
    parser.add_argument("--consolidate", type=float, default=0.0)
    parser.add_argument("--tolerances", default="0,5,10")
    parser.add_argument("--keep-all-components", action="store_true")
    parser.add_argument("--osmnx-only", action="store_true",
                        help="one OSMnx run with --tags/--consolidate, for timing")
    parser.add_argument("--time-json", action="store_true",
                        help="with --osmnx-only: print one JSON line with the counts and the "
                             "seconds of the imports and of the work alone (scripts/compare-peers.sh)")
    args = parser.parse_args()
    if not os.path.exists(args.osm):
        sys.exit(f"{args.osm}: no such file (run from the checkout root or pass --osm)")

    if args.osmnx_only and args.time_json:
        # Timed inside this process: the imports (osmnx and its stack) apart from the work (way
        # selection, graph_from_xml, simplify, component, projection, consolidation, counts).
        wall, cpu = time.perf_counter(), time.process_time()
        import osmnx  # noqa: F401
        import shapely.geometry  # noqa: F401
        import resource
        imports_wall, imports_cpu = time.perf_counter() - wall, time.process_time() - cpu
        rss_imports = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        wall, cpu = time.perf_counter(), time.process_time()
        counts = osmnx_counts(args.osm, args.tags, args.consolidate, args.keep_all_components)
        counts.update(imports_wall_s=round(imports_wall, 3), imports_cpu_s=round(imports_cpu, 3),
                      work_wall_s=round(time.perf_counter() - wall, 3),
                      work_cpu_s=round(time.process_time() - cpu, 3),
                      rss_after_imports_mib=round(rss_imports, 1))
        print(json.dumps(counts))
        return
    if args.osmnx_only:
        start = time.monotonic()
        counts = osmnx_counts(args.osm, args.tags, args.consolidate, args.keep_all_components)
        print(json.dumps(counts), f"({time.monotonic() - start:.2f} s, importing osmnx included)")
        return

    tolerances = [float(t) for t in args.tolerances.split(",")]
    print("| run | nodes | edges (undirected) | length km | degree 3+ | degree 2 | dead ends |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for label, tags in (("pedestrian", DEFAULT_TAGS), ("`--tags highway`", "highway")):
        for keep_all in (False, True):
            scope = "all components" if keep_all else "largest component"
            for tol in tolerances:
                ours = routegraph_counts(args.routegraph, args.osm, tags, tol, keep_all)
                print(row(f"{label}, {scope}, RouteGraph `--consolidate {tol:g}`", ours))
                theirs = osmnx_counts(args.osm, tags, tol, keep_all)
                print(row(f"{label}, {scope}, OSMnx tolerance {tol:g}", theirs))
                if tol > 0:
                    half = osmnx_counts(args.osm, tags, tol / 2, keep_all)
                    print(row(f"{label}, {scope}, OSMnx tolerance {tol / 2:g} "
                              f"(merges within {tol:g} m)", half))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
