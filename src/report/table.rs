//! The readable table of `inspect` (`Report::to_table`) and of `inspect --search`.

use super::{RegionReport, Report};
use crate::geometry::RegionKind;
use crate::model::Model;
use crate::tuck::Root;
use crate::tuck::{SeamSide, Tip};
use std::fmt::Write as _;

/// The table names this many crossing pairs (the JSON lists every one).
const SHOWN_PENETRATIONS: usize = 8;

impl Report {
    /// The readable table of `inspect`.
    pub fn to_table(&self, model: &Model) -> String {
        let mut o = String::new();
        self.vertex_table(&mut o);
        let _ = writeln!(o);
        self.region_lines(&mut o, model);
        self.fin_lines(&mut o);
        let _ = writeln!(o);
        self.summary_lines(&mut o);
        o
    }

    /// The title and every vertex: its points, angle sum and class.
    fn vertex_table(&self, o: &mut String) {
        let n = self.vertices.len() - 1;
        let _ = writeln!(
            o,
            "design {}: N = {}, phi = {} deg, n = {n}",
            self.name, self.order, self.phi_deg
        );
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "{:>4}  {:>30}  {:>20}  {:>16}  {:>12}  class",
            "i", "P_i (x, y, z) mm", "p_i (x, y) mm", "angle sum deg", "360 - sum"
        );
        for v in &self.vertices {
            let sum = v
                .angle_sum_deg
                .map_or("-".to_string(), |s| format!("{s:.7}"));
            let delta = v
                .angle_sum_deg
                .map_or("-".to_string(), |s| format!("{:+.3e}", 360.0 - s));
            let _ = writeln!(
                o,
                "{:>4}  {:>30}  {:>20}  {:>16}  {:>12}  {}",
                v.index,
                format!(
                    "({:.3}, {:.3}, {:.3})",
                    v.folded[0], v.folded[1], v.folded[2]
                ),
                format!("({:.3}, {:.3})", v.cp[0], v.cp[1]),
                sum,
                delta,
                v.class.as_str()
            );
        }
    }

    /// The blank spaces and overlaps of wedge 0, with what can be done with them.
    fn region_lines(&self, o: &mut String, model: &Model) {
        if self.regions.is_empty() {
            let _ = writeln!(o, "regions: none (every chain vertex is on its line)");
        } else {
            let _ = writeln!(o, "regions (wedge 0; {} copies of each):", self.order);
            for (r, region) in self.regions.iter().zip(&model.regions) {
                let q: Vec<String> = r.q.iter().map(|i| format!("p{i}")).collect();
                let verdict = match r.kind {
                    RegionKind::Blank => "blank space: can be tucked".to_string(),
                    RegionKind::OpenBlank => {
                        "open blank space: reaches the paper edge, cut away".to_string()
                    }
                    RegionKind::Overlap | RegionKind::Crossing => {
                        let ends: Vec<String> = [Some(region.a), region.b]
                            .into_iter()
                            .flatten()
                            .filter_map(|i| {
                                self.vertices[i]
                                    .angle_sum_deg
                                    .map(|s| format!("S{i} = {s:.4}"))
                            })
                            .collect();
                        format!(
                            "INVALID: crease lines intersect ({} {})",
                            if r.kind == RegionKind::Overlap {
                                "faces overlap;"
                            } else {
                                "the chain crosses its line;"
                            },
                            ends.join(", ")
                        )
                    }
                };
                let _ = writeln!(
                    o,
                    "  {:<10} {:<10} q = [{}]  area {:.3} mm^2  {}",
                    r.id,
                    r.kind_name(),
                    q.join(", "),
                    r.area_mm2,
                    verdict
                );
            }
        }
    }

    /// The fins: class, roots, tip, seams, their points, alternatives and search; penetration.
    fn fin_lines(&self, o: &mut String) {
        if !self.fins.is_empty() {
            let _ = writeln!(o);
            let _ = writeln!(o, "fins ({} copies of each):", self.order);
            for f in &self.fins {
                let seams: Vec<String> = f
                    .seams
                    .iter()
                    .map(|s| {
                        let side = match s.side {
                            SeamSide::Outside => "out",
                            SeamSide::Inside => "in",
                            SeamSide::On => "on",
                        };
                        format!("p{}p{} {side}", s.from, s.to)
                    })
                    .collect();
                let tip = match f.tip {
                    Tip::Mountain => "M",
                    Tip::Valley => "V",
                };
                let _ = writeln!(
                    o,
                    "  {:<10} {:<10} s = {:?}  roots = {}  tip {tip}  seams [{}]{}",
                    f.region,
                    f.class.as_str(),
                    f.s,
                    Root::list(&f.roots),
                    seams.join(", "),
                    if f.tip_consistent {
                        ""
                    } else {
                        "  INCONSISTENT TIP"
                    }
                );
                for (j, (t, big)) in f.t.iter().zip(&f.big_t).enumerate() {
                    let _ = writeln!(
                        o,
                        "             t{} = ({:.3}, {:.3})  T{} = ({:.3}, {:.3}, {:.3})",
                        j + 1,
                        t[0],
                        t[1],
                        j + 1,
                        big[0],
                        big[1],
                        big[2]
                    );
                }
                for a in &f.alternatives {
                    let what = match (a.class, a.error) {
                        (Some(c), _) => c.as_str(),
                        (_, Some(e)) => e,
                        _ => "-",
                    };
                    let _ = writeln!(
                        o,
                        "             alternative roots {}: {what}",
                        Root::list(&a.roots)
                    );
                }
                if let Some(sr) = &f.search {
                    let _ = writeln!(
                        o,
                        "             search: {} tried, {} penetration-free (flap {}, tuck {}, on_surface {}, mixed {})",
                        sr.tried, sr.penetration_free, sr.flap, sr.tuck, sr.on_surface, sr.mixed
                    );
                }
                if let Some(st) = &f.strength {
                    let _ = writeln!(o, "             strength: {}", st.summary);
                }
            }
            let _ = writeln!(
                o,
                "penetration: {} (fin crossings {}, coplanar contacts {}); surface self-crossings {}",
                if self.penetration_free {
                    "none"
                } else {
                    "PENETRATES"
                },
                self.contacts.fin_cross,
                self.contacts.fin_coplanar,
                self.contacts.surface_cross
            );
            for p in self.penetrations.iter().take(SHOWN_PENETRATIONS) {
                let [a, b] = &p.faces;
                let _ = writeln!(
                    o,
                    "  {} [mesh faces {}, {}; segment {:.1} mm]",
                    p.message, a.mesh_face, b.mesh_face, p.length_mm
                );
            }
            if self.penetrations.len() > SHOWN_PENETRATIONS {
                let _ = writeln!(
                    o,
                    "  ... and {} more (inspect --json lists every pair)",
                    self.penetrations.len() - SHOWN_PENETRATIONS
                );
            }
            let _ = writeln!(
                o,
                "interior vertices after tucking: max |360 - sum| = {:.3e} deg",
                self.max_interior_defect_deg
            );
        }
    }

    /// Crease counts, mesh and sizes, the outside, warnings and the verdict.
    fn summary_lines(&self, o: &mut String) {
        let c = &self.creases;
        let _ = writeln!(
            o,
            "creases (all {} copies): M {}  V {}  F {} (|fold| < {} deg)  boundary {}  blank_edge {}",
            2 * self.order,
            c["M"],
            c["V"],
            c["F"],
            self.flat_deg,
            c["boundary"],
            c["blank_edge"]
        );
        let _ = writeln!(
            o,
            "mesh: {} vertices, {} faces, {} edges",
            self.mesh.vertices, self.mesh.faces, self.mesh.edges
        );
        let sheet = self.size_cp_mm;
        let _ = writeln!(
            o,
            "sheet (CP bounding box): {:.1} x {:.1} mm",
            sheet[0], sheet[1]
        );
        let size = self.size_3d_mm;
        let _ = writeln!(
            o,
            "folded shape: {:.1} x {:.1} mm, {:.1} mm high",
            size[0], size[1], size[2]
        );
        if let Some(t) = &self.thickness {
            let _ = writeln!(
                o,
                "thickness ({}, {} mm): misfit worst {:.2} -> {:.2} mm, median {:.2} -> {:.2} mm with the scores moved up to {:.2} mm; {} of {} interior vertices bend (> {} mm)",
                t.profile,
                t.thickness_mm,
                t.before.worst_mm,
                t.after.worst_mm,
                t.before.median_mm,
                t.after.median_mm,
                t.max_shift_mm,
                t.after.bending,
                t.vertices.len(),
                t.bend_above_mm
            );
            if !t.optimal {
                let _ = writeln!(
                    o,
                    "  (the solve of the shifts stopped at its work budget before its optimum: the scores are shifted as far as it got)"
                );
            }
            if let Some(s) = &t.shape {
                let _ = writeln!(
                    o,
                    "thick part: {:.1} x {:.1} mm, {:.1} mm high ({:.1} mm off the folded shape at most)",
                    s.size_mm[0], s.size_mm[1], s.size_mm[2], s.off_mm
                );
            }
        }
        let _ = writeln!(
            o,
            "outside: {} ({})",
            self.outside,
            if self.outside_detected {
                "detected"
            } else {
                "from the design"
            }
        );
        for w in &self.warnings {
            let _ = writeln!(o, "warning: {}", w.message);
        }
        if self.cp_face_overlaps > 0 {
            let _ = writeln!(
                o,
                "INVALID: {} pairs of crease-pattern faces overlap (separating-axis test)",
                self.cp_face_overlaps
            );
        }
        let _ = writeln!(
            o,
            "crease pattern: {}",
            if self.cp_valid { "valid" } else { "INVALID" }
        );
    }
}

