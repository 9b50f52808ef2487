#!/usr/bin/env python3
"""Put a tiled plot's pieces back together from its cutter SVGs and manifest: every piece's
front and back scores and its cut, in the crease pattern's frame (the manifest's `pieces`),
with its glue laps shaded. Writes one SVG to look at; exits 1 where a piece's cut is not closed
or a cut runs outside its piece and laps.

usage: reassemble.py PLOT_DIR MARGIN_MM OUT.svg"""
import json, re, sys
from pathlib import Path

folder, margin, out = Path(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
m = json.loads((folder / "manifest.json").read_text())
W, H = m["sheet_mm"]
flip = m["flip_axis"]


def paths(svg, group):
    """(points, closed) of one layer group, sheet frame (y up)."""
    text = svg.read_text()
    g = re.search(r'<g id="%s"[^>]*>(.*?)</g>' % group, text, re.S)
    if not g:
        return []
    out = []
    for d in re.findall(r'd="([^"]+)"', g.group(1)):
        pts = [(float(x), H - float(y)) for x, y in re.findall(r"(-?[\d.]+),(-?[\d.]+)", d)]
        out.append((pts, d.strip().endswith("Z")))
    return out


def unmirror(p):
    x, y = p
    return (W - x, y) if flip == "vertical" else (x, H - y)


bad = []
parts = []
colours = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02"]
for k, piece in enumerate(m["pieces"]):
    pid = piece["id"]
    rects = [piece["rect_mm"]] + [l["rect_mm"] for l in piece["laps_mm"]]
    lo = (min(r[0] for r in rects), min(r[1] for r in rects))
    to_cp = lambda p: (p[0] - margin + lo[0], p[1] - margin + lo[1])
    colour = colours[k % len(colours)]
    name = m["name"]
    for lap in piece["laps_mm"]:
        x0, y0, x1, y1 = lap["rect_mm"]
        parts.append(f'<rect x="{x0}" y="{-y1}" width="{x1-x0}" height="{y1-y0}" fill="{colour}" fill-opacity="0.35"/>')
    layers = [
        (f"{name}-front-{pid}.svg", "SCORE_MOUNTAIN", "#ff0000", False),
        (f"{name}-front-{pid}.svg", "CHECK_MARKS", "#000000", False),
        (f"{name}-back-{pid}.svg", "SCORE_VALLEY", "#0000ff", True),
        (f"{name}-cut-{pid}.svg", "CUT", colour, True),
    ]
    for file, group, stroke, mirrored in layers:
        f = folder / file
        if not f.exists():
            continue
        for pts, closed in paths(f, group):
            cp = [to_cp(unmirror(p) if mirrored else p) for p in pts]
            if group == "CUT":
                if not closed:
                    bad.append(f"{pid}: an open cut")
                for x, y in cp:
                    inside = any(r[0] - 0.01 <= x <= r[2] + 0.01 and r[1] - 0.01 <= y <= r[3] + 0.01 for r in rects)
                    if not inside:
                        bad.append(f"{pid}: cut point {x:.2f},{y:.2f} outside its piece")
                        break
            d = "M" + " L".join(f"{x:.3f},{-y:.3f}" for x, y in cp) + (" Z" if closed else "")
            width = 0.9 if group == "CUT" else 0.35
            parts.append(f'<path d="{d}" fill="none" stroke="{stroke}" stroke-width="{width}"/>')
    x0, y0, x1, y1 = piece["rect_mm"]
    parts.append(f'<text x="{(x0+x1)/2}" y="{-(y0+y1)/2}" font-size="14" fill="{colour}">{pid}</text>')

xs = [v for p in m["pieces"] for v in (p["rect_mm"][0], p["rect_mm"][2])]
ys = [v for p in m["pieces"] for v in (p["rect_mm"][1], p["rect_mm"][3])]
pad = 20
Path(out).write_text(
    f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{min(xs)-pad} {-max(ys)-pad} {max(xs)-min(xs)+2*pad} {max(ys)-min(ys)+2*pad}">'
    + '<rect x="-1000" y="-1000" width="3000" height="3000" fill="white"/>' + "".join(parts) + "</svg>\n")
for b in bad:
    print(b)
sys.exit(1 if bad else 0)
