//! A load-deflection curve as an SVG chart: deflection (mm) across, load (N) up, the load asked
//! for as a dashed line and a collapse load as a marked point.

use std::fmt::Write as _;

/// What the chart shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve<'a> {
    /// The title.
    pub title: &'a str,
    /// (load N, deflection mm) pairs, in path order.
    pub path: &'a [[f64; 2]],
    /// The load asked for, N.
    pub target_n: f64,
    /// The collapse load, N, with its deflection, mm.
    pub collapse: Option<[f64; 2]>,
}

/// A round step for an axis running to `top` with about five ticks.
fn tick_step(top: f64) -> f64 {
    let raw = top.max(1e-9) / 5.0;
    let power = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * power)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * power)
}

/// The chart as an SVG document, 160 x 110 mm.
pub fn svg(curve: &Curve) -> String {
    let (w, h) = (160.0, 110.0);
    let (left, right, bottom, top) = (20.0, 8.0, 14.0, 12.0);
    let max_d = curve
        .path
        .iter()
        .map(|p| p[1])
        .fold(0.0f64, f64::max)
        .max(1e-6);
    let max_n = curve
        .path
        .iter()
        .map(|p| p[0])
        .fold(curve.target_n, f64::max)
        * 1.1;
    let (step_d, step_n) = (tick_step(max_d), tick_step(max_n));
    let (end_d, end_n) = (
        (max_d / step_d).ceil() * step_d,
        (max_n / step_n).ceil() * step_n,
    );
    let x = |d: f64| left + (w - left - right) * d / end_d;
    let y = |n: f64| h - bottom - (h - bottom - top) * n / end_n;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}mm\" height=\"{h}mm\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">"
    );
    let title = crate::write::svg::xml_escape(curve.title);
    let _ = writeln!(o, "<title>{title}</title>");
    let _ = writeln!(o, "<rect width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>");
    let _ = writeln!(
        o,
        "<text x=\"{left}\" y=\"7\" font-size=\"4\">{title}</text>"
    );
    // Grid and ticks.
    let mut d = 0.0;
    while d <= end_d + 1e-9 * end_d {
        let _ = writeln!(
            o,
            "<line x1=\"{0:.2}\" y1=\"{1:.2}\" x2=\"{0:.2}\" y2=\"{2:.2}\" stroke=\"#dddddd\" stroke-width=\"0.2\"/><text x=\"{0:.2}\" y=\"{3:.2}\" font-size=\"3\" text-anchor=\"middle\">{4}</text>",
            x(d),
            y(0.0),
            y(end_n),
            y(0.0) + 4.5,
            trim(d)
        );
        d += step_d;
    }
    let mut n = 0.0;
    while n <= end_n + 1e-9 * end_n {
        let _ = writeln!(
            o,
            "<line x1=\"{0:.2}\" y1=\"{1:.2}\" x2=\"{2:.2}\" y2=\"{1:.2}\" stroke=\"#dddddd\" stroke-width=\"0.2\"/><text x=\"{3:.2}\" y=\"{4:.2}\" font-size=\"3\" text-anchor=\"end\">{5}</text>",
            x(0.0),
            y(n),
            x(end_d),
            x(0.0) - 1.5,
            y(n) + 1.0,
            trim(n)
        );
        n += step_n;
    }
    let _ = writeln!(
        o,
        "<polyline points=\"{:.2},{:.2} {:.2},{:.2} {:.2},{:.2}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.3\"/>",
        x(0.0),
        y(end_n),
        x(0.0),
        y(0.0),
        x(end_d),
        y(0.0)
    );
    let _ = writeln!(
        o,
        "<text x=\"{:.2}\" y=\"{:.2}\" font-size=\"3.5\" text-anchor=\"middle\">deflection at the load (mm)</text>",
        (x(0.0) + x(end_d)) / 2.0,
        h - 2.0
    );
    let _ = writeln!(
        o,
        "<text transform=\"translate(5 {:.2}) rotate(-90)\" font-size=\"3.5\" text-anchor=\"middle\">load (N)</text>",
        (y(0.0) + y(end_n)) / 2.0
    );
    // The load asked for.
    let _ = writeln!(
        o,
        "<line x1=\"{0:.2}\" y1=\"{1:.2}\" x2=\"{2:.2}\" y2=\"{1:.2}\" stroke=\"#2a9d8f\" stroke-width=\"0.4\" stroke-dasharray=\"2 1.5\"/><text x=\"{2:.2}\" y=\"{3:.2}\" font-size=\"3\" fill=\"#2a9d8f\" text-anchor=\"end\">load asked for: {4:.1} N</text>",
        x(0.0),
        y(curve.target_n),
        x(end_d),
        y(curve.target_n) - 1.2,
        curve.target_n
    );
    let points: Vec<String> = curve
        .path
        .iter()
        .map(|p| format!("{:.3},{:.3}", x(p[1]), y(p[0])))
        .collect();
    let _ = writeln!(
        o,
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#1d3557\" stroke-width=\"0.6\" stroke-linejoin=\"round\"/>",
        points.join(" ")
    );
    if let Some([n, d]) = curve.collapse {
        let _ = writeln!(
            o,
            "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"1.2\" fill=\"#e63946\"/><text x=\"{:.2}\" y=\"{:.2}\" font-size=\"3\" fill=\"#e63946\">collapse: {} N</text>",
            x(d),
            y(n),
            x(d) + 2.0,
            y(n) - 2.0,
            trim((n * 10.0).round() / 10.0)
        );
    }
    o.push_str("</svg>\n");
    o
}

/// A tick label: no trailing zeros.
fn trim(v: f64) -> String {
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round() {
        assert_eq!(tick_step(143.0), 50.0);
        assert_eq!(tick_step(0.9), 0.2);
        assert_eq!(tick_step(12.0), 2.5);
        assert_eq!(trim(2.50), "2.5");
        assert_eq!(trim(100.0), "100");
    }

    #[test]
    fn the_chart_draws_the_path_the_target_and_the_collapse() {
        let path = [[0.0, 0.0], [10.0, 1.0], [21.4, 3.0], [18.0, 4.0]];
        let chart = svg(&Curve {
            title: "stool <sliding>",
            path: &path,
            target_n: 127.5,
            collapse: Some([21.4, 3.0]),
        });
        assert!(chart.contains("stool &lt;sliding&gt;"));
        assert!(chart.contains("load asked for: 127.5 N"));
        assert!(chart.contains("collapse: 21.4 N"));
        // The curve's last point: 4 mm of 4 across (x = 152), 18 N of 150 up.
        assert!(chart.contains("152.000,"), "{chart}");
    }
}
