#!/usr/bin/python3
"""Growth exponents of the runs recorded by scripts/scaling.sh (docs/performance.md).

Usage: /usr/bin/python3 scripts/fit-growth.py RAW.tsv
RAW.tsv: lines `command<TAB>size index<TAB>N<TAB>wall s<TAB>cpu s<TAB>peak RSS KiB<TAB>load`.
Prints a Markdown table: per command and size the median CPU s (user + sys), median wall s and
median peak RSS MiB; the exponent b of cpu = a * N^b fitted by least squares on log cpu against
log N over all sizes, the same for memory, and the slope between the two largest sizes (the
asymptotic part: at the smallest size process start-up, about 5 ms, is a large share).
A command is flagged (**) when either CPU exponent exceeds 1.15 (worse than O(N log N) over a
decade: N log N gives 1 + 1 / ln N, 1.07-1.11 from 10^4 to 10^6). CPU times are rounded to 10 ms by
/usr/bin/time; a median of 0 is taken as 5 ms for the fit.
"""

import collections
import statistics
import sys

import numpy as np

FLAG = 1.15


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    runs = collections.defaultdict(list)
    order = []
    loads = []
    with open(sys.argv[1]) as f:
        for line in f:
            name, size, n, wall, cpu, rss, load = line.rstrip("\n").split("\t")
            if name not in order:
                order.append(name)
            runs[(name, int(size))].append((int(n), float(wall), float(cpu), int(rss) / 1024.0, float(load)))
            loads.append(float(load))
    sizes = sorted({s for _, s in runs})
    head = ["command"] + [f"size {s}: N / CPU s / wall s / MiB" for s in sizes]
    print("| " + " | ".join(head + ["CPU exp. (fit)", "CPU exp. (last step)", "memory exp."]) + " |")
    print("| --- " * len(sizes) + "| --- | ---: | ---: | ---: |")
    flagged = []
    for name in order:
        points = []
        cells = []
        for s in sizes:
            values = runs.get((name, s))
            if not values:
                cells.append("")
                continue
            n = values[0][0]
            wall = statistics.median(v[1] for v in values)
            cpu = statistics.median(v[2] for v in values)
            rss = statistics.median(v[3] for v in values)
            points.append((n, max(cpu, 0.005), rss))
            cells.append(f"{n:,} / {cpu:.2f} / {wall:.2f} / {rss:.0f}")
        if len(points) >= 2:
            logn = np.log([p[0] for p in points])
            cpu_exp = np.polyfit(logn, np.log([p[1] for p in points]), 1)[0]
            mem_exp = np.polyfit(logn, np.log([p[2] for p in points]), 1)[0]
            last = np.log(points[-1][1] / points[-2][1]) / np.log(points[-1][0] / points[-2][0])
            mark = " **" if max(cpu_exp, last) > FLAG else ""
            if mark:
                flagged.append(name)
            tail = [f"{cpu_exp:.2f}{mark}", f"{last:.2f}", f"{mem_exp:.2f}"]
        else:
            tail = ["", "", ""]
        print("| " + " | ".join([name] + cells + tail) + " |")
    print()
    print(f"Load average (1 min) before the runs: {min(loads):.1f}-{max(loads):.1f}, "
          f"median {statistics.median(loads):.1f}. Flagged (CPU exponent > {FLAG}): "
          + (", ".join(flagged) if flagged else "none"))


if __name__ == "__main__":
    main()
