"""Render a tuckplot OBJ preview (surface + fins, creases grouped by kind) to a PNG.

    python3 docs/render_obj.py out/stool/stool.obj docs/folded-preview.png
"""
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection, Line3DCollection

verts, faces, lines, group = [], {}, {}, None
for line in open(sys.argv[1]):
    t = line.split()
    if not t:
        continue
    if t[0] == "v":
        verts.append([float(x) for x in t[1:4]])
    elif t[0] == "g":
        group = t[1]
    elif t[0] == "f":
        faces.setdefault(group, []).append([verts[int(i) - 1] for i in t[1:4]])
    elif t[0] == "l":
        lines.setdefault(group, []).append([verts[int(i) - 1] for i in t[1:3]])
fig = plt.figure(figsize=(6, 5))
ax = fig.add_subplot(projection="3d")
for g, fs in faces.items():
    ax.add_collection3d(Poly3DCollection(fs, facecolors=(0.75, 0.75, 0.75) if g.startswith("fin") else (0.93, 0.93, 0.88), edgecolors="none", alpha=0.9))
for g, colour in [("mountain", "red"), ("valley", "blue"), ("flat", "green"), ("boundary", "black")]:
    if g in lines:
        ax.add_collection3d(Line3DCollection(lines[g], colors=colour, linewidths=0.6))
xs, ys, zs = zip(*verts)
r = max(max(xs) - min(xs), max(ys) - min(ys), max(zs) - min(zs)) / 2
for c, setl in zip([(max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2, (max(zs) + min(zs)) / 2], [ax.set_xlim, ax.set_ylim, ax.set_zlim]):
    setl(c - r, c + r)
ax.view_init(elev=22, azim=35)
ax.set_axis_off()
plt.tight_layout()
plt.savefig(sys.argv[2], dpi=80)
