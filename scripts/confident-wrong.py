#!/usr/bin/env python3
"""Where a localization run is confident but wrong: reads `routegraph check --rows` CSVs and
breaks the confident-but-wrong samples down by how far off they are, whether the truth was on
a corridor at all, whether the estimate's corridor touches the true one (the place right, the
side of the junction wrong), and the confidence they had.

Usage: scripts/confident-wrong.py ROWS.csv...     (one line per file, then the sum)
"""
import csv
import sys


def classify(path):
    rows = list(csv.DictReader(open(path)))
    counts = {"rows": len(rows), "cbw": 0, "3-6 m": 0, "6-15 m": 0, ">15 m": 0, "no true corridor": 0,
              "touching": 0, "conf>=0.9": 0}
    for row in rows:
        if row["localized"] != "1" or row["right"] == "1":
            continue
        counts["cbw"] += 1
        error = float(row["error_m"]) if row["error_m"] else float("inf")
        counts["3-6 m" if error < 6 else "6-15 m" if error < 15 else ">15 m"] += 1
        if not row["true_corridor_from"]:
            counts["no true corridor"] += 1
        elif {row["true_corridor_from"], row["true_corridor_to"]} & {row["corridor_from"], row["corridor_to"]}:
            counts["touching"] += 1
        if float(row["confidence"]) >= 0.9:
            counts["conf>=0.9"] += 1
    return counts


def line(name, c):
    share = lambda k: "{:5.1f}".format(100.0 * c[k] / max(c["rows"], 1))
    of_cbw = lambda k: "{:4.0f}%".format(100.0 * c[k] / max(c["cbw"], 1))
    return "{:50s} cbw {} % | {} | {} | {} | no-corr {} | touching {} | conf>=.9 {}".format(
        name[-50:], share("cbw"), of_cbw("3-6 m"), of_cbw("6-15 m"), of_cbw(">15 m"), of_cbw("no true corridor"),
        of_cbw("touching"), of_cbw("conf>=0.9"))


def main(paths):
    total = None
    print("{:50s} share of samples | of cbw: 3-6 m | 6-15 m | >15 m | ...".format("run"))
    for path in paths:
        c = classify(path)
        print(line(path, c))
        total = c if total is None else {k: total[k] + c[k] for k in c}
    if total and len(paths) > 1:
        print(line("all", total))


if __name__ == "__main__":
    main(sys.argv[1:])
