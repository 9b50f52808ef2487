//! The thickness stage on the samples (`cargo bench --bench thickness`): every interior
//! vertex's misfit with the scores as the crease lines give them and as the stage shifts them,
//! for each material profile; with `-- grow`, the solve's time and work on ever bigger
//! patterns. The figures go in `docs/thickness.md`, not in tests.

use std::path::Path;
use std::time::Instant;
use tuckplot::stage::thickness::Thickness;

fn model(sample: &str) -> tuckplot::Model {
    let file = format!("{}/samples/{sample}.toml", env!("CARGO_MANIFEST_DIR"));
    let design = tuckplot::design::load(Path::new(&file)).unwrap();
    tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap()
}

fn stats(v: &mut [f64]) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    let worst = v.last().copied().unwrap_or(0.0);
    let median = if v.is_empty() { 0.0 } else { v[v.len() / 2] };
    (worst, median)
}

mod support;

/// How the solve grows with the pattern (`cargo bench --bench thickness -- grow`): N = 48
/// designs of more and more rings, polypropylene 0.75 mm, each solve's time and counted work
/// against the work budget.
fn grow() {
    let m = tuckplot::profile::material("polypropylene-0.75mm").unwrap();
    println!(
        "{:<10} {:>7} {:>8} {:>9} {:>14} {:>8}",
        "design", "faces", "creases", "ms", "work", "optimal"
    );
    for rings in [10, 20, 30, 40, 60, 100, 200] {
        let name = format!("gen-48x{rings}");
        let text = support::generated(&name, 48, rings, "");
        let design = tuckplot::design::parse(Path::new("gen.toml"), &text).unwrap();
        let model = tuckplot::build(&design, &tuckplot::ModelOptions::default()).unwrap();
        let segs = tuckplot::plot::segments(&model);
        let t0 = Instant::now();
        let th = Thickness::new(&segs, &m);
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        println!(
            "{name:<10} {:>7} {:>8} {ms:>9.1} {:>14} {:>8}",
            model.pattern.faces.len(),
            segs.len(),
            th.work(),
            th.optimal()
        );
    }
    println!(
        "work budget: {} multiply-adds",
        tuckplot::stage::thickness::solve::WORK_BUDGET
    );
}

fn main() {
    if std::env::args().any(|a| a == "grow") {
        grow();
        return;
    }
    if std::env::args().any(|a| a == "per-end") {
        let m = tuckplot::profile::material("polypropylene-0.75mm").unwrap();
        println!(
            "{:<14} {:>26} {:>26}",
            "sample", "parallel worst/median/rot", "per end worst/median/rot"
        );
        for sample in ["stool", "hexagon-tuck", "flap-quad", "dome"] {
            let th = Thickness::new(&tuckplot::plot::segments(&model(sample)), &m);
            let p = per_end::measure(&th, m.thickness_mm, true);
            let e = per_end::measure(&th, m.thickness_mm, false);
            println!(
                "{sample:<14} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>8.3}",
                p.0, p.1, p.2, e.0, e.1, e.2
            );
        }
        return;
    }
    println!(
        "{:<14} {:<22} {:>5} {:>8} {:>8} {:>6} {:>8} {:>8} {:>6} {:>7} {:>7} {:>6} {:>6} {:>6} {:>7}",
        "sample",
        "material",
        "verts",
        "worst",
        "median",
        ">0.05",
        "after",
        "median",
        ">0.2",
        "max d",
        "rms d",
        "face0",
        "face",
        "off",
        "ms"
    );
    for sample in [
        "stool",
        "hexagon-tuck",
        "on-surface",
        "flap-quad",
        "dome",
        "search-rescue",
    ] {
        let model = model(sample);
        let segs = tuckplot::plot::segments(&model);
        for material in [
            "polypropylene-0.75mm",
            "polypropylene-0.5mm",
            "cardstock-300gsm",
            "paper-160gsm",
        ] {
            let m = tuckplot::profile::material(material).unwrap();
            let t0 = Instant::now();
            let th = Thickness::new(&segs, &m);
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            let mut before: Vec<f64> = th.vertices().iter().map(|v| v.before.mm()).collect();
            let mut after: Vec<f64> = th.vertices().iter().map(|v| v.after.mm()).collect();
            let over = before.iter().filter(|&&x| x > 0.05).count();
            let over_after = after.iter().filter(|&&x| x > 0.2).count();
            let (bw, bm) = stats(&mut before);
            let (aw, am) = stats(&mut after);
            let shifts: Vec<f64> = (0..segs.len()).flat_map(|i| th.shifts(i)).collect();
            let max = shifts.iter().map(|d| d.abs()).fold(0.0, f64::max);
            let moved: Vec<f64> = shifts.iter().copied().filter(|d| *d != 0.0).collect();
            let rms = (moved.iter().map(|d| d * d).sum::<f64>() / moved.len().max(1) as f64).sqrt();
            let off = tuckplot::stage::thickness::shape::shape(&th, &model.pattern, model.outside)
                .map_or(f64::NAN, |sh| sh.off_mm);
            println!(
                "{sample:<14} {material:<22} {:>5} {bw:>8.3} {bm:>8.3} {over:>6} {aw:>8.3} {am:>8.3} {over_after:>6} {max:>7.3} {rms:>7.3} {:>6.3} {:>6.3} {off:>6.2} {ms:>7.1}{}",
                before.len(),
                th.face_share().0,
                th.face_share().1,
                if th.optimal() { "" } else { " (not optimal)" }
            );
        }
    }
}

