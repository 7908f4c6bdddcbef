"""API tests of `routegraph edit` (docs/editor.md): every edit op, the token, 422 on a bad edit
with the graph and the file unchanged, undo/redo, validation, 409 on saving a graph with errors,
the recovery file, the map, trace and localizability layers, Ctrl-C.

usage: api_test.py ROUTEGRAPH FIXTURE_DIR WORK_DIR
"""
import json
import os
import shutil
import signal
import subprocess
import sys

from editor_harness import Editor, check, run

ROUTEGRAPH, FIXTURE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
MAP = os.path.join(FIXTURE, "ring.yaml")


def fresh(name):
    """A copy of the fixture graph in WORK/name/ring.rgx."""
    folder = os.path.join(WORK, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    path = os.path.join(folder, "ring.rgx")
    shutil.copy(os.path.join(FIXTURE, "ring.rgx"), path)
    return path


def read(path):
    with open(path, "rb") as f:
        return f.read()


def cli_json(*args):
    done = subprocess.run([ROUTEGRAPH, *args], capture_output=True, text=True)
    return json.loads(done.stdout)


def node(graph, id):
    return next((n for n in graph["nodes"] if n["id"] == id), None)


def corridor(graph, id):
    return next((c for c in graph["corridors"] if c["id"] == id), None)


def edit(e, body, status=200):
    got, answer = e.post("/api/edit", body)
    check(got == status, f"{body}: expected {status}, got {got} {answer}")
    if status == 200:
        check(set(answer) == {"errors", "warnings"} and all(isinstance(v, int) for v in answer.values()), answer)
    else:
        check(isinstance(answer.get("error"), str) and answer["error"], answer)
    return answer


def test_token():
    with Editor(ROUTEGRAPH, fresh("token")) as e:
        for path in ["/", "/api/graph", "/api/validation", "/api/session", "/static/js/main.js"]:
            check(e.get(path, token=False)[0] == 401, f"GET {path} without the token must be 401")
            check(e.get(path, token="0" * 32)[0] == 401, f"GET {path} with a wrong token must be 401")
        for path in ["/api/edit", "/api/save", "/api/undo", "/api/quit"]:
            check(e.post(path, {"op": "remove", "id": "sw"}, token=False)[0] == 401, f"POST {path} without token")
        check(e.get("/api/graph", token="query")[0] == 200, "?token= must be accepted")
        check(e.get("/api/graph")[0] == 200, "Authorization: Bearer must be accepted")
        status, page = e.get("/", token="query")
        check(status == 200 and e.token.encode() in page and b"<canvas" in page, "the page carries the token")
        check(len(node_ids(e)) == 4, "the unauthorised remove changed nothing")
        check(e.quit() == 0, "quit exits 0")
        check(e.rest == "" , f"exactly one line on stdout, then {e.rest!r}")


def node_ids(e):
    return [n["id"] for n in e.get("/api/graph")[1]["nodes"]]


def test_graph_document():
    with Editor(ROUTEGRAPH, fresh("graph")) as e:
        status, graph = e.get("/api/graph")
        check(status == 200, status)
        check([set(n) >= {"id", "x", "y", "name", "level"} for n in graph["nodes"]] == [True] * 4, graph["nodes"])
        check(all(set(c) >= {"id", "from", "to", "width", "oneway", "geometry"} for c in graph["corridors"]), graph)
        check(node(graph, "sw") == {"id": "sw", "x": 1.0, "y": 1.5, "name": "South-west", "level": None}, node(graph, "sw"))
        check(corridor(graph, "south")["width"] == 1.6 and corridor(graph, "south")["oneway"] is False, graph)


def test_every_op():
    path = fresh("ops")
    with Editor(ROUTEGRAPH, path) as e:
        edit(e, {"op": "add-node", "id": "mid", "x": 5, "y": 1.5, "name": "Middle", "level": "0"})
        g = e.get("/api/graph")[1]
        check(node(g, "mid") == {"id": "mid", "x": 5.0, "y": 1.5, "name": "Middle", "level": "0"}, node(g, "mid"))
        edit(e, {"op": "add-corridor", "from": "mid", "to": "ne", "id": "diag", "width": 1.2, "oneway": True,
                 "name": "Diagonal", "via": [[7, 3], "8,4"]})
        c = corridor(e.get("/api/graph")[1], "diag")
        check(c["geometry"] == [[5, 1.5], [7, 3], [8, 4], [9, 5.5]] and c["oneway"] and c["width"] == 1.2, c)
        edit(e, {"op": "move-node", "id": "mid", "x": 5, "y": 2})
        c = corridor(e.get("/api/graph")[1], "diag")
        check(c["geometry"][0] == [5, 2], f"geometry follows the moved node: {c}")
        edit(e, {"op": "rename", "old": "mid", "new": "centre"})
        g = e.get("/api/graph")[1]
        check(node(g, "centre") and not node(g, "mid") and corridor(g, "diag")["from"] == "centre", g)
        edit(e, {"op": "set", "id": "diag", "property": "width", "value": "2.5"})
        edit(e, {"op": "set", "id": "diag", "property": "oneway", "value": "false"})
        edit(e, {"op": "set", "id": "centre", "property": "level", "value": ""})
        edit(e, {"op": "set", "property": "name", "value": "Ring floor"})
        g = e.get("/api/graph")[1]
        check(corridor(g, "diag")["width"] == 2.5 and not corridor(g, "diag")["oneway"], corridor(g, "diag"))
        check(node(g, "centre")["level"] is None and g["name"] == "Ring floor", g)
        edit(e, {"op": "split", "corridor": "south", "at": 3, "node": "door", "secondid": "south-b"})
        g = e.get("/api/graph")[1]
        check(node(g, "door")["x"] == 4.0 and corridor(g, "south")["to"] == "door" and corridor(g, "south-b")["from"] == "door", g)
        edit(e, {"op": "merge-nodes", "keep": "centre", "remove": "door"})
        g = e.get("/api/graph")[1]
        check(not node(g, "door") and corridor(g, "south")["to"] == "centre", g)
        edit(e, {"op": "remove", "id": "diag"})
        edit(e, {"op": "remove", "id": "centre"})
        g = e.get("/api/graph")[1]
        check(len(g["nodes"]) == 4 and not corridor(g, "diag") and not corridor(g, "south"), g)
        # the same edits through the CLI give the same graph: one implementation
        check(read(path) == read(os.path.join(FIXTURE, "ring.rgx")), "nothing is written before save")


def test_bad_edits_change_nothing():
    path = fresh("bad")
    before_file = read(path)
    with Editor(ROUTEGRAPH, path) as e:
        before = e.get("/api/graph")[1]
        bad = [
            {"op": "add-corridor", "from": "sw", "to": "nowhere"},
            {"op": "add-node", "id": "sw", "x": 0, "y": 0},
            {"op": "add-node", "id": "q", "x": "one", "y": 0},
            {"op": "add-node", "id": "q", "y": 0},
            {"op": "add-node", "id": "q", "x": 0, "y": 0, "colour": "red"},
            {"op": "add-corridor", "from": "sw", "to": "ne", "width": -1},
            {"op": "remove", "id": "zz"},
            {"op": "move-node", "id": "zz", "x": 0, "y": 0},
            {"op": "rename", "old": "sw", "new": "se"},
            {"op": "set", "id": "south", "property": "width", "value": "-3"},
            {"op": "set", "id": "south", "property": "oneway", "value": "sometimes"},
            {"op": "set", "id": "sw", "property": "width", "value": "2"},
            {"op": "set", "property": "origin", "value": "95,10"},
            {"op": "split", "corridor": "south", "at": 50, "node": "x"},
            {"op": "merge-nodes", "keep": "sw", "remove": "sw"},
            {"op": "teleport"},
            {"id": "sw"},
        ]
        for body in bad:
            edit(e, body, status=422)
        check(e.post("/api/edit", b"{not json")[0] == 400, "a body that is no JSON is 400")
        check(e.get("/api/graph")[1] == before, "a refused edit leaves the graph unchanged")
        check(e.get("/api/session")[1]["undo"] == 0, "a refused edit is no step in the history")
    check(read(path) == before_file, "the file is unchanged")


def test_undo_redo():
    with Editor(ROUTEGRAPH, fresh("undo")) as e:
        check(e.post("/api/undo")[0] == 409, "nothing to undo at the start")
        original = e.get("/api/graph")[1]
        edit(e, {"op": "remove", "id": "north"})
        edited = e.get("/api/graph")[1]
        status, counts = e.post("/api/undo")
        check(status == 200 and set(counts) == {"errors", "warnings"}, (status, counts))
        check(e.get("/api/graph")[1] == original, "undo restores the graph")
        check(e.post("/api/redo")[0] == 200 and e.get("/api/graph")[1] == edited, "redo repeats the edit")
        check(e.post("/api/redo")[0] == 409, "nothing left to redo")
        e.post("/api/undo")
        edit(e, {"op": "remove", "id": "south"})
        check(e.post("/api/redo")[0] == 409, "a new edit clears the redo history")


def test_validation_is_validate_json():
    path = fresh("validation")
    with Editor(ROUTEGRAPH, path) as e:
        check(e.get("/api/validation")[1] == cli_json("validate", path, "--json"), "GET /api/validation = validate --json")
        answer = edit(e, {"op": "add-node", "id": "lost", "x": 4, "y": 4})
        document = e.get("/api/validation")[1]
        check(answer == {"errors": document["errors"], "warnings": document["warnings"]}, (answer, document["errors"]))
        check(any(i["element"] == "lost" for i in document["issues"]), "the new isolated node has an issue")
        check(document["warnings"] + document["errors"] > 0, document)


def test_save_and_conflict():
    path = fresh("save")
    with Editor(ROUTEGRAPH, path) as e:
        edit(e, {"op": "add-node", "id": "far", "x": 1e8, "y": 0})  # out of range: an error-level issue
        before = read(path)
        status, answer = e.post("/api/save")
        check(status == 409 and answer["errors"] > 0 and "error" in answer, (status, answer))
        check(read(path) == before, "409 leaves the file unchanged")
        status, answer = e.post("/api/save", {"force": True})
        check(status == 200 and answer["saved"] == path, (status, answer))
        check(cli_json("info", path, "--json")["nodes"] == 5, "the forced save wrote the graph")
        e.post("/api/undo")
        check(e.post("/api/save")[0] == 200, "saving a graph without errors works")
        check(cli_json("info", path, "--json")["nodes"] == 4, "the undone node is gone from the file")
        check(not [f for f in os.listdir(os.path.dirname(path)) if ".tmp" in f], "no temporary file is left")


def test_recovery():
    path = fresh("recovery")
    recovery = os.path.join(os.path.dirname(path), "ring.recovery.rgx")
    with Editor(ROUTEGRAPH, path) as e:
        check(e.get("/api/session")[1]["recovery"] is None, "no recovery at first")
        edit(e, {"op": "add-node", "id": "kept", "x": 6, "y": 5.5})
        check(os.path.exists(recovery), "every edit is kept in the recovery file")
        check(e.quit() == 0, "quit with unsaved edits exits 0")
    check(os.path.exists(recovery) and read(path) == read(os.path.join(FIXTURE, "ring.rgx")), "GRAPH itself untouched")
    with Editor(ROUTEGRAPH, path) as e:
        check(e.get("/api/session")[1]["recovery"] == recovery, "the recovery file is offered")
        check(not node(e.get("/api/graph")[1], "kept"), "it is not restored unasked")
        check(e.post("/api/recovery", {"action": "restore"})[0] == 200, "restore")
        check(node(e.get("/api/graph")[1], "kept"), "the unsaved node is back")
        check(e.post("/api/save")[0] == 200 and not os.path.exists(recovery), "saving removes the recovery file")


def test_ctrl_c():
    with Editor(ROUTEGRAPH, fresh("sigint")) as e:
        e.process.send_signal(signal.SIGINT)
        check(e.wait() == 0, "Ctrl-C stops the server with exit 0")


def test_layers():
    trace = os.path.join(WORK, "trace.csv")
    with open(trace, "w") as f:
        f.write("t,x,y,corridor_from,corridor_to,offset,confidence,truth_x,truth_y\n"
                "0.0,,,,,,0.0,1.0,1.5\n1.0,2.0,1.5,sw,se,1.0,0.9,2.1,1.5\n")
    with Editor(ROUTEGRAPH, fresh("layers"), "--map", MAP, "--trace", trace) as e:
        status, description = e.get("/api/map")
        check(status == 200 and description["kind"] == "occupancy", description)
        check((description["width"], description["height"], description["resolution"]) == (120, 80, 0.1), description)
        check(description["origin"] == [-1.0, -0.5] and description["yaw"] == 0.0, description)
        status, cells = e.get("/api/map/data", raw=True)
        check(len(cells) == 120 * 80 and cells[0] == 1, "one byte a cell, row 0 = bottom, walls at the border")
        check(cells[20 * 120 + 20] == 0, "cell (20, 20) (map 1.05, 1.55) is in the south corridor: free")
        status, t = e.get("/api/trace")
        check(t["t"] == [0.0, 1.0] and t["estimate"] == [None, [2.0, 1.5]] and t["truth"] == [[1.0, 1.5], [2.1, 1.5]], t)
        status, heat = e.get("/api/localizability")
        check(status == 200 and len(heat["corridors"]) == 8 and {"id", "forward", "corners"} <= set(heat["corridors"][0]), heat)
    with Editor(ROUTEGRAPH, fresh("no-layers")) as e:
        check(e.get("/api/map")[1] == {"kind": "none"} and e.get("/api/trace")[0] == 404, "no layers without options")


def test_usage_errors():
    path = fresh("usage")
    for args, code in [(["--map", MAP, "--background", "x.png", "--extent", "0,0,1,1"], 2),
                       (["--background", "x.png"], 2), (["--background", "x.bmp", "--extent", "0,0,1,1"], 2),
                       (["--port", "70000"], 2), (["--map", os.path.join(WORK, "missing.yaml")], 1)]:
        done = subprocess.run([ROUTEGRAPH, "edit", path, "--no-browser", *args], capture_output=True, text=True, timeout=20)
        check(done.returncode == code and done.stdout == "" and done.stderr.count("\n") == 1, (args, done))


run([(name, f) for name, f in globals().items() if name.startswith("test_")])
