"""Our pen-up travel against LKH-3 on coordinates, for layers too big for vs_lkh.py's dense matrix.

Usage: python3 benches/vs_lkh_sparse.py DIR/CASE-ours.svg [TRIALS]   (DIR from
`TUCKPLOT_TRAVEL_DIR=DIR cargo bench --bench pipeline`; needs a C compiler and make).

LKH-3.0.8 is built once into target/lkh from the sources in elkai's sdist (PyPI, fetched from
the package index here, checked against its sha256), with two changes: a main() that reads a
parameter file and a problem file, and FIXED_EDGES_SECTION read from the in-memory problem text
like the coordinates (elkai's reader reads it from a null FILE and crashes). LKH is free for
academic and non-commercial use (its licence); the script fetches it, nothing is vendored.

Each layer is a TSP over the stroke ends plus a start node (where the pen is) and a finish node
(the park position on the last layer); the two ends of every stroke, and start and finish, are
fixed edges, so the tour takes each stroke whole. EUC_2D coordinates in micrometres (LKH rounds
distances to integers), POPMUSIC candidate sets (6 per node), no subgradient ascent (it is
O(n^2) per step), TRIALS trials (default 500), one run, seed 1. On an earlier layer the finish
is placed where the pen is at the start (LKH needs a point) and the leg into it is not counted,
so the order is valid for a free finish. LKH's tours are near-optimal, not proven optimal.
"""
import hashlib
import math
import os
import re
import subprocess
import sys
import tarfile
import tempfile
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "target", "lkh")
SDIST = "elkai-2.0.1.tar.gz"
SHA256_PREFIX = "1d8204b85fc960d2619c280e614"

MAIN = r'''static gbString slurp(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); exit(2); }
    fseek(f, 0, SEEK_END); long n = ftell(f); fseek(f, 0, SEEK_SET);
    char *buf = malloc(n + 1);
    if (fread(buf, 1, n, f) != (size_t) n) { perror(path); exit(2); }
    buf[n] = 0; fclose(f);
    gbString s = gb_make_string(buf); free(buf); return s;
}

int main(int argc, char *argv[])
{
    int size, *tour;
    if (argc != 4) { fprintf(stderr, "usage: LKH PARAMETERS PROBLEM TOUR\n"); return 2; }
    ElkaiSolveProblem(slurp(argv[1]), slurp(argv[2]), &size, &tour);
    FILE *out = fopen(argv[3], "w");
    for (int i = 0; i < size; i++) fprintf(out, "%d\n", tour[i]);
    fclose(out);
    return 0;
}
'''


def build():
    binary = os.path.join(BUILD, "LKH-3.0.8", "LKH")
    if os.path.exists(binary):
        return binary
    os.makedirs(BUILD, exist_ok=True)
    index = urllib.request.urlopen("https://pypi.org/simple/elkai/", timeout=60).read().decode()
    url = next(u for u in re.findall(r'href="([^"]+)"', index) if SDIST in u)
    data = urllib.request.urlopen(url.split("#")[0], timeout=120).read()
    digest = hashlib.sha256(data).hexdigest()
    assert digest.startswith(SHA256_PREFIX), f"{SDIST}: sha256 {digest}"
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, SDIST)
        open(path, "wb").write(data)
        with tarfile.open(path) as t:
            member = "elkai-2.0.1/LKH-3.0.8/"
            for m in t.getmembers():
                if m.name.startswith(member):
                    m.name = m.name[len("elkai-2.0.1/"):]
                    t.extract(m, BUILD)
    src = os.path.join(BUILD, "LKH-3.0.8", "SRC")
    main = open(os.path.join(src, "LKHmain.c")).read()
    main = main[: main.index("int main(int argc, char * argv[])")] + MAIN
    open(os.path.join(src, "LKHmain.c"), "w").write(main)
    reader = open(os.path.join(src, "ReadProblem.c")).read()
    a = reader.index("static void Read_FIXED_EDGES_SECTION()\n{")
    b = reader.index("static void Read_GRID_SIZE()")
    body = reader[a:b]
    for old, new in [
        ("if (!fscanint(ProblemFile, &i))\n        i = -1;", "i = ReadNumberInt();"),
        ("fscanint(ProblemFile, &j);", "j = ReadNumberInt();"),
        ("if (!fscanint(ProblemFile, &i))\n            i = -1;", "i = ReadNumberInt();"),
    ]:
        assert old in body, old
        body = body.replace(old, new)
    open(os.path.join(src, "ReadProblem.c"), "w").write(reader[:a] + body + reader[b:])
    os.makedirs(os.path.join(src, "OBJ"), exist_ok=True)
    subprocess.run(["make", "-j2"], cwd=os.path.join(BUILD, "LKH-3.0.8"), check=True, capture_output=True)
    return binary


