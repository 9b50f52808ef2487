//! The automatic search of geometry S12: every s-tuple on a grid and every root combination,
//! classified and tested for penetration; the best penetration-free entry is chosen.

use super::fin::{FinClass, Placement, build_fin};
use super::penetration::{SurfaceSet, fin_hits, penetration_free};
use super::root::Root;
use crate::geometry::orientation::Side;
use crate::geometry::{Region, Strip};
use crate::tolerance::Tolerances;
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

/// Which fin class an automatic search ranks first (geometry S12; `prefer` in a `[[tuck]]`
/// table).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Prefer {
    /// Tucks inside first.
    Tuck,
    /// Flaps outside first.
    Flap,
    /// The strongest part under the default load, among the choices the search ranks first
    /// (any class that is not mixed); the model's strength stage picks it.
    Strong,
}

/// One entry of the search table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SearchEntry {
    /// The s-tuple (empty for `extend`).
    pub s: Vec<f64>,
    /// The roots.
    pub roots: Vec<Root>,
    /// `ok`, `penetrates`, or the S13 error kind.
    pub status: String,
    /// The class, when the fin could be built.
    pub class: Option<FinClass>,
    /// Number of crossings (penetrations) found.
    pub hits: usize,
}

/// The whole search.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SearchResult {
    /// Region id.
    pub region: String,
    /// Every entry, in grid order.
    pub entries: Vec<SearchEntry>,
    /// Index of the chosen entry.
    pub best: Option<usize>,
    /// Entries tried.
    pub tried: usize,
    /// Penetration-free entries (status `ok`).
    pub free: usize,
    /// Entries per class (fins that could be built).
    pub flap: usize,
    /// Tucks.
    pub tuck: usize,
    /// On the surface.
    pub on_surface: usize,
    /// Mixed.
    pub mixed: usize,
}

/// The most entries one search tries: the S12 grid's largest (m = 6: 84 s-tuples x 64 root
/// combinations = 5 376) fits; an `extend` search (roots only) up to m = 12 does.
pub const MAX_ENTRIES: usize = 6000;

/// Entries a search of a region with `m` t-points would try, counted without making them.
pub fn entry_count(m: usize, extend: bool) -> u128 {
    let roots = if m >= 127 { u128::MAX } else { 1u128 << m };
    let tuples = if extend {
        1
    } else {
        // C(denominator - 1, m): the strictly increasing m-tuples of s_grid.
        let k = if m == 1 { 19 } else { 9 };
        if m > k {
            0
        } else {
            (0..m as u128).fold(1u128, |c, j| c * (k as u128 - j) / (j + 1))
        }
    };
    tuples.saturating_mul(roots)
}

