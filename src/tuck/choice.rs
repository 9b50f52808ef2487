//! Which fin a `[[tuck]]` table gets: its own choice of t-points and roots, or the search's
//! (S12) when it asks for one or its choice fails; with the other root combinations reported
//! beside it.

use super::{Fin, FinClass, Placement, Prefer, SearchResult, SurfaceSet, TuckError};
use crate::geometry::orientation::Side;
use crate::geometry::{Region, RegionKind, Strip};
use crate::tolerance::Tolerances;
use glam::DVec3;

/// The other root combinations of a fin with the same t-points (reported beside the choice).
#[derive(Debug, Clone, PartialEq)]
pub struct Alternative {
    /// The roots.
    pub roots: Vec<crate::tuck::Root>,
    /// The `T_j` and class, or the S13 kind of the failure.
    pub outcome: Result<(Vec<DVec3>, FinClass), &'static str>,
}

/// A fin of the model, with how it was chosen.
#[derive(Debug, Clone, PartialEq)]
pub struct TuckedFin {
    /// The fin.
    pub fin: Fin,
    /// Index of its `[[tuck]]` table.
    pub spec: usize,
    /// The search table, with `search = true`.
    pub search: Option<SearchResult>,
    /// The other root combinations for the chosen t-points.
    pub alternatives: Vec<Alternative>,
    /// With `search = true` and an explicit choice that did not work: why it was replaced.
    pub replaced: Option<String>,
}

/// The region a tuck or a search names, which must be a closed blank region.
pub fn blank_region<'a>(regions: &'a [Region], id: &str) -> Result<&'a Region, TuckError> {
    let region = regions.iter().find(|r| r.id() == id).ok_or_else(|| {
        let known: Vec<String> = regions
            .iter()
            .map(|r| format!("{} ({})", r.id(), r.kind.as_str()))
            .collect();
        TuckError::InvalidTuck {
            region: id.to_string(),
            reason: if known.is_empty() {
                "the design has no blank region (every chain vertex is on its line)".into()
            } else {
                format!("no such region; the design has {}", known.join(", "))
            },
        }
    })?;
    if region.kind != RegionKind::Blank {
        return Err(TuckError::NotAClosedBlankPolygon {
            region: region.id(),
            region_kind: region.kind.as_str(),
        });
    }
    Ok(region)
}

/// What the tucking stage is asked for one blank region (a design's `[[tuck]]` table, a fit's
/// member): where the t-points go and how the search may choose them.
#[derive(Debug, Clone, PartialEq)]
pub struct TuckSpec {
    /// Region id, e.g. `B:3-7`.
    pub region: String,
    /// Placement of the t-points (`S` with no parameters: default `j / (m + 1)`, or searched).
    pub placement: Placement,
    /// `+1/-1` per t-point (empty: all `+1`).
    pub roots: Vec<crate::tuck::Root>,
    /// Choose the parameters and `roots` automatically.
    pub search: bool,
    /// Class ranked first by the search.
    pub prefer: Option<Prefer>,
}

impl TuckSpec {
    /// Whether the t-points go on the extensions (the paper's Sec. 3.2).
    pub fn extends(&self) -> bool {
        self.placement == Placement::Extend
    }

    /// Whether it names a choice of its own (parameters, roots or the extension).
    fn gives_a_choice(&self) -> bool {
        !self.roots.is_empty() || !matches!(&self.placement, Placement::S(s) if s.is_empty())
    }
}

/// Build (or search for) the fin of one `[[tuck]]` table: the given choice, or the search's
/// (S12) with `search = true` where the given one is missing or fails.
pub fn choose(
    strip: &Strip,
    regions: &[Region],
    spec: &TuckSpec,
    index: usize,
    surface: &SurfaceSet,
    outside: Side,
    tol: &Tolerances,
) -> Result<TuckedFin, TuckError> {
    let region = blank_region(regions, &spec.region)?;
    // With `search = true` and an explicit choice, the choice is kept when it is buildable,
    // penetration-free and not mixed; otherwise the search replaces it (and says why).
    let mut replaced = None;
    let given = || super::build_fin(strip, region, &spec.placement, &spec.roots, outside, tol);
    if spec.search && spec.gives_a_choice() {
        match given() {
            Ok(fin) => {
                let hits = super::fin_hits(strip, surface, &[&fin]);
                if super::penetration_free(&[&fin], &hits) {
                    let alternatives = alternatives_of(strip, region, &fin, spec, outside, tol);
                    return Ok(TuckedFin {
                        fin,
                        spec: index,
                        search: None,
                        alternatives,
                        replaced: None,
                    });
                }
                replaced = Some(format!(
                    "the given choice is a {} fin that penetrates",
                    fin.class.as_str()
                ));
            }
            Err(e) => replaced = Some(format!("the given choice fails: {e}")),
        }
    }
    let (fin, search) = if spec.search {
        let prefer = spec.prefer;
        let result = super::search(strip, region, spec.extends(), surface, outside, prefer, tol)?;
        let Some(best) = result.best else {
            return Err(TuckError::SearchNoSolution {
                region: region.id(),
                tried: result.tried,
                counts: format!(
                    "flap {}, tuck {}, on_surface {}, mixed {}, not buildable {}",
                    result.flap,
                    result.tuck,
                    result.on_surface,
                    result.mixed,
                    result.tried - result.flap - result.tuck - result.on_surface - result.mixed
                ),
            });
        };
        let entry = &result.entries[best];
        let placement = if spec.extends() {
            Placement::Extend
        } else {
            Placement::S(entry.s.clone())
        };
        let fin = super::build_fin(strip, region, &placement, &entry.roots, outside, tol)?;
        (fin, Some(result))
    } else {
        (given()?, None)
    };
    let alternatives = alternatives_of(strip, region, &fin, spec, outside, tol);
    let replaced = replaced.map(|why| {
        format!(
            "{why}; the search chose s = {:?}, roots = {} ({})",
            fin.s,
            super::Root::list(&fin.roots),
            fin.class.as_str()
        )
    });
    Ok(TuckedFin {
        fin,
        spec: index,
        search,
        alternatives,
        replaced,
    })
}

/// The most t-points whose other root combinations are listed beside a fin (2^8 - 1 = 255
/// fins built); a larger fin lists none, so a design cannot ask for 2^m builds.
pub const MAX_ALTERNATIVES_M: usize = 8;

/// The other root combinations for the t-points of `fin` (none past [`MAX_ALTERNATIVES_M`]).
fn alternatives_of(
    strip: &Strip,
    region: &Region,
    fin: &Fin,
    spec: &TuckSpec,
    outside: Side,
    tol: &Tolerances,
) -> Vec<Alternative> {
    let m = fin.m();
    if m > MAX_ALTERNATIVES_M {
        return Vec::new();
    }
    let placement = if spec.extends() {
        Placement::Extend
    } else {
        Placement::S(fin.s.clone())
    };
    super::search::root_combos(m)
        .into_iter()
        .filter(|r| *r != fin.roots)
        .map(|roots| {
            let outcome = super::build_fin(strip, region, &placement, &roots, outside, tol)
                .map(|f| (f.big_t.clone(), f.class))
                .map_err(|e| e.kind());
            Alternative { roots, outcome }
        })
        .collect()
}
