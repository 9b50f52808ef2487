//! Single-stroke lettering a cutter can draw on the material (piece ids on the glue laps): capital
//! letters, digits, `-` and `>`, each glyph polylines on a 2 x 4 grid, advanced by 3 units.

use crate::job::Path;
use glam::DVec2;

/// Glyph strokes on the 2 x 4 grid (x right, y up); `None` for a character not drawn.
fn glyph(c: char) -> Option<&'static [&'static [(f64, f64)]]> {
    Some(match c {
        '0' | 'O' => &[&[(0.0, 0.0), (2.0, 0.0), (2.0, 4.0), (0.0, 4.0), (0.0, 0.0)]],
        '1' => &[&[(0.0, 3.0), (1.0, 4.0), (1.0, 0.0)]],
        '2' => &[&[
            (0.0, 4.0),
            (2.0, 4.0),
            (2.0, 2.0),
            (0.0, 2.0),
            (0.0, 0.0),
            (2.0, 0.0),
        ]],
        '3' => &[
            &[(0.0, 4.0), (2.0, 4.0), (2.0, 0.0), (0.0, 0.0)],
            &[(0.0, 2.0), (2.0, 2.0)],
        ],
        '4' => &[
            &[(0.0, 4.0), (0.0, 2.0), (2.0, 2.0)],
            &[(2.0, 4.0), (2.0, 0.0)],
        ],
        '5' | 'S' => &[&[
            (2.0, 4.0),
            (0.0, 4.0),
            (0.0, 2.0),
            (2.0, 2.0),
            (2.0, 0.0),
            (0.0, 0.0),
        ]],
        '6' => &[&[
            (2.0, 4.0),
            (0.0, 4.0),
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 2.0),
            (0.0, 2.0),
        ]],
        '7' => &[&[(0.0, 4.0), (2.0, 4.0), (1.0, 0.0)]],
        '8' => &[
            &[(0.0, 0.0), (2.0, 0.0), (2.0, 4.0), (0.0, 4.0), (0.0, 0.0)],
            &[(0.0, 2.0), (2.0, 2.0)],
        ],
        '9' => &[&[
            (2.0, 2.0),
            (0.0, 2.0),
            (0.0, 4.0),
            (2.0, 4.0),
            (2.0, 0.0),
            (0.0, 0.0),
        ]],
        'A' => &[
            &[(0.0, 0.0), (0.0, 3.0), (1.0, 4.0), (2.0, 3.0), (2.0, 0.0)],
            &[(0.0, 2.0), (2.0, 2.0)],
        ],
        'B' => &[&[
            (0.0, 0.0),
            (0.0, 4.0),
            (1.5, 4.0),
            (2.0, 3.5),
            (2.0, 2.5),
            (1.5, 2.0),
            (0.0, 2.0),
            (1.5, 2.0),
            (2.0, 1.5),
            (2.0, 0.5),
            (1.5, 0.0),
            (0.0, 0.0),
        ]],
        'C' => &[&[(2.0, 4.0), (0.0, 4.0), (0.0, 0.0), (2.0, 0.0)]],
        'D' => &[&[
            (0.0, 0.0),
            (0.0, 4.0),
            (1.0, 4.0),
            (2.0, 3.0),
            (2.0, 1.0),
            (1.0, 0.0),
            (0.0, 0.0),
        ]],
        'E' => &[
            &[(2.0, 4.0), (0.0, 4.0), (0.0, 0.0), (2.0, 0.0)],
            &[(0.0, 2.0), (1.5, 2.0)],
        ],
        'F' => &[
            &[(2.0, 4.0), (0.0, 4.0), (0.0, 0.0)],
            &[(0.0, 2.0), (1.5, 2.0)],
        ],
        'G' => &[&[
            (2.0, 4.0),
            (0.0, 4.0),
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 2.0),
            (1.0, 2.0),
        ]],
        'H' => &[
            &[(0.0, 0.0), (0.0, 4.0)],
            &[(2.0, 0.0), (2.0, 4.0)],
            &[(0.0, 2.0), (2.0, 2.0)],
        ],
        'I' => &[
            &[(1.0, 0.0), (1.0, 4.0)],
            &[(0.0, 0.0), (2.0, 0.0)],
            &[(0.0, 4.0), (2.0, 4.0)],
        ],
        'J' => &[&[(2.0, 4.0), (2.0, 0.0), (0.0, 0.0), (0.0, 1.0)]],
        'K' => &[
            &[(0.0, 0.0), (0.0, 4.0)],
            &[(2.0, 4.0), (0.0, 2.0), (2.0, 0.0)],
        ],
        'L' => &[&[(0.0, 4.0), (0.0, 0.0), (2.0, 0.0)]],
        'M' => &[&[(0.0, 0.0), (0.0, 4.0), (1.0, 2.0), (2.0, 4.0), (2.0, 0.0)]],
        'N' => &[&[(0.0, 0.0), (0.0, 4.0), (2.0, 0.0), (2.0, 4.0)]],
        'P' => &[&[(0.0, 0.0), (0.0, 4.0), (2.0, 4.0), (2.0, 2.0), (0.0, 2.0)]],
        'Q' => &[
            &[(0.0, 0.0), (0.0, 4.0), (2.0, 4.0), (2.0, 0.0), (0.0, 0.0)],
            &[(1.0, 1.0), (2.0, 0.0)],
        ],
        'R' => &[&[
            (0.0, 0.0),
            (0.0, 4.0),
            (2.0, 4.0),
            (2.0, 2.0),
            (0.0, 2.0),
            (2.0, 0.0),
        ]],
        'T' => &[&[(0.0, 4.0), (2.0, 4.0)], &[(1.0, 4.0), (1.0, 0.0)]],
        'U' => &[&[(0.0, 4.0), (0.0, 0.0), (2.0, 0.0), (2.0, 4.0)]],
        'V' => &[&[(0.0, 4.0), (1.0, 0.0), (2.0, 4.0)]],
        'W' => &[&[(0.0, 4.0), (0.0, 0.0), (1.0, 2.0), (2.0, 0.0), (2.0, 4.0)]],
        'X' => &[&[(0.0, 0.0), (2.0, 4.0)], &[(0.0, 4.0), (2.0, 0.0)]],
        'Y' => &[
            &[(0.0, 4.0), (1.0, 2.0), (2.0, 4.0)],
            &[(1.0, 2.0), (1.0, 0.0)],
        ],
        'Z' => &[&[(0.0, 4.0), (2.0, 4.0), (0.0, 0.0), (2.0, 0.0)]],
        '-' => &[&[(0.0, 2.0), (2.0, 2.0)]],
        '>' => &[&[(0.0, 4.0), (2.0, 2.0), (0.0, 0.0)]],
        _ => return None,
    })
}

