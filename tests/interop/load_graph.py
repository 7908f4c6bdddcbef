#!/usr/bin/python3
"""Load a RouteGraph GraphML export with osmnx.load_graphml and its node-link export with
networkx.node_link_graph; compare node and edge counts and total length with `routegraph info
--json` of the graph they came from. Exit 0 when they agree, 1 otherwise (with the figures).

Usage: load_graph.py INFO.json GRAPH.graphml GRAPH.node-link.json
"""
import json
import math
import sys

import networkx as nx
import osmnx as ox


def main():
    info_path, graphml, node_link = sys.argv[1:4]
    with open(info_path) as f:
        info = json.load(f)
    expected_edges = 2 * info["physical_corridors"] - info["oneway_corridors"]
    failures = []

    G = ox.load_graphml(graphml)
    length = sum(d["length"] for _, _, d in G.edges(data=True) if not d["reversed"])
    if not G.graph["crs"].startswith("epsg:326") and not G.graph["crs"].startswith("epsg:327"):
        failures.append(f"graphml crs {G.graph['crs']!r} is not a UTM zone")
    if not ox.projection.is_projected(G.graph["crs"]):
        failures.append(f"graphml crs {G.graph['crs']!r} is not projected")
    if not all(isinstance(n, int) for n in G.nodes):
        failures.append("graphml node ids are not integers")
    geometries = sum(1 for _, _, d in G.edges(data=True) if d["geometry"].geom_type == "LineString")
    checks = [("graphml nodes", G.number_of_nodes(), info["nodes"]),
              ("graphml edges", G.number_of_edges(), expected_edges),
              ("graphml LineString geometries", geometries, expected_edges)]
    with open(node_link) as f:
        data = json.load(f)
    H = nx.node_link_graph(data)
    nl_length = sum(d["length"] for _, _, d in H.edges(data=True) if not d["reversed"])
    checks += [("node-link nodes", H.number_of_nodes(), info["nodes"]),
               ("node-link edges", H.number_of_edges(), expected_edges),
               ("node-link 'edges' == 'links'", data["edges"] == data["links"], True)]
    for name, got, want in checks:
        if got != want:
            failures.append(f"{name}: {got}, expected {want}")
    for name, got in (("graphml", length), ("node-link", nl_length)):
        if not math.isclose(got, info["total_length_m"], rel_tol=1e-9, abs_tol=1e-6):
            failures.append(f"{name} total length {got:.6f} m, expected {info['total_length_m']:.6f} m")
    print(f"{graphml}: osmnx {ox.__version__}, networkx {nx.__version__}: {G.number_of_nodes()} nodes, "
          f"{G.number_of_edges()} edges, {length:.3f} m (expected {info['nodes']}, {expected_edges}, "
          f"{info['total_length_m']:.3f} m)")
    for failure in failures:
        print("FAIL:", failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
