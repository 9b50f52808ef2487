//! Cuts inside other cuts go first: a part cut free before its holes are cut can shift under the
//! blade. The order within each depth is the travel order found; only where a hole would come
//! after the loop around it does the order change.

use crate::job::Path;
use crate::stage::outline::inside;

/// The signed area of the polygon through `p`'s points, mm^2.
fn area(p: &Path) -> f64 {
    let n = p.points.len();
    (0..n)
        .map(|k| p.points[k].perp_dot(p.points[(k + 1) % n]))
        .sum::<f64>()
        / 2.0
}

/// How many larger loops among `paths` hold the first point of each (a loop kept as one path,
/// closed or with one tab's gap; an open line holds nothing).
fn depths(paths: &[Path]) -> Vec<usize> {
    let areas: Vec<f64> = paths.iter().map(|p| area(p).abs()).collect();
    (0..paths.len())
        .map(|a| {
            let q = paths[a].points[0];
            (0..paths.len())
                .filter(|&b| {
                    b != a
                        && paths[b].points.len() >= 3
                        && areas[b] > areas[a] * (1.0 + 1e-9) + 1e-9
                        && inside(q, &paths[b].points)
                })
                .count()
        })
        .collect()
}

/// `paths` with the deepest holes first, each depth in its order as given (stable).
pub fn inside_first(paths: Vec<Path>) -> Vec<Path> {
    let depth = depths(&paths);
    if depth.iter().all(|&d| d == 0) {
        return paths;
    }
    let mut indexed: Vec<(usize, Path)> = paths.into_iter().enumerate().collect();
    indexed.sort_by_key(|(k, _)| std::cmp::Reverse(depth[*k]));
    indexed.into_iter().map(|(_, p)| p).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn square(o: f64, s: f64) -> Path {
        let v = |x: f64, y: f64| DVec2::new(o + x * s, o + y * s);
        Path::closed(vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)])
    }

    #[test]
    fn a_hole_is_cut_before_the_loop_around_it_and_the_rest_keep_their_order() {
        let outer = square(0.0, 100.0);
        let hole = square(10.0, 20.0);
        let apart = square(200.0, 10.0);
        let line = Path::open(vec![DVec2::new(300.0, 0.0), DVec2::new(310.0, 0.0)]);
        let paths = vec![
            apart.clone(),
            outer.clone(),
            line.clone(),
            hole.clone(),
            outer.clone(),
        ];
        // The outer loop's two passes hold the hole (depth 2), not each other.
        assert_eq!(depths(&paths), vec![0, 0, 0, 2, 0]);
        assert_eq!(
            inside_first(paths),
            vec![hole, apart.clone(), outer.clone(), line.clone(), outer]
        );
        let flat = vec![apart.clone(), line.clone()];
        assert_eq!(inside_first(flat.clone()), flat);
    }
}