impl RegionReport {
    fn kind_name(&self) -> &'static str {
        self.kind.as_str()
    }
}

/// The table of `inspect --search REGION`: every entry, the chosen one marked `*`.
pub fn search_table(result: &crate::tuck::SearchResult) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "search of region {}: {} entries, {} penetration-free (flap {}, tuck {}, on_surface {}, mixed {})",
        result.region,
        result.tried,
        result.free,
        result.flap,
        result.tuck,
        result.on_surface,
        result.mixed
    );
    let _ = writeln!(
        o,
        "{:>2} {:<22} {:<14} {:<28} {:<11} {:>4}",
        "", "s", "roots", "status", "class", "hits"
    );
    for (k, e) in result.entries.iter().enumerate() {
        let mark = if result.best == Some(k) { "*" } else { "" };
        let s: Vec<String> = e.s.iter().map(|x| format!("{x:.2}")).collect();
        let roots: Vec<String> = e.roots.iter().map(|r| format!("{:+}", r.value())).collect();
        let _ = writeln!(
            o,
            "{mark:>2} {:<22} {:<14} {:<28} {:<11} {:>4}",
            s.join(", "),
            roots.join(", "),
            e.status,
            e.class.map_or("-", |c| c.as_str()),
            e.hits
        );
    }
    match result.best {
        Some(k) => {
            let e = &result.entries[k];
            let _ = writeln!(
                o,
                "best: s = {:?}, roots = {} ({})",
                e.s,
                Root::list(&e.roots),
                e.class.map_or("-", |c| c.as_str())
            );
        }
        None => {
            let _ = writeln!(o, "best: none (search_no_solution)");
        }
    }
    o
}
