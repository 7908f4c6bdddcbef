"""Measures the editor on a big graph (docs/performance.md, "The web editor"): per edit, the
server's validation time and the whole POST /api/edit round trip, then in headless Chromium the
time of one full repaint (a pan or zoom frame) and of the page's refresh after an edit.

usage: /usr/bin/python3 measure_speed.py ROUTEGRAPH GRAPH [EDITS]
Works on a copy of GRAPH; only 127.0.0.1 is contacted.
"""
import os
import shutil
import statistics
import sys
import tempfile
import time

from editor_harness import Editor, chromium, settle

routegraph, graph = sys.argv[1], sys.argv[2]
edits = int(sys.argv[3]) if len(sys.argv) > 3 else 20


def summary(name, values):
    values = sorted(values)
    print(f"{name:34s} median {statistics.median(values):7.1f} ms, max {values[-1]:7.1f} ms (n={len(values)})")


with tempfile.TemporaryDirectory() as folder:
    copy = os.path.join(folder, os.path.basename(graph))
    shutil.copy(graph, copy)
    with Editor(routegraph, copy) as e:
        nodes = e.get("/api/graph")[1]["nodes"]
        print(f"{len(nodes)} nodes, {len(e.get('/api/graph')[1]['corridors'])} corridors")
        validation, validation_cpu, round_trip, graph_get = [], [], [], []
        for i in range(edits):
            n = nodes[(i * 97) % len(nodes)]
            start = time.perf_counter()
            status, _ = e.post("/api/edit", {"op": "move-node", "id": n["id"], "x": n["x"] + 0.5, "y": n["y"]})
            round_trip.append((time.perf_counter() - start) * 1000)
            assert status == 200, status
            session = e.get("/api/session")[1]
            validation.append(session["validation_ms"])
            validation_cpu.append(session["validation_cpu_ms"])
            start = time.perf_counter()
            e.get("/api/graph")
            graph_get.append((time.perf_counter() - start) * 1000)
        summary("validation after an edit (server)", validation)
        summary("  its CPU time", validation_cpu)
        summary("POST /api/edit round trip", round_trip)
        summary("GET /api/graph", graph_get)
        chromium_path, driver_path = shutil.which("chromium"), shutil.which("chromedriver")
        if not chromium_path or not driver_path:
            print("no chromium/chromedriver: page timings skipped")
            sys.exit(0)
        driver = chromium(chromium_path, driver_path, 1400, 860)
        try:
            driver.get(e.url)
            settle(driver, 120)
            frames = driver.execute_script("""
                const times = [];
                for (let i = 0; i < 30; ++i) {
                  editor.view.panBy(7, 3);
                  const start = performance.now(); render(editor.view, editor.state); times.push(performance.now() - start);
                }
                editor.view.zoomAt(700, 400, 4);
                for (let i = 0; i < 30; ++i) {
                  editor.view.panBy(7, 3);
                  const start = performance.now(); render(editor.view, editor.state); times.push(performance.now() - start);
                }
                return times;""")
            summary("page: one repaint (pan/zoom frame)", frames)
            refresh = []
            for i in range(10):
                n = nodes[(i * 131) % len(nodes)]
                refresh.append(driver.execute_async_script("""
                    const done = arguments[arguments.length - 1], start = performance.now();
                    editor.edit({op: "move-node", id: arguments[0], x: arguments[1], y: arguments[2]})
                      .then(() => done(performance.now() - start));""", n["id"], n["x"] - 0.5, n["y"]))
            summary("page: edit + refresh (API to repaint)", refresh)
        finally:
            driver.quit()
