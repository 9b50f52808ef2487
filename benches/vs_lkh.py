"""Our pen-up travel against LKH-3 (PyPI `elkai`), a near-optimal TSP solver, on the same strokes.

Usage: python3 benches/vs_lkh.py DIR/CASE-ours.svg   (DIR from `TUCKPLOT_TRAVEL_DIR=DIR cargo
bench --bench pipeline`; `python3 -m pip install elkai numpy` first). Small cases only: the
distance matrix is dense (a few thousand strokes at most; `vs_lkh_sparse.py` for bigger layers).

Each layer is a TSP over the stroke ends plus a start node (where the pen is) and a finish node
(the park position on the last layer, anywhere on earlier ones). The two ends of a stroke, and
start and finish, are joined by forced edges (cost 0; every other edge costs its length plus a
constant larger than any length), so the tour takes each stroke whole. Travel is the sum of the
non-forced edges. LKH's tours are near-optimal, not proven optimal.
"""
import math
import re
import sys
import time

import elkai
import numpy as np

text = open(sys.argv[1]).read()
layers = [L for L in re.split(r'<g inkscape:groupmode="layer"', text)[1:] if ' d="' in L]
pos = np.array([0.0, 0.0])
total_ours = total_lkh = 0.0
for li, layer in enumerate(layers):
    strokes = [list(map(float, re.findall(r"[-\d.]+", d))) for d in re.findall(r' d="([^"]+)"', layer)]
    ends = [((s[0], s[1]), (s[-2], s[-1])) for s in strokes]
    last = li == len(layers) - 1
    # Ours: the file's order.
    ours, p = 0.0, pos.copy()
    for a, b in ends:
        ours += math.dist(p, a)
        p = np.array(b)
    if last:
        ours += math.dist(p, (0.0, 0.0))
    # Nodes: 0 start, 1 finish, then the two ends of every stroke.
    pts = np.array([tuple(pos), (0.0, 0.0)] + [q for e in ends for q in e])
    dist = np.sqrt(((pts[:, None, :] - pts[None, :, :]) ** 2).sum(-1))
    if not last:
        dist[1, :] = dist[:, 1] = 0.0  # a free finish
    big = 2 * dist.max() + 1.0
    cost = dist + big
    for k in range(len(ends)):
        i, j = 2 + 2 * k, 3 + 2 * k
        cost[i, j] = cost[j, i] = 0.0
    cost[0, 1] = cost[1, 0] = 0.0
    np.fill_diagonal(cost, 0.0)
    t0 = time.time()
    tour = elkai.DistanceMatrix(np.rint(cost * 10).astype(np.int64).tolist()).solve_tsp(runs=3)
    seconds = time.time() - t0
    cycle = tour[:-1] if tour[0] == tour[-1] else tour
    lkh = 0.0
    for a, b in zip(cycle, cycle[1:] + cycle[:1]):
        forced = {a, b} == {0, 1} or (a >= 2 and b >= 2 and (a - 2) // 2 == (b - 2) // 2)
        if not forced:
            lkh += dist[a, b]
    print(f"layer {li}: {len(ends)} strokes, ours {ours:.0f} mm, LKH {lkh:.0f} mm ({seconds:.0f} s)")
    total_ours += ours
    total_lkh += lkh
    pos = p
print(f"total ours {total_ours:.0f}, LKH {total_lkh:.0f}, ours/LKH {total_ours / total_lkh:.3f}")
