#!/usr/bin/env python3
"""The worst cases of design files under 10 KB: generated designs run through every command that
builds the model, each timed and its peak memory read (GNU time). Prints the worst run per
command and every run over the README's bounds (5 s, 1 GB) that was not refused (exit 2).

    cargo build --release && python3 benches/hostile_sweep.py [target/release/tuckplot]

Families: rings of a dome-like zig-zag over N = 3..360, n up to 2 000 and spacings 0.2-14 mm
(the sizes issue 17 swept), few rings far apart (patterns of metres), and the hand-made cases of
issues 17 and 26 in tests/bad/. Every paper the guide accepts is tried at its extremes.
"""

import os
import subprocess
import sys
import tempfile

BIN = sys.argv[1] if len(sys.argv) > 1 else "target/release/tuckplot"
LIMIT_S, LIMIT_KB, MAX_BYTES = 5.0, 1 << 20, 10 * 1024


def ring_design(order, rings, spacing, first=40.0):
    radii, x = [], first
    for k in range(rings):
        radii.append(round(x + (0.0 if k % 2 == 0 else -0.4 * spacing), 3))
        x += spacing
    return (
        f'format = 1\nname = "sweep"\n[shape]\norder = {order}\nphi_deg = 125.0\n'
        f"radii_mm = {radii}\n"
    )


def designs():
    for order in (3, 8, 12, 24, 100, 360):
        for spacing in (0.2, 0.5, 1.0, 4.0, 14.0):
            for rings in (2, 18, 66, 270, 555, 829, 2000):
                if order * rings <= 200_000:
                    yield f"N{order}-n{rings}-d{spacing}", ring_design(order, rings, spacing)
    for order in (3, 8, 360):
        for outer in (300.0, 900.0, 5000.0, 100_000.0):
            text = ring_design(order, 3, outer / 3)
            yield f"N{order}-far{outer:g}", text
    bad = os.path.join(os.path.dirname(__file__), "..", "tests", "bad")
    for name in sorted(os.listdir(bad)):
        path = os.path.join(bad, name)
        if os.path.getsize(path) <= MAX_BYTES:
            with open(path, encoding="utf-8", errors="replace") as f:
                yield "bad/" + name, f.read()


COMMANDS = [
    ("plot", ["plot", "{d}", "--out", "{o}/plot"]),
    ("guide a4", ["guide", "{d}", "--out", "{o}/g.pdf"]),
    ("guide 100x140", ["guide", "{d}", "--paper", "100x140", "--out", "{o}/g.pdf"]),
    ("guide 1000x1000", ["guide", "{d}", "--paper", "1000x1000", "--out", "{o}/g.pdf"]),
    ("inspect --json --segments", ["inspect", "--json", "--segments", "{d}"]),
    ("export fold", ["export", "{d}", "--format", "fold", "--out", "{o}/x.fold"]),
    ("export svg-3d", ["export", "{d}", "--format", "svg-3d", "--out", "{o}/x.3d.svg"]),
    ("export stl", ["export", "{d}", "--format", "stl", "--out", "{o}/x.stl"]),
]


def run(argv):
    with tempfile.NamedTemporaryFile() as t:
        p = subprocess.run(
            ["/usr/bin/time", "-f", "%e %M", "-o", t.name, BIN, *argv],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            timeout=600,
        )
        secs, kb = open(t.name).read().split()[-2:]
    return p.returncode, float(secs), int(kb)


def main():
    worst = {}
    over = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in designs():
            if len(text.encode()) > MAX_BYTES:
                continue
            d = os.path.join(tmp, "d.toml")
            with open(d, "w") as f:
                f.write(text)
            for label, argv in COMMANDS:
                argv = [a.format(d=d, o=tmp) for a in argv]
                rc, secs, kb = run(argv)
                size = len(text.encode())
                key = (label, rc == 2)
                if key not in worst or (secs, kb) > worst[key][:2]:
                    worst[key] = (secs, kb, name, size, rc)
                if rc not in (0, 2) or (rc == 0 and (secs > LIMIT_S or kb > LIMIT_KB)):
                    over.append((label, name, rc, secs, kb))
    print("| command | worst design | bytes | exit | time | peak memory |")
    print("|---|---|---|---|---|---|")
    for (label, refused), (secs, kb, name, size, rc) in sorted(worst.items()):
        print(f"| `{label}` | {name} | {size} | {rc} | {secs:.2f} s | {kb / 1024:.0f} MB |")
    print(f"over the bounds (5 s, 1 GB) or failing: {len(over)}")
    for o in over:
        print("  ", *o)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
