#!/usr/bin/env python3
"""An independent rerun of a `tuckplot load --case` file in MERLIN2's formulation.

Written from the papers, not from tuckplot's code: Liu and Paulino, "Nonlinear mechanics of
non-rigid origami" (Proc. R. Soc. A 2017) and "Highly efficient nonlinear structural analysis
of origami assemblages using the MERLIN2 software" (Origami^7, 2018); Filipov et al., "Bar and
hinge models for scalable analysis of origami" (IJSS 2017); the MGDCM of Leon et al. (2011).

* Green-Lagrange bars, area t 2S / (P (1 - nu)) from each triangle on the edge;
* crease hinges kf L0 (theta - theta0) on the fold edges, panel hinges on the other interior
  edges with C_B D (L0 / t)^(1/3);
* the dihedral angle's gradient by the complex step (exact, no closed form shared with
  tuckplot), its Hessian by central differences of that, the system solved densely.

Usage: merlin_reference.py CASE.json REPORT.json  (the report of the same run, --json)
Checks the linear deflection (1 %), the deflection at the load (2 %) and the collapse load (5 %).
"""
import json
import sys

import numpy as np


def load_case(path):
    c = json.load(open(path))
    assert c["index_base"] == 0 and c["bar_strain"] == "green"
    x0 = np.array(c["nodes"], float)
    tri = np.array(c["triangles"], int)
    t, e_mod, nu = c["thickness"], c["E"], c["nu"]
    edges = {}
    for f in tri:
        a, b, cc = x0[f]
        s = 0.5 * np.linalg.norm(np.cross(b - a, cc - a))
        p = np.linalg.norm(b - a) + np.linalg.norm(cc - b) + np.linalg.norm(a - cc)
        area = t * 2 * s / (p * (1 - nu))
        for i in range(3):
            u, w = sorted((f[i], f[(i + 1) % 3]))
            third = [v for v in f if v not in (u, w)][0]
            e = edges.setdefault((u, w), {"area": 0.0, "wings": []})
            e["area"] += area
            e["wings"].append(third)
    folds = {tuple(sorted(e)) for e in c["fold_edges"]}
    d_plate = e_mod * t**3 / (12 * (1 - nu**2))
    bars, hinges = [], []
    for (u, w), e in sorted(edges.items()):
        l0 = np.linalg.norm(x0[w] - x0[u])
        bars.append((u, w, l0, e_mod * e["area"] / l0))
        if len(e["wings"]) == 2:
            if (u, w) in folds:
                k = c["kf_per_mm"] * l0
            elif c["kb_per_mm"] == "filipov2017":
                k = c["C_B"] * d_plate * (l0 / t) ** (1 / 3)
            else:
                k = c["kb_per_mm"] * l0
            hinges.append((u, w, e["wings"][0], e["wings"][1], k))
    fixed = np.zeros(3 * len(x0), bool)
    for n, fx, fy, fz in c["supports"]:
        fixed[3 * n : 3 * n + 3] = [fx, fy, fz]
    load = np.zeros(3 * len(x0))
    for n, fx, fy, fz in c["loads"]:
        load[3 * n : 3 * n + 3] += [fx, fy, fz]
    return x0, bars, hinges, fixed, load, c["deflection_nodes"]


def angle_parts(p):
    """x and y of atan2 for the dihedral angle of hinges p[:, 0..3] = u, w, c, d."""
    u, w, c, d = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    e = w - u
    n1 = np.cross(e, c - u)
    n2 = np.cross(d - u, e)
    y = np.sum(np.cross(n1, n2) * e, axis=1) / np.sqrt(np.sum(e * e, axis=1))
    return np.sum(n1 * n2, axis=1), y


def angles(p):
    x, y = angle_parts(p)
    return np.arctan2(y, x)


