//! What the benchmarks share: the generated designs they time.

/// A design of order `order` with `rings` rings, named `name`: radius 20 mm plus 1.5 mm a ring,
/// the odd rings 0.6 mm further out (so every ring folds), every branch 1; `tables` (edits,
/// tucks) follow the shape.
pub fn generated(name: &str, order: usize, rings: usize, tables: &str) -> String {
    let radii: Vec<String> = (1..=rings)
        .map(|i| {
            format!(
                "{:.3}",
                20.0 + 1.5 * i as f64 + if i % 2 == 1 { 0.6 } else { 0.0 }
            )
        })
        .collect();
    format!(
        "format = 1\nname = \"{name}\"\n[shape]\norder = {order}\nphi_deg = 120.0\nradii_mm = [{}]\nbranch = [{}]\n{tables}",
        radii.join(", "),
        vec!["1"; rings - 1].join(", ")
    )
}
