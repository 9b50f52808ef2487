"""Side-by-side pen-up travel: our ordering against vpype's linemerge / linesort (--two-opt).

Reads the cases written by `TUCKPLOT_TRAVEL_DIR=DIR cargo bench --bench pipeline`: for each,
`CASE.svg` (our strokes, dashes included, shuffled), `CASE-ours.svg` (our order) and `CASE.json` (our
time, figures and the travel lower bound). Travel counts the legs from and back to the origin
(0, 0) for both tools, in the same coordinates. Prints a table of ratios.
"""
import json, os, subprocess, sys, tempfile, time

import numpy as np
import vpype as vp


def stats(path):
    doc = vp.read_multilayer_svg(path, quantization=0.05)
    pos = 0j
    travel, lifts = 0.0, 0
    for layer_id in sorted(doc.layers):
        for line in doc.layers[layer_id]:
            if len(line) == 0:
                continue
            travel += abs(line[0] - pos)
            pos = line[-1]
            lifts += 1
    travel += abs(pos)
    return travel / 96 * 25.4, lifts  # vpype works in CSS pixels


def vpype_run(src, commands):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.svg")
        t = time.perf_counter()
        subprocess.run(["vpype", "read", src] + commands + ["write", out], check=True, capture_output=True)
        return time.perf_counter() - t, stats(out)


rows = []
folder = sys.argv[1]
for name in sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".json")):
    ours = json.load(open(os.path.join(folder, name + ".json")))
    src = os.path.join(folder, name + ".svg")
    our_travel, our_lifts = stats(os.path.join(folder, name + "-ours.svg"))
    t_sort, (sort_travel, sort_lifts) = vpype_run(src, ["linemerge", "linesort"])
    t_two, (two_travel, two_lifts) = vpype_run(src, ["linemerge", "linesort", "--two-opt"])
    # linemerge's default tolerance (0.05 mm) bridges real gaps between strokes (it adds the
    # connecting segment); ours joins only ends that coincide. Lifts at a 0.001 mm tolerance:
    _, (_, exact_lifts) = vpype_run(src, ["linemerge", "--tolerance", "0.001mm", "linesort"])
    rows.append((name, ours, our_travel, our_lifts, t_sort, sort_travel, sort_lifts, t_two, two_travel, two_lifts, exact_lifts))

print(f"{'case':<14} {'ours mm':>10} {'lower':>10} {'linesort':>10} {'2-opt':>10} {'ours/sort':>9} {'ours/2opt':>9} {'ours/LB':>8} {'lifts o/s':>10} {'pen lifts':>9} {'vp 1um':>7} {'ours ms':>8} {'2opt s':>7}")
for name, ours, ot, ol, ts, st, sl, t2, tt, tl, el in rows:
    lb = ours["lower_bound"]
    print(f"{name:<14} {ot:>10.0f} {lb:>10.0f} {st:>10.0f} {tt:>10.0f} {ot / st:>9.3f} {ot / tt:>9.3f} {ot / lb if lb else float('nan'):>8.3f} {ol:>4}/{sl:<5} {ours['pen_lifts']:>9} {el:>7} {ours['ours_ms']:>8.1f} {t2:>7.2f}")