def angle_gradients(p):
    """d theta / d p for every hinge (hinges x 12), by the complex step."""
    h = 1e-30
    g = np.zeros((len(p), 12))
    base = p.astype(complex)
    for k in range(12):
        q = base.copy()
        q[:, k // 3, k % 3] += 1j * h
        x, y = angle_parts(q)
        g[:, k] = (x.real * y.imag - y.real * x.imag) / h / (x.real**2 + y.real**2)
    return g


class Model:
    def __init__(self, case):
        self.x0, self.bars, self.hinges, self.fixed, self.load, self.measured = case
        self.free = ~self.fixed
        hv = np.array([h[:4] for h in self.hinges], int)
        self.hv = hv
        self.hk = np.array([h[4] for h in self.hinges])
        self.theta0 = angles(self.x0[hv])

    def forces(self, x, hessian=True):
        n = 3 * len(x)
        f = np.zeros(n)
        k = np.zeros((n, n)) if hessian else None
        for u, w, l0, s in self.bars:
            d = x[w] - x[u]
            e = (d @ d - l0 * l0) / (2 * l0 * l0)
            g = s * e * d
            iu, iw = slice(3 * u, 3 * u + 3), slice(3 * w, 3 * w + 3)
            f[iu] -= g
            f[iw] += g
            if hessian:
                b = s * (np.outer(d, d) / (l0 * l0) + e * np.eye(3))
                k[iu, iu] += b
                k[iw, iw] += b
                k[iu, iw] -= b
                k[iw, iu] -= b
        p = x[self.hv]
        turn = angles(p) - self.theta0
        turn = (turn + np.pi) % (2 * np.pi) - np.pi
        g = angle_gradients(p)
        dofs = (3 * self.hv[:, :, None] + np.arange(3)).reshape(len(p), 12)
        np.add.at(f, dofs, (self.hk * turn)[:, None] * g)
        if hessian:
            step = 1e-6
            second = np.zeros((len(p), 12, 12))
            for j in range(12):
                plus, minus = p.copy(), p.copy()
                plus[:, j // 3, j % 3] += step
                minus[:, j // 3, j % 3] -= step
                second[:, :, j] = (angle_gradients(plus) - angle_gradients(minus)) / (2 * step)
            blocks = self.hk[:, None, None] * (
                g[:, :, None] * g[:, None, :] + turn[:, None, None] * second
            )
            for h in range(len(p)):
                k[np.ix_(dofs[h], dofs[h])] += 0.5 * (blocks[h] + blocks[h].T)
        return f, k

    def deflection(self, x):
        return float(np.mean(self.x0[self.measured, 2] - x[self.measured, 2]))


def follow(m, b=0.01, target=1.0, max_increments=2000, tol=1e-9):
    """MGDCM (Leon et al. 2011): (lambda, x) until lambda passes the target or falls."""
    fr = m.free
    x, lam = m.x0.copy(), 0.0
    k = m.forces(x)[1]
    first = np.linalg.solve(k[np.ix_(fr, fr)], m.load[fr])
    norm1 = first @ first
    prev, sign = None, 1.0
    path = [(0.0, x.copy())]
    for _ in range(max_increments):
        y, lam_y, tangent = x.copy(), lam, None
        for it in range(40):
            f, k = m.forces(y)
            kk = k[np.ix_(fr, fr)]
            up = np.linalg.solve(kk, m.load[fr])
            ur = np.linalg.solve(kk, lam_y * m.load[fr] - f[fr])
            if it == 0:
                if prev is not None:
                    sign *= np.sign(prev @ up)
                dl = sign * b * np.sqrt(norm1 / (up @ up))
                du = dl * up
                tangent = up
            else:
                dl = -(tangent @ ur) / (tangent @ up)
                du = dl * up + ur
            y.reshape(-1)[fr] += du
            lam_y += dl
            if it > 0 and np.max(np.abs(du)) < tol:
                break
        else:
            raise SystemExit("an increment did not converge")
        prev = tangent
        if lam_y >= target > lam:
            # Load control at the target from the interpolated state.
            s = (target - lam) / (lam_y - lam)
            z = x + s * (y - x)
            for _ in range(40):
                f, k = m.forces(z)
                du = np.linalg.solve(k[np.ix_(fr, fr)], target * m.load[fr] - f[fr])
                z.reshape(-1)[fr] += du
                if np.max(np.abs(du)) < tol:
                    break
            path.append((target, z))
            return path, None
        if lam_y < lam:
            # Past the limit point: the parabola through the last three points' (arc, lambda).
            (l0, x0), (l1, x1) = path[-2], path[-1]
            s1 = np.linalg.norm(x1 - x0)
            s2 = s1 + np.linalg.norm(y - x1)
            a = np.polyfit([0.0, s1, s2], [l0, l1, lam_y], 2)
            peak = np.polyval(a, -a[1] / (2 * a[0])) if a[0] < 0 else l1
            return path, max(peak, l1)
        x, lam = y, lam_y
        path.append((lam, x.copy()))
    raise SystemExit("the path ran out of increments")


def main():
    case_path, report_path = sys.argv[1], sys.argv[2]
    m = Model(load_case(case_path))
    report = json.load(open(report_path))
    assert not report["contact"], "the reference has no contact"
    w = float(-m.load.sum())
    fr = m.free
    k = m.forces(m.x0)[1]
    u = np.zeros(3 * len(m.x0))
    u[fr] = np.linalg.solve(k[np.ix_(fr, fr)], m.load[fr])
    linear = -float(np.mean(u.reshape(-1, 3)[m.measured, 2]))
    path, limit = follow(m)
    ours = {
        "linear_deflection_mm": linear,
        "deflection_mm": None if limit is not None else m.deflection(path[-1][1]),
        "collapse_load_n": None if limit is None else limit * w,
    }
    failed = False
    for key, tol in [("linear_deflection_mm", 0.01), ("deflection_mm", 0.02), ("collapse_load_n", 0.05)]:
        theirs = report[key]
        mine = ours[key]
        if (theirs is None) != (mine is None):
            print(f"FAIL {key}: tuckplot {theirs}, reference {mine}")
            failed = True
            continue
        if mine is None:
            print(f"ok   {key}: none in either")
            continue
        off = abs(theirs - mine) / abs(mine)
        status = "ok  " if off <= tol else "FAIL"
        failed |= off > tol
        print(f"{status} {key}: tuckplot {theirs:.6g}, reference {mine:.6g} ({100 * off:.2e} % apart, goal {100 * tol:g} %)")
    if failed:
        sys.exit(1)


if __name__ == "__main__":
    main()
