#!/usr/bin/python3
"""Inputs whose segments overlap along one straight line without being consecutive (issue #16,
docs/robustness.md "Bounded work and limits"), deterministic.

Usage: make-overlap-inputs.py KIND N OUT
  prefix       OSM: N two-point ways, way k from node 0 to node k (nodes 1.1 m apart northwards
               along lon -97.73 from lat 30.39): each overlaps every shorter one.
  shifted      OSM: N two-point ways, way k from node k to node k + N, all northwards.
  detour       OSM: one way with refs 0 1 X 0 2 X ... 0 N X (X about 30 m east of node 0): the
               way leaves the line between its overlapping segments 0 -> k.
  svg-prefix   SVG: N <line>s from y = 0 to y = 1.1 (k + 1) (1 user unit = 1 m).
  svg-shifted  SVG: N <line>s from y = 1.1 k to y = 1.1 (k + N).
Time them with `/usr/bin/time -f "%e s %M KB" routegraph import osm|svg OUT -o OUT.rgx --quiet`.
"""
import sys


def svg(kind, n):
    yield '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="20000" viewBox="0 0 100 20000">'
    yield '<line id="scale" x1="0" y1="19990" x2="100" y2="19990" data-length-m="100" data-centreline="false"/>'
    for k in range(n):
        a, b = (0, k + 1) if kind == 'svg-prefix' else (k, k + n)
        yield f'<line id="l{k}" x1="50" y1="{a * 1.1:.1f}" x2="50" y2="{b * 1.1:.1f}"/>'
    yield '</svg>'


def osm(kind, n):
    yield '<?xml version="1.0" encoding="UTF-8"?>'
    yield '<osm version="0.6">'
    count = 2 * n + 1 if kind == 'shifted' else n + 1
    for k in range(count):
        yield f'<node id="{k + 1}" lat="{30.39 + k * 0.00001:.9f}" lon="-97.7300"/>'
    x = count + 1
    yield f'<node id="{x}" lat="30.39" lon="-97.7297"/>'
    tag = '<tag k="highway" v="footway"/>'
    if kind == 'prefix':
        for k in range(1, n + 1):
            yield f'<way id="{k}"><nd ref="1"/><nd ref="{k + 1}"/>{tag}</way>'
    elif kind == 'shifted':
        for k in range(n):
            yield f'<way id="{k + 1}"><nd ref="{k + 1}"/><nd ref="{k + n + 1}"/>{tag}</way>'
    else:
        refs = ''.join(f'<nd ref="1"/><nd ref="{k + 1}"/><nd ref="{x}"/>' for k in range(1, n + 1))
        yield f'<way id="1">{refs}<nd ref="1"/>{tag}</way>'
    yield '</osm>'


def main():
    kinds = ('prefix', 'shifted', 'detour', 'svg-prefix', 'svg-shifted')
    if len(sys.argv) != 4 or sys.argv[1] not in kinds or not sys.argv[2].isdigit() or int(sys.argv[2]) < 1:
        sys.exit(__doc__)
    kind, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    lines = svg(kind, n) if kind.startswith('svg') else osm(kind, n)
    with open(out, 'w') as f:
        f.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    main()
