#!/usr/bin/python3
"""Compare `routegraph import osm --network P` with OSMnx's network_type=P (issue 14, docs/importers.md).

The OSMnx side uses OSMnx's own way filter: the Overpass filter string of the installed OSMnx
(`_get_osm_filter(network_type)`) is applied to the ways of the file (Overpass semantics:
["k"] needs the key, ["k"!~"re"] passes when the key is absent or re does not match anywhere
in the value), the passing ways and their nodes are written to a temporary file, and
`osmnx.graph_from_xml(simplify=True, retain_all=False)` builds the graph (the largest weakly
connected component, as RouteGraph keeps the largest component by default). Figures: ways
passing the filter, nodes, undirected edges (`ox.get_undirected`) and their total `length`;
RouteGraph: ways passing its filter (ways read minus "filtered by tags"), nodes, corridors and
total length from `--report-json`.

Usage, from the checkout root (needs Debian's python3-osmnx):
  /usr/bin/python3 scripts/compare-osmnx-networks.py [--osm FILE] [--routegraph BIN] [--networks walk,bike,drive,all]
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import importlib.util

CLAUSE = re.compile(r'\["([^"]+)"(?:(!?~)"([^"]*)")?\]')


# filtered_osm() of scripts/compare-osmnx.py (the file name has a hyphen: loaded by path).
_spec = importlib.util.spec_from_file_location("compare_osmnx", os.path.join(os.path.dirname(__file__), "compare-osmnx.py"))
COMPARE = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(COMPARE)


def osmnx_filter(network):
    """The installed OSMnx's filter for `network`, as (key, op, regex) clauses."""
    try:
        from osmnx._overpass import _get_osm_filter  # OSMnx >= 1.3
    except ImportError:
        from osmnx.downloader import _get_osm_filter  # Debian 12: OSMnx 1.2.3
    text = _get_osm_filter(network)
    clauses = [(m.group(1), m.group(2), m.group(3)) for m in CLAUSE.finditer(text)]
    if "".join(m.group(0) for m in CLAUSE.finditer(text)) != text:
        sys.exit(f"cannot read OSMnx's filter {text!r}")
    return clauses


def passes(tags, clauses):
    for key, op, regex in clauses:
        value = tags.get(key)
        if op is None and value is None:
            return False
        if op == "~" and (value is None or not re.search(regex, value)):
            return False
        if op == "!~" and value is not None and re.search(regex, value):
            return False
    return True


def osmnx_counts(path, network):
    import osmnx as ox

    clauses = osmnx_filter(network)
    kept = []

    def keep(tags, refs):
        if not passes(tags, clauses):
            return False
        kept.append(refs)
        return True

    work = COMPARE.filtered_osm(path, keep)
    try:
        graph = ox.graph_from_xml(work, bidirectional=False, simplify=True, retain_all=False)
    finally:
        os.remove(work)
    undirected = ox.get_undirected(graph)
    length = sum(data["length"] for _, _, data in undirected.edges(data=True))
    return {"ways": len(kept), "nodes": undirected.number_of_nodes(), "edges": undirected.number_of_edges(),
            "length_m": length}


def routegraph_counts(binary, path, network):
    with tempfile.TemporaryDirectory() as tmp:
        out, report = os.path.join(tmp, "out.rgx"), os.path.join(tmp, "report.json")
        subprocess.run([binary, "--quiet", "import", "osm", path, "-o", out, "--report-json", report,
                        "--network", network], check=True)
        with open(report) as f:
            data = json.load(f)
    ways = data["ways_read"] - data["ways_dropped"].get("filtered by tags", 0)
    return {"ways": ways, "nodes": data["nodes"], "edges": data["corridors"], "length_m": data["total_length_m"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--osm", default="../shared/data/osm/pickle-research-campus.osm")
    parser.add_argument("--routegraph", default="build/editor-cli/routegraph")
    parser.add_argument("--networks", default="walk,bike,drive,all")
    args = parser.parse_args()
    if not os.path.exists(args.osm):
        sys.exit(f"{args.osm}: no such file (run from the checkout root or pass --osm)")
    import osmnx
    print(f"OSMnx {osmnx.__version__}, {os.path.basename(args.osm)}\n")
    print("| preset | tool | ways passing the filter | nodes | edges / corridors | length km |")
    print("| --- | --- | ---: | ---: | ---: | ---: |")
    for network in args.networks.split(","):
        for tool, counts in (("RouteGraph", routegraph_counts(args.routegraph, args.osm, network)),
                             ("OSMnx", osmnx_counts(args.osm, network))):
            print(f"| {network} | {tool} | {counts['ways']:,} | {counts['nodes']:,} | {counts['edges']:,} "
                  f"| {counts['length_m'] / 1000:.1f} |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
