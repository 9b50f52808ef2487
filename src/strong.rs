//! Tucks chosen for strength (`prefer = "strong"` in a searched `[[tuck]]`). The model is built
//! as the geometry makes it (the search's first choice); then each such tuck's penetration-free
//! choices are folded with the other fins as they are and weighed under the default load
//! ([`crate::mechanics::strength`]), and the design is built again with the strongest pinned.
//! Tables are weighed in file order, each with the ones before it as chosen.

use crate::design::Design;
use crate::mechanics::SheetStiffness;
use crate::mechanics::strength::{StrongTuck, TuckStrength, strongest};
use crate::model::{BuildError, Model, ModelOptions, Warning, assemble};
use crate::tuck::{self, Fin, Placement, Prefer, SearchResult};

/// A model with its tucks chosen for strength.
#[derive(Debug, Clone)]
pub struct Built {
    /// The model, with the strongest choices as its fins.
    pub model: Model,
    /// How each `prefer = "strong"` tuck was chosen, in file order.
    pub strong: Vec<StrongTuck>,
}

/// The material's stiffness the design names (the default profile's without one).
fn sheet_of(design: &Design) -> Result<SheetStiffness, String> {
    let name = design
        .profile()
        .map_err(|e| e.to_string())?
        .unwrap_or_else(|| crate::plot::DEFAULT_PROFILE.into());
    let material = crate::profile::material(&name).map_err(|e| e.to_string())?;
    Ok(SheetStiffness::of(&material))
}

/// The fins of `model` whose table asks for strength and whose choice the search made (a
/// working choice of the design's own is kept, as with any `prefer`).
fn searched_strong(design: &Design, model: &Model) -> Vec<usize> {
    (0..model.fins.len())
        .filter(|&k| {
            let tf = &model.fins[k];
            design.tucks[tf.spec].spec.prefer == Some(Prefer::Strong) && tf.search.is_some()
        })
        .collect()
}

/// Say of every searched strong tuck of `model` that its choices were not weighed (the
/// studio's rebuild on every edit: weighing takes seconds).
pub fn unweighed(design: &Design, model: &mut Model) {
    for k in searched_strong(design, model) {
        let region = model.fins[k].fin.region.clone();
        model.warnings.push(Warning::StrengthUnknown {
            region,
            why: "the studio does not weigh the choices while you edit (inspect, plot and the other commands do)".into(),
        });
    }
}

/// The distinct fins of a search's `ok` entries, in the order of its ranking: (entry, fin).
fn choices_of(model: &Model, k: usize, result: &SearchResult, extend: bool) -> Vec<(usize, Fin)> {
    let region_id = &model.fins[k].fin.region;
    let Ok(region) = tuck::choice::blank_region(&model.regions, region_id) else {
        return Vec::new();
    };
    let tol = &model.tol;
    let near = tol.merge_rel * model.scale();
    let mut choices: Vec<(usize, Fin)> = Vec::new();
    for e in tuck::search::ranked(&result.entries, region.q.len(), Some(Prefer::Strong)) {
        let entry = &result.entries[e];
        let placement = if extend {
            Placement::Extend
        } else {
            Placement::S(entry.s.clone())
        };
        let Ok(fin) = tuck::build_fin(
            &model.strip,
            region,
            &placement,
            &entry.roots,
            model.outside,
            tol,
        ) else {
            continue;
        };
        // Roots that give the same t-points give the same part: weigh it once.
        let same = |other: &Fin| {
            other
                .big_t
                .iter()
                .zip(&fin.big_t)
                .all(|(a, b)| a.distance(*b) <= near)
                && other
                    .t
                    .iter()
                    .zip(&fin.t)
                    .all(|(a, b)| a.distance(*b) <= near)
        };
        if !choices.iter().any(|(_, other)| same(other)) {
            choices.push((e, fin));
        }
    }
    choices
}

