//! Nearest neighbour: from the pen's position, always the nearest free stroke end next, the
//! stroke reversed when that end is its end. The cheapest construction, and the one every
//! other is compared with.

use super::nearest::Grid;
use super::stroke::{Ends, OrientedStroke};
use glam::DVec2;

/// Greedy nearest neighbour with reversal from `start`: the order and the orientation.
pub fn order(ends: &[Ends], start: DVec2) -> Vec<OrientedStroke> {
    let n = ends.len();
    // End point ids: 2k = start of stroke k, 2k+1 = its end.
    let points: Vec<DVec2> = ends.iter().flat_map(|e| [e.a, e.b]).collect();
    let grid = Grid::new(&points);
    let mut used = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut at = start;
    for _ in 0..n {
        let mut best: Option<(u32, f64)> = None;
        grid.rings(at, |event, ring_d| match event {
            Some(id) => {
                if !used[(id / 2) as usize] {
                    let d = points[id as usize].distance_squared(at);
                    if best.is_none_or(|(bid, bd)| d < bd || (d == bd && id < bid)) {
                        best = Some((id, d));
                    }
                }
                false
            }
            None => best.is_some_and(|(_, bd)| ring_d * ring_d > bd),
        });
        let (id, _) = best.expect("a stroke is left");
        let next = OrientedStroke::entered_at(id as usize);
        used[next.stroke] = true;
        order.push(next);
        at = next.ends(ends).b;
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_end_first_the_stroke_reversed_when_it_is_its_end() {
        let ends = vec![
            Ends {
                a: DVec2::new(10.0, 0.0),
                b: DVec2::new(5.0, 0.0),
            },
            Ends {
                a: DVec2::new(1.0, 0.0),
                b: DVec2::new(2.0, 0.0),
            },
        ];
        let second = OrientedStroke {
            stroke: 0,
            reversed: true,
        };
        assert_eq!(
            order(&ends, DVec2::ZERO),
            vec![OrientedStroke::forward(1), second]
        );
    }
}
