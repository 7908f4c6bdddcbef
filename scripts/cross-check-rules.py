#!/usr/bin/env python3
"""How rules for combining the two engines would do, from runs already made: reads the
`check --rows` CSVs that scripts/evaluate-independent.sh writes with EVALUATE_ROWS=1 for
`--engine routeloc` and `--engine shape` on the same drives, and scores each rule per
(building, graph origin): confident-but-wrong share of the samples (mean and max over the
runs) and right share (mean). A sample is right as `check` defines it (on the true corridor or
within 3 m of the truth). This is how the rule of `--engine crosscheck` was chosen
(docs/localization.md, "Cross-checked estimate").

Usage: scripts/cross-check-rules.py RUNS_DIR [MODEL]     (MODEL: acceptance (default), b21)
"""
import csv
import glob
import math
import os
import statistics
import sys

AGREE_M = 3.0


def position(row):
    return (float(row["x"]), float(row["y"]))


def has(row):
    return row["x"] != ""


def confidence(row):
    return float(row["confidence"]) if has(row) else 0.0


def estimate_right(row):
    """Right whatever its confidence (the rows' `right` needs the engine's own threshold)."""
    if not has(row):
        return False
    if "estimate_right" in row:  # rows files of `check` since 2026-12-25 (session 9)
        return row["estimate_right"] == "1"
    if row["right"] == "1" or float(row["error_m"]) <= 3.0:
        return True
    return row["true_corridor_from"] != "" and (row["true_corridor_from"], row["true_corridor_to"]) == (
        row["corridor_from"], row["corridor_to"])


def agree(a, b, radius=AGREE_M):
    return has(a) and has(b) and math.dist(position(a), position(b)) <= radius


# Each rule: (corner row, shape row, state) -> the row reported if confident, else None.
def corners_alone(a, b, state):
    return a if confidence(a) >= 0.5 else None


def shape_alone(a, b, state):
    return b if confidence(b) >= 0.5 else None


def either_agreeing(radius):
    def rule(a, b, state):
        best = a if confidence(a) >= confidence(b) else b
        return best if agree(a, b, radius) and confidence(best) >= 0.5 else None
    return rule


def both_agreeing(a, b, state):
    return a if agree(a, b) and confidence(a) >= 0.5 and confidence(b) >= 0.5 else None


def bounded_by_the_other(a, b, state):
    """P(right at one engine's place) <= 1 - the other's confidence elsewhere."""
    if agree(a, b):
        best = a if confidence(a) >= confidence(b) else b
        return best if confidence(best) >= 0.5 else None
    ca, cb = min(confidence(a), 1 - confidence(b)), min(confidence(b), 1 - confidence(a))
    best, c = (a, ca) if ca >= cb else (b, cb)
    return best if c >= 0.5 else None


def agreeing_then_held(a, b, state):
    """Agreement confirms the corner engine's track; held while that track continues (moves at
    most 2 m per sample) and stays confident."""
    reported = either_agreeing(AGREE_M)(a, b, state)
    previous = state.get("previous")
    state["previous"] = position(a) if has(a) else None
    if reported is not None:
        state["held"] = confidence(a) >= 0.5
        return reported
    if state.get("held") and confidence(a) >= 0.5 and previous and math.dist(position(a), previous) <= 2.0:
        return a
    state["held"] = False
    return None


RULES = [
    ("corner matching alone", corners_alone),
    ("path shape alone", shape_alone),
    ("either confident, the two within 3 m (crosscheck)", either_agreeing(3.0)),
    ("either confident, the two within 6 m", either_agreeing(6.0)),
    ("both confident, within 3 m", both_agreeing),
    ("each bounded by 1 - the other's confidence", bounded_by_the_other),
    ("agreement held along the corner engine's track", agreeing_then_held),
]


def runs_by_row(directory, model):
    groups = {}
    for corners in sorted(glob.glob(os.path.join(directory, "*-%s-*-routeloc.rows.csv" % model))):
        shape = corners.replace("-routeloc.rows.csv", "-shape.rows.csv")
        if not os.path.exists(shape):
            continue
        name = os.path.basename(corners).split("-%s-" % model)[0]
        groups.setdefault(name, []).append((corners, shape))
    return groups


def main(directory, model="acceptance"):
    groups = runs_by_row(directory, model)
    if not groups:
        sys.exit("no pairs of routeloc and shape rows files for model %s in %s" % (model, directory))
    print("| rule | " + " | ".join(groups) + " |")
    print("| --- |" + " ---: |" * len(groups))
    loaded = {name: [(list(csv.DictReader(open(a))), list(csv.DictReader(open(b)))) for a, b in pairs]
              for name, pairs in groups.items()}
    for title, rule in RULES:
        cells = []
        for name, runs in loaded.items():
            wrong, right = [], []
            for corner_rows, shape_rows in runs:
                state, w, r = {}, 0, 0
                for a, b in zip(corner_rows, shape_rows):
                    if a["t"] != b["t"]:
                        sys.exit("rows of %s do not pair up" % name)
                    reported = rule(a, b, state)
                    if reported is None:
                        continue
                    if estimate_right(reported):
                        r += 1
                    else:
                        w += 1
                wrong.append(100.0 * w / len(corner_rows))
                right.append(100.0 * r / len(corner_rows))
            cells.append("%.1f / %.1f / %.1f" % (statistics.mean(wrong), max(wrong), statistics.mean(right)))
        print("| %s | %s |" % (title, " | ".join(cells)))
    print("\nCells: confident but wrong, mean / max over the runs, then right (mean), % of the samples.")


if __name__ == "__main__":
    main(*sys.argv[1:])