/// The per-end variant, measured against parallel shifts (no bounds, both damped at the stage's
/// 0.05, Gauss-Newton on a finite-difference Jacobian): `cargo bench --bench thickness -- per-end`.
/// Each end of a crease's score lines moves on its own, so the hinge axes tilt; the residual
/// of a vertex is its gap and its loop's rotation vector times 50 mm (what a rotation misfit
/// moves a point 50 mm away by).
mod per_end {
    use glam::{DMat3, DVec2, DVec3};
    use tuckplot::stage::thickness::Thickness;
    use tuckplot::stage::thickness::closure::Motion;
    use tuckplot::stage::thickness::sheet::Ring;

    const LEVER_MM: f64 = 50.0;

    fn rotation_vector(r: DMat3) -> DVec3 {
        let w = 0.5
            * DVec3::new(
                r.y_axis.z - r.z_axis.y,
                r.z_axis.x - r.x_axis.z,
                r.x_axis.y - r.y_axis.x,
            );
        let cos = 0.5 * (r.x_axis.x + r.y_axis.y + r.z_axis.z - 1.0);
        let angle = w.length().atan2(cos);
        if w.length() < 1e-15 {
            DVec3::ZERO
        } else {
            w.normalize() * angle
        }
    }

    /// The residual of `ring` with end shifts `x[2 i + e]` (every line of crease `i` moved by
    /// `x` at its end `e`).
    fn residual(th: &Thickness, ring: &Ring, x: &[f64], t: f64) -> [f64; 6] {
        let sheet = th.sheet();
        let v = ring.vertex;
        let mut m = Motion::IDENTITY;
        for &i in &ring.creases {
            let [a, b] = sheet.ends[i];
            let (pa, pb) = (sheet.points[a], sheet.points[b]);
            let n = (pb - pa).perp().normalize();
            let (here, far, dh, df) = if a == v {
                (pa, pb, x[2 * i], x[2 * i + 1])
            } else {
                (pb, pa, x[2 * i + 1], x[2 * i])
            };
            let u0 = (far - here).normalize();
            let hinges = &th.plotted()[i];
            let mut lines: Vec<(DVec2, DVec2, f64)> = hinges
                .lines
                .iter()
                .map(|&(o, angle)| {
                    let p = here + n * (o + dh);
                    let q = far + n * (o + df);
                    (p, (q - p).normalize(), angle)
                })
                .collect();
            lines.sort_by(|p, q| u0.perp_dot(p.0 - here).total_cmp(&u0.perp_dot(q.0 - here)));
            for (p, dir, angle) in lines {
                m = m.then(&Motion::about(p.extend(hinges.z), dir.extend(0.0), angle));
            }
        }
        let c = sheet.points[v].extend(-0.5 * t);
        let gap = m.apply(c) - c;
        let rot = rotation_vector(m.rotation) * LEVER_MM;
        [gap.x, gap.y, gap.z, rot.x, rot.y, rot.z]
    }