/// Build `design`, its `prefer = "strong"` tucks chosen for strength.
pub fn build(design: &Design, options: &ModelOptions) -> Result<Built, BuildError> {
    let mut model = crate::build(design, options)?;
    let strong_fins = searched_strong(design, &model);
    if strong_fins.is_empty() {
        return Ok(Built {
            model,
            strong: Vec::new(),
        });
    }
    let mut warnings = Vec::new();
    let sheet = match sheet_of(design) {
        Ok(sheet) => sheet,
        Err(why) => {
            for &k in &strong_fins {
                model.warnings.push(Warning::StrengthUnknown {
                    region: model.fins[k].fin.region.clone(),
                    why: format!("the material is not known: {why}"),
                });
            }
            return Ok(Built {
                model,
                strong: Vec::new(),
            });
        }
    };
    let mut pinned = design.clone();
    let mut searches: Vec<(usize, SearchResult)> = Vec::new();
    let mut strong = Vec::new();
    for k in strong_fins {
        let table = model.fins[k].spec;
        let spec = pinned.tucks[table].spec.clone();
        let region = model.fins[k].fin.region.clone();
        let mut result = model.fins[k]
            .search
            .clone()
            .expect("a searched fin has its search");
        let choices = choices_of(&model, k, &result, spec.extends());
        let others: Vec<Fin> = model.fins.iter().map(|f| f.fin.clone()).collect();
        let pattern_of = |c: &(usize, Fin)| {
            let mut fins: Vec<&Fin> = others.iter().collect();
            fins[k] = &c.1;
            assemble(
                &model.strip,
                &model.regions,
                &fins,
                model.outside,
                &model.tol,
            )
            .map_err(|e| e.to_string())
        };
        let Some(weighed) = strongest(&choices, &pattern_of, &sheet) else {
            continue;
        };
        if let Some(why) = weighed.failure() {
            warnings.push(Warning::StrengthUnknown {
                region,
                why: format!("no choice could be analysed: {why}"),
            });
            continue;
        }
        let record = |w: usize| {
            let fin = &choices[weighed.weighed[w].index].1;
            TuckStrength {
                s: fin.s.clone(),
                roots: fin.roots.clone(),
                class: fin.class,
                strength: weighed.strength(w),
            }
        };
        strong.push(StrongTuck {
            region,
            choices: weighed.distinct,
            weighed: weighed.weighed.len(),
            default: record(0),
            chosen: record(weighed.chosen),
        });
        let (entry, fin) = &choices[weighed.index()];
        result.best = Some(*entry);
        searches.push((k, result));
        // Pinned, the choice is kept as the design's own (it builds and does not penetrate).
        let pin = &mut pinned.tucks[table].spec;
        if !spec.extends() {
            pin.placement = Placement::S(fin.s.clone());
        }
        pin.roots = fin.roots.clone();
        model = crate::build(&pinned, options)?;
        for (j, search) in &searches {
            model.fins[*j].search = Some(search.clone());
        }
    }
    model.warnings.extend(warnings);
    Ok(Built { model, strong })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// flap-quad with its tuck searched (for strength, with `prefer`).
    fn design(prefer: &str) -> Design {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("samples/flap-quad.toml"),
        )
        .unwrap()
        .replace(
            "s = [0.3]\nroots = [1]",
            &format!("search = true\n{prefer}"),
        );
        crate::design::parse(std::path::Path::new("flap-quad.toml"), &text).unwrap()
    }

    #[test]
    fn a_strong_tuck_is_the_strongest_weighed_and_the_search_s_first_is_the_default() {
        let options = ModelOptions::default();
        let plain = build(&design(""), &options).unwrap();
        let built = build(&design("prefer = \"strong\""), &options).unwrap();
        assert!(plain.strong.is_empty());
        let [strong] = built.strong.as_slice() else {
            panic!("one strong tuck: {:?}", built.strong);
        };
        // The default is what the search ranks first without `prefer`.
        let first = &plain.model.fins[0].fin;
        assert_eq!(
            (&strong.default.s, &strong.default.roots),
            (&first.s, &first.roots)
        );
        // The fin is the chosen one, and it is no weaker than the default under the load.
        let model = &built.model;
        let fin = &model.fins[0].fin;
        assert_eq!(
            (&fin.s, &fin.roots),
            (&strong.chosen.s, &strong.chosen.roots)
        );
        let chosen = strong.chosen.strength.unwrap();
        let default = strong.default.strength.unwrap();
        assert!(
            chosen.stronger(&default).is_le(),
            "{chosen:?} vs {default:?}"
        );
        // Here another choice is stiffer, so the choice changed and the search table says so.
        assert_ne!(strong.chosen.s, strong.default.s, "{}", strong.summary());
        let search = model.fins[0].search.as_ref().unwrap();
        assert_eq!(search.entries[search.best.unwrap()].s, fin.s);
        assert!(strong.weighed >= 2 && strong.weighed <= strong.choices);
        // Its strength is the load analysis of the model built with it.
        let sheet = sheet_of(&design("")).unwrap();
        let again = crate::mechanics::strength::Strength::of(&model.pattern, &sheet).unwrap();
        assert_eq!(again, chosen);
    }

    #[test]
    fn unweighed_the_search_s_first_is_kept_and_said() {
        let d = design("prefer = \"strong\"");
        let mut model = crate::build(&d, &ModelOptions::default()).unwrap();
        let plain = crate::build(&design(""), &ModelOptions::default()).unwrap();
        assert_eq!(model.fins[0].fin, plain.fins[0].fin);
        unweighed(&d, &mut model);
        assert!(
            model
                .warnings
                .iter()
                .any(|w| matches!(w, Warning::StrengthUnknown { region, .. } if region == "R:2-6"))
        );
    }
}