/// Strictly increasing m-tuples of `k / denominator`, `k = 1..denominator-1` (S12 grid).
fn s_grid(m: usize) -> Vec<Vec<f64>> {
    let denominator: usize = if m == 1 { 20 } else { 10 };
    fn rec(
        start: usize,
        end: usize,
        left: usize,
        denominator: usize,
        cur: &mut Vec<f64>,
        out: &mut Vec<Vec<f64>>,
    ) {
        if left == 0 {
            out.push(cur.clone());
            return;
        }
        for k in start..end {
            cur.push(k as f64 / denominator as f64);
            rec(k + 1, end, left - 1, denominator, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    rec(1, denominator, m, denominator, &mut Vec::new(), &mut out);
    out
}

/// All `{+1, -1}^m`, `+1` first.
pub fn root_combos(m: usize) -> Vec<Vec<Root>> {
    (0..1usize << m)
        .map(|bits| {
            (0..m)
                .map(|j| {
                    if bits >> (m - 1 - j) & 1 == 0 {
                        Root::Plus
                    } else {
                        Root::Minus
                    }
                })
                .collect()
        })
        .collect()
}

/// The S12 ranking: among `ok` entries, the preferred class first (a `mixed` fin never
/// counts as `ok`, and ranks last anyway), then the smallest `sum |s_j - j/(m+1)|`, then roots
/// with more `+1` first (lexicographic on `-roots`), then `s`.
pub fn best_entry(entries: &[SearchEntry], m: usize, prefer: Option<Prefer>) -> Option<usize> {
    ranked(entries, m, prefer).first().copied()
}

/// Every `ok` entry, in the order of the S12 ranking (best first); `Strong` ranks no class
/// first.
pub fn ranked(entries: &[SearchEntry], m: usize, prefer: Option<Prefer>) -> Vec<usize> {
    let centre = |s: &[f64]| {
        s.iter()
            .enumerate()
            .map(|(j, v)| (v - (j + 1) as f64 / (m + 1) as f64).abs())
            .sum::<f64>()
    };
    let class_rank = |c: Option<FinClass>| match (prefer, c) {
        (_, Some(FinClass::Mixed)) => 2,
        (Some(Prefer::Tuck), Some(FinClass::Tuck)) | (Some(Prefer::Flap), Some(FinClass::Flap)) => {
            0
        }
        (Some(Prefer::Strong) | None, _) => 0,
        (Some(_), _) => 1,
    };
    let mut ok: Vec<usize> = (0..entries.len())
        .filter(|&k| entries[k].status == "ok")
        .collect();
    ok.sort_by(|&a, &b| {
        let (ea, eb) = (&entries[a], &entries[b]);
        class_rank(ea.class)
            .cmp(&class_rank(eb.class))
            .then(
                centre(&ea.s)
                    .partial_cmp(&centre(&eb.s))
                    .unwrap_or(Ordering::Equal),
            )
            .then_with(|| ea.roots.cmp(&eb.roots))
            .then(ea.s.partial_cmp(&eb.s).unwrap_or(Ordering::Equal))
            .then(a.cmp(&b))
    });
    ok
}

/// Run the S12 search on one region; with `extend`, only the roots vary. Refused before any
/// entry is tried when it would try more than [`MAX_ENTRIES`].
pub fn search(
    strip: &Strip,
    region: &Region,
    extend: bool,
    surface: &SurfaceSet,
    outside: Side,
    prefer: Option<Prefer>,
    tol: &Tolerances,
) -> Result<SearchResult, super::TuckError> {
    let m = region.q.len();
    let count = entry_count(m, extend);
    if count > MAX_ENTRIES as u128 {
        return Err(super::TuckError::SearchTooLarge {
            region: region.id(),
            m,
            entries: count,
            limit: MAX_ENTRIES,
        });
    }
    let placements: Vec<Placement> = if extend {
        vec![Placement::Extend]
    } else {
        s_grid(m).into_iter().map(Placement::S).collect()
    };
    let mut entries = Vec::new();
    for placement in &placements {
        for roots in root_combos(m) {
            let s_label = match placement {
                Placement::S(s) => s.clone(),
                Placement::Extend => vec![],
            };
            match build_fin(strip, region, placement, &roots, outside, tol) {
                Ok(fin) => {
                    let hits = fin_hits(strip, surface, &[&fin]);
                    let crossings = hits
                        .iter()
                        .filter(|h| h.contact == super::contact::Contact::Cross)
                        .count();
                    let free = penetration_free(&[&fin], &hits);
                    entries.push(SearchEntry {
                        s: fin.s.clone(),
                        roots,
                        status: if free {
                            "ok".into()
                        } else {
                            "penetrates".into()
                        },
                        class: Some(fin.class),
                        hits: crossings,
                    });
                }
                Err(e) => {
                    entries.push(SearchEntry {
                        s: s_label,
                        roots,
                        status: e.kind().into(),
                        class: None,
                        hits: 0,
                    });
                }
            }
        }
    }
    let best = best_entry(&entries, m, prefer);
    debug_assert_eq!(entries.len() as u128, count);
    let count = |c: FinClass| entries.iter().filter(|e| e.class == Some(c)).count();
    Ok(SearchResult {
        region: region.id(),
        tried: entries.len(),
        free: entries.iter().filter(|e| e.status == "ok").count(),
        flap: count(FinClass::Flap),
        tuck: count(FinClass::Tuck),
        on_surface: count(FinClass::OnSurface),
        mixed: count(FinClass::Mixed),
        best,
        entries,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tuck::fin::Fin;
    use Root::{Minus as M, Plus as P};

    fn entry(s: &[f64], roots: &[Root], status: &str, class: FinClass) -> SearchEntry {
        SearchEntry {
            s: s.to_vec(),
            roots: roots.to_vec(),
            status: status.into(),
            class: Some(class),
            hits: 0,
        }
    }

    #[test]
    fn ranking_follows_s12() {
        let entries = vec![
            entry(&[0.5], &[P], "penetrates", FinClass::Flap), // centred but not free
            entry(&[0.4], &[M], "ok", FinClass::Flap),
            entry(&[0.4], &[P], "ok", FinClass::Flap), // same s, more +1: wins
            entry(&[0.7], &[P], "ok", FinClass::Tuck),
            entry(&[0.45], &[P], "penetrates", FinClass::Mixed),
        ];
        assert_eq!(best_entry(&entries, 1, None), Some(2));
        assert_eq!(best_entry(&entries, 1, Some(Prefer::Flap)), Some(2));
        assert_eq!(
            best_entry(&entries, 1, Some(Prefer::Tuck)),
            Some(3),
            "prefer puts the class first"
        );
        let none: Vec<SearchEntry> = vec![entry(
            &[0.5],
            &[P],
            "trilateration_no_solution",
            FinClass::Flap,
        )];
        assert_eq!(best_entry(&none, 1, None), None);
        // m = 2: distance from (1/3, 2/3).
        let two = vec![
            entry(&[0.1, 0.9], &[P, P], "ok", FinClass::Tuck),
            entry(&[0.3, 0.7], &[M, M], "ok", FinClass::Tuck),
        ];
        assert_eq!(best_entry(&two, 2, None), Some(1));
    }

    /// Every 3D triangle of a fin's N copies (one layer) after the 2N copies of the surface,
    /// with whether it is a fin face of wedge 0.
    fn all_triangles(strip: &Strip, fin: &Fin) -> Vec<([glam::DVec3; 3], bool)> {
        use crate::geometry::frame::{ccw_triangle, rotate_z};
        let frame = strip.frame();
        let mut out = Vec::new();
        for copy in 0..frame.order() {
            for mirrored in [false, true] {
                for i in 2..=strip.last() {
                    let t = ccw_triangle(i).map(|j| frame.copy3(copy, mirrored, strip.folded[j]));
                    out.push((t, false));
                }
            }
        }
        for copy in 0..frame.order() {
            let angle = 2.0 * copy as f64 * frame.theta();
            for f in &fin.faces {
                out.push((f.folded.map(|x| rotate_z(x, angle)), copy == 0));
            }
        }
        out
    }

    /// An order-12 design whose two edits open the one region R:4-10 (m = 3), with its outside
    /// and surface.
    fn r4_10() -> (Strip, Vec<Region>, Side, SurfaceSet, Tolerances) {
        use crate::geometry::{ForwardSpec, find_regions};
        let tol = Tolerances::default();
        let spec = ForwardSpec {
            order: 12,
            phi: 100f64.to_radians(),
            radii: vec![
                31.5, 36.8, 58.1, 74.4, 85.1, 111.5, 101.6, 143.6, 125.0, 177.9, 165.0, 200.0,
            ],
            branch: vec![],
            free_angles: Default::default(),
        };
        let strip =
            crate::test_support::edited_strip(&spec, &[(6, -6.0, 4.0), (8, 3.0, 0.0)], &tol);
        let regions = find_regions(&strip, &tol);
        let outside = crate::geometry::orientation::outside(&strip);
        let surface = SurfaceSet::new(&strip, &tol);
        (strip, regions, outside, surface, tol)
    }

    #[test]
    fn a_crossing_of_two_wedge0_fin_faces_is_one_hit() {
        use crate::tuck::contact::{Contact, triangle_contact};
        let (strip, regions, outside, surface, tol) = r4_10();
        assert_eq!(regions.len(), 1);
        assert_eq!(regions[0].id(), "R:4-10");
        let result = search(&strip, &regions[0], false, &surface, outside, None, &tol).unwrap();
        let (s, roots) = (vec![0.3, 0.5], vec![P, M]);
        let entry = result
            .entries
            .iter()
            .find(|e| (e.s.clone(), e.roots.clone()) == (s.clone(), roots.clone()))
            .unwrap();
        // The count by brute force: every unordered pair of triangles with a wedge-0 fin face in
        // it, tested once.
        let fin = build_fin(&strip, &regions[0], &Placement::S(s), &roots, outside, &tol).unwrap();
        let tris = all_triangles(&strip, &fin);
        let tri_tol = tol.tri_rel * strip.scale();
        let (mut pairs, mut fin_fin) = (0, 0);
        for a in 0..tris.len() {
            for b in a + 1..tris.len() {
                if !(tris[a].1 || tris[b].1) {
                    continue;
                }
                if triangle_contact(&tris[a].0, &tris[b].0, tri_tol) == Contact::Cross {
                    pairs += 1;
                    fin_fin += usize::from(tris[a].1 && tris[b].1);
                }
            }
        }
        assert!(
            fin_fin >= 1,
            "the entry has a crossing of two wedge-0 fin faces"
        );
        assert_eq!(entry.status, "penetrates");
        assert_eq!(entry.hits, pairs);
        assert_eq!(entry.hits, 3);
    }

    #[test]
    fn a_search_past_its_budget_is_refused_before_any_entry_is_built() {
        let (strip, mut regions, outside, surface, tol) = r4_10();
        let mut region = regions.remove(0);
        // 13 t-points: 2^13 = 8 192 root combinations (their vertices are never looked at).
        region.q = vec![region.q[0]; 13];
        let e = search(&strip, &region, true, &surface, outside, None, &tol).unwrap_err();
        assert_eq!(e.kind(), "search_too_large");
        assert!(
            e.to_string().contains("m = 13 t-points give 8192 entries"),
            "{e}"
        );
        // 200 of them: no overflow, the count saturates.
        region.q = vec![region.q[0]; 200];
        let e = search(&strip, &region, true, &surface, outside, None, &tol).unwrap_err();
        assert!(matches!(
            e,
            crate::tuck::TuckError::SearchTooLarge { m: 200, .. }
        ));
    }

    #[test]
    fn the_entry_count_is_the_grid_and_an_extend_search_is_bounded() {
        for m in 1..=10 {
            let grid = (s_grid(m).len() * root_combos(m).len()) as u128;
            assert_eq!(entry_count(m, false), grid, "m = {m}");
        }
        assert!(entry_count(6, false) <= MAX_ENTRIES as u128);
        assert_eq!(entry_count(12, true), 4096);
        assert!(entry_count(13, true) > MAX_ENTRIES as u128);
        assert_eq!(entry_count(200, true), u128::MAX);
    }

    #[test]
    fn grid_sizes_match_the_specification() {
        assert_eq!(s_grid(1).len(), 19);
        assert_eq!(s_grid(2).len(), 36);
        assert_eq!(s_grid(2).len() * root_combos(2).len(), 144);
        assert_eq!(s_grid(3).len(), 84);
        assert!(s_grid(2).iter().all(|s| s[0] < s[1]));
        assert_eq!(
            root_combos(2),
            vec![vec![P, P], vec![P, M], vec![M, P], vec![M, M]]
        );
    }
}