    /// Worst and median misfit (gap, and the rotation's lever) after `rounds` Gauss-Newton steps
    /// on end shifts, or on parallel shifts (both ends alike) when `parallel`.
    pub fn measure(th: &Thickness, t: f64, parallel: bool) -> (f64, f64, f64) {
        let sheet = th.sheet();
        let n_seg = sheet.ends.len();
        let movable: Vec<usize> = (0..n_seg)
            .filter(|&i| !th.plotted()[i].lines.is_empty())
            .collect();
        let cols = if parallel {
            movable.len()
        } else {
            2 * movable.len()
        };
        let mut x = vec![0.0; 2 * n_seg];
        let set = |x: &mut Vec<f64>, c: usize, d: f64| {
            if parallel {
                x[2 * movable[c]] += d;
                x[2 * movable[c] + 1] += d;
            } else {
                x[2 * movable[c / 2] + c % 2] += d;
            }
        };
        for _ in 0..4 {
            let r: Vec<f64> = sheet
                .rings
                .iter()
                .flat_map(|ring| residual(th, ring, &x, t))
                .collect();
            let rows = r.len();
            let mut jac = vec![0.0; rows * cols];
            let h = 1e-6;
            for c in 0..cols {
                set(&mut x, c, h);
                for (k, ring) in sheet.rings.iter().enumerate() {
                    let touched = ring
                        .creases
                        .iter()
                        .any(|&i| i == movable[if parallel { c } else { c / 2 }]);
                    if !touched {
                        continue;
                    }
                    let rp = residual(th, ring, &x, t);
                    for a in 0..6 {
                        jac[(6 * k + a) * cols + c] = (rp[a] - r[6 * k + a]) / h;
                    }
                }
                set(&mut x, c, -h);
            }
            // (J^T J + 0.05^2 I) dx = -J^T r, dense Cholesky.
            let mut a = vec![0.0; cols * cols];
            let mut g = vec![0.0; cols];
            for row in 0..rows {
                let jr = &jac[row * cols..(row + 1) * cols];
                let nz: Vec<usize> = (0..cols).filter(|&c| jr[c] != 0.0).collect();
                for &i in &nz {
                    g[i] -= jr[i] * r[row];
                    for &j in &nz {
                        a[i * cols + j] += jr[i] * jr[j];
                    }
                }
            }
            for i in 0..cols {
                a[i * cols + i] += 0.05 * 0.05;
            }
            for j in 0..cols {
                let mut d = a[j * cols + j];
                for k in 0..j {
                    d -= a[j * cols + k] * a[j * cols + k];
                }
                let d = d.sqrt();
                a[j * cols + j] = d;
                for i in j + 1..cols {
                    let mut s = a[i * cols + j];
                    for k in 0..j {
                        s -= a[i * cols + k] * a[j * cols + k];
                    }
                    a[i * cols + j] = s / d;
                }
            }
            let mut y = g.clone();
            for i in 0..cols {
                for k in 0..i {
                    y[i] -= a[i * cols + k] * y[k];
                }
                y[i] /= a[i * cols + i];
            }
            for i in (0..cols).rev() {
                for k in i + 1..cols {
                    y[i] -= a[k * cols + i] * y[k];
                }
                y[i] /= a[i * cols + i];
            }
            for (c, d) in y.into_iter().enumerate() {
                set(&mut x, c, d);
            }
        }
        let mut gaps: Vec<f64> = Vec::new();
        let mut worst_rot: f64 = 0.0;
        for ring in &sheet.rings {
            let r = residual(th, ring, &x, t);
            gaps.push(DVec3::new(r[0], r[1], r[2]).length());
            worst_rot = worst_rot.max(DVec3::new(r[3], r[4], r[5]).length());
        }
        gaps.sort_by(f64::total_cmp);
        (*gaps.last().unwrap(), gaps[gaps.len() / 2], worst_rot)
    }
}