/// Grid units per character (glyph 2 wide, 1 apart).
const ADVANCE: f64 = 3.0;

/// The length of `text` drawn `height` mm high, mm.
pub fn text_length(text: &str, height: f64) -> f64 {
    let n = text.chars().count() as f64;
    (n * ADVANCE - 1.0).max(0.0) * height / 4.0
}

/// `text` as strokes, `height` mm high, its baseline starting at `at` and running along the
/// unit vector `dir` (the glyphs' up is `dir` turned a quarter left). Characters without a
/// glyph leave a space.
pub fn text_paths(text: &str, at: DVec2, dir: DVec2, height: f64) -> Vec<Path> {
    let unit = height / 4.0;
    let up = dir.perp();
    let mut out = Vec::new();
    for (k, c) in text.chars().enumerate() {
        let Some(strokes) = glyph(c.to_ascii_uppercase()) else {
            continue;
        };
        let origin = at + dir * (k as f64 * ADVANCE * unit);
        for stroke in strokes.iter() {
            out.push(Path::open(
                stroke
                    .iter()
                    .map(|&(x, y)| origin + dir * (x * unit) + up * (y * unit))
                    .collect(),
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_tile_name_character_has_a_glyph_inside_its_box() {
        for c in "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789->".chars() {
            let paths = text_paths(&c.to_string(), DVec2::ZERO, DVec2::X, 4.0);
            assert!(!paths.is_empty(), "{c}");
            for p in paths.iter().flat_map(|p| &p.points) {
                assert!(
                    p.x >= 0.0 && p.x <= 2.0 && p.y >= 0.0 && p.y <= 4.0,
                    "{c}: {p}"
                );
            }
        }
    }

    #[test]
    fn text_runs_along_its_direction() {
        // "A1" 8 mm high upwards: the second glyph starts 6 mm up, the glyphs' up is -x.
        let paths = text_paths("A1", DVec2::new(10.0, 0.0), DVec2::Y, 8.0);
        let one = paths.last().unwrap();
        assert_eq!(one.points[1], DVec2::new(10.0 - 8.0, 6.0 + 2.0));
        assert!((text_length("A1", 8.0) - 10.0).abs() < 1e-12);
    }
}
