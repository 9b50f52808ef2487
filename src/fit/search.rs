//! The search of `fit` over the unit cube of a family's parameters: a sampled start (a seeded
//! generator, so a seed gives the same candidates on every machine), then a compass search from
//! the best few starts (each parameter stepped both ways, the step halved when no step helps).
//! The objective may be infinite (a design that fails); the search only compares values.

/// A point of the unit cube and its objective.
#[derive(Debug, Clone, PartialEq)]
pub struct Scored {
    /// The point, each coordinate in [0, 1].
    pub x: Vec<f64>,
    /// Its objective (lower is better).
    pub value: f64,
}

/// How much work a search does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// Sampled starts.
    pub samples: usize,
    /// Starts refined by the compass search.
    pub refined: usize,
    /// The compass search stops when its step falls below this.
    pub min_step: f64,
    /// Or after this many evaluations per start.
    pub evaluations: usize,
}

/// Every point evaluated, best first (ties by order of evaluation), from `samples` random
/// starts in `[0, 1]^dim` and a compass search from the best `refined` finite ones.
/// `evaluate` runs over a batch at once (it may use several threads; the order is kept).
pub fn search(
    dim: usize,
    seed: u64,
    budget: Budget,
    evaluate: &dyn Fn(Vec<Vec<f64>>) -> Vec<f64>,
) -> Vec<Scored> {
    let mut rng = crate::seeded::Rng::new(seed);
    let starts: Vec<Vec<f64>> = (0..budget.samples)
        .map(|_| (0..dim).map(|_| rng.unit()).collect())
        .collect();
    let values = evaluate(starts.clone());
    let mut all: Vec<Scored> = starts
        .into_iter()
        .zip(values)
        .map(|(x, value)| Scored { x, value })
        .collect();
    let mut best: Vec<Scored> = sorted(all.clone());
    best.retain(|s| s.value.is_finite());
    best.truncate(budget.refined);
    for start in best {
        all.extend(compass(start, budget, evaluate));
    }
    sorted(all)
}

fn sorted(mut v: Vec<Scored>) -> Vec<Scored> {
    // A stable sort keeps the order of evaluation among equal values.
    v.sort_by(|a, b| a.value.total_cmp(&b.value));
    v
}

/// The compass search from `start`: all 2 dim neighbours at the current step evaluated as a
/// batch, the best taken if it improves, else the step halved. Returns every point evaluated.
fn compass(
    start: Scored,
    budget: Budget,
    evaluate: &dyn Fn(Vec<Vec<f64>>) -> Vec<f64>,
) -> Vec<Scored> {
    let mut here = start;
    let mut step = 0.125;
    let mut seen = Vec::new();
    let mut spent = 0;
    while step >= budget.min_step && spent < budget.evaluations {
        let mut batch = Vec::new();
        for k in 0..here.x.len() {
            for sign in [1.0, -1.0] {
                let mut x = here.x.clone();
                x[k] = (x[k] + sign * step).clamp(0.0, 1.0);
                if x != here.x {
                    batch.push(x);
                }
            }
        }
        spent += batch.len();
        let values = evaluate(batch.clone());
        let mut improved = None;
        for (x, value) in batch.into_iter().zip(values) {
            if value < here.value && improved.as_ref().is_none_or(|s: &Scored| value < s.value) {
                improved = Some(Scored {
                    x: x.clone(),
                    value,
                });
            }
            seen.push(Scored { x, value });
        }
        match improved {
            Some(s) => here = s,
            None => step /= 2.0,
        }
    }
    seen
}

#[cfg(test)]
mod tests {
    use super::*;

    fn budget() -> Budget {
        Budget {
            samples: 16,
            refined: 2,
            min_step: 1e-4,
            evaluations: 2000,
        }
    }

    #[test]
    fn the_search_finds_the_minimum_of_a_bowl_and_skips_infinite_values() {
        let target = [0.3, 0.77, 0.51];
        let f = |xs: Vec<Vec<f64>>| -> Vec<f64> {
            xs.iter()
                .map(|x| {
                    if x[0] > 0.9 {
                        return f64::INFINITY;
                    }
                    x.iter().zip(target).map(|(a, b)| (a - b) * (a - b)).sum()
                })
                .collect()
        };
        let all = search(3, 7, budget(), &f);
        let best = &all[0];
        for (a, b) in best.x.iter().zip(target) {
            assert!((a - b).abs() < 1e-3, "{:?}", best.x);
        }
        assert!(all.windows(2).all(|w| w[0].value <= w[1].value));
        // The same seed, the same points; another seed, other starts.
        assert_eq!(search(3, 7, budget(), &f), all);
        assert_ne!(search(3, 8, budget(), &f), all);
    }
}