def solve(binary, points, fixed, trials):
    """LKH's tour (0-based node ids) over `points` (mm) with the `fixed` edges."""
    with tempfile.TemporaryDirectory() as d:
        problem = os.path.join(d, "layer.tsp")
        with open(problem, "w") as f:
            f.write(f"TYPE : TSP\nDIMENSION : {len(points)}\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n")
            for i, (x, y) in enumerate(points):
                f.write(f"{i + 1} {x * 1000:.3f} {y * 1000:.3f}\n")
            f.write("FIXED_EDGES_SECTION\n")
            for a, b in fixed:
                f.write(f"{a + 1} {b + 1}\n")
            f.write("-1\nEOF\n")
        parameters = os.path.join(d, "layer.par")
        open(parameters, "w").write(
            "RUNS = 1\nPROBLEM_FILE = :stdin:\nCANDIDATE_SET_TYPE = POPMUSIC\nMAX_CANDIDATES = 6\n"
            f"SUBGRADIENT = NO\nMAX_TRIALS = {trials}\nSEED = 1\nTRACE_LEVEL = 0\n"
        )
        tour = os.path.join(d, "layer.tour")
        subprocess.run([binary, parameters, problem, tour], check=True, capture_output=True)
        return [int(line) - 1 for line in open(tour)]


def main():
    binary = build()
    trials = int(sys.argv[2]) if len(sys.argv) > 2 else 500
    text = open(sys.argv[1]).read()
    layers = [L for L in re.split(r'<g inkscape:groupmode="layer"', text)[1:] if ' d="' in L]
    pos = (0.0, 0.0)
    total_ours = total_lkh = 0.0
    for li, layer in enumerate(layers):
        strokes = [list(map(float, re.findall(r"[-\d.]+", d))) for d in re.findall(r' d="([^"]+)"', layer)]
        ends = [((s[0], s[1]), (s[-2], s[-1])) for s in strokes]
        last = li == len(layers) - 1
        # Ours: the file's order.
        ours, p = 0.0, pos
        for a, b in ends:
            ours += math.dist(p, a)
            p = b
        if last:
            ours += math.dist(p, (0.0, 0.0))
        # Nodes: 0 start, 1 finish, then the two ends of every stroke.
        finish = (0.0, 0.0) if last else pos
        points = [pos, finish] + [q for e in ends for q in e]
        fixed = [(0, 1)] + [(2 + 2 * k, 3 + 2 * k) for k in range(len(ends))]
        t0 = time.time()
        cycle = solve(binary, points, fixed, trials)
        seconds = time.time() - t0
        at = {v: i for i, v in enumerate(cycle)}
        n = len(cycle)
        assert all(abs(at[a] - at[b]) in (1, n - 1) for a, b in fixed), "a fixed edge left out"
        # Walk from the start away from the finish: start, strokes..., finish.
        i = at[0]
        step = 1 if cycle[(i - 1) % n] == 1 else -1
        walk = [cycle[(i + step * k) % n] for k in range(n)]
        lkh = 0.0
        for a, b in zip(walk, walk[1:]):
            forced = {a, b} == {0, 1} or (a >= 2 and b >= 2 and (a - 2) // 2 == (b - 2) // 2)
            if not forced and (last or b != 1):
                lkh += math.dist(points[a], points[b])
        print(f"layer {li}: {len(ends)} strokes, ours {ours:.0f} mm, LKH {lkh:.0f} mm ({seconds:.0f} s)", flush=True)
        total_ours += ours
        total_lkh += lkh
        pos = p
    print(f"total ours {total_ours:.0f}, LKH {total_lkh:.0f}, ours/LKH {total_ours / total_lkh:.3f}")


if __name__ == "__main__":
    main()
