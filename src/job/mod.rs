//! The job model: what a writer sees. A job is one file for one side of one sheet: the sheet
//! size, the side, and layers of polylines in millimetres (sheet frame: origin at the lower
//! left, Y up), each layer with its tool settings already resolved.
//!
//! Writers import this module and nothing above it.

use crate::crease::CreaseKind;
pub use crate::crease::Side;
use glam::DVec2;
use serde::Serialize;

/// One segment of the full crease pattern (CP mm; fold in radians, valley > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start.
    pub a: DVec2,
    /// End.
    pub b: DVec2,
    /// Kind, as the crease stage classifies it.
    pub kind: CreaseKind,
    /// Signed fold angle, radians.
    pub fold: f64,
}

impl Segment {
    /// Every edge of a crease pattern, in its order (segment `i` is crease `i`).
    pub fn all(pattern: &crate::crease::CreasePattern) -> Vec<Segment> {
        pattern
            .creases
            .iter()
            .map(|c| Segment {
                a: pattern.cp[c.v[0]],
                b: pattern.cp[c.v[1]],
                kind: c.kind,
                fold: c.fold,
            })
            .collect()
    }
}

/// The runs of one sheet, in the order a person runs them: the front's scores, the back's
/// scores after the flip, then the through-cuts with the sheet still face down, so nothing is
/// freed from the sheet before its last score.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Step {
    /// Registration, then the front's scores (sheet face up).
    Front,
    /// Check marks, then the back's scores (sheet turned over the flip axis).
    Back,
    /// The through-cuts that free the part, in the back's frame (sheet still face down).
    Cut,
}

impl Step {
    /// `front`, `back` or `cut`.
    pub fn as_str(self) -> &'static str {
        match self {
            Step::Front => "front",
            Step::Back => "back",
            Step::Cut => "cut",
        }
    }

    /// The side of the sheet that faces up during the step.
    pub fn side(self) -> Side {
        match self {
            Step::Front => Side::Front,
            Step::Back | Step::Cut => Side::Back,
        }
    }
}

/// The line the sheet is turned over for the back job.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum FlipAxis {
    /// The vertical centre line `x = W/2` (default).
    Vertical,
    /// The horizontal centre line `y = H/2`.
    Horizontal,
}

/// What a layer is for; writers map roles to file conventions (DXF layer names, colours).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// Mountain scores.
    Mountain,
    /// Valley scores.
    Valley,
    /// Almost flat creases scored lightly.
    Flat,
    /// Pin holes cut through the sheet's margin on the front (with the cut tool), to register the
    /// sheet again after the flip.
    Pins,
    /// Check marks drawn on the back where the pin holes must appear after the flip.
    Registration,
    /// The asymmetric orientation glyph (drawn) that reads right only after the correct flip.
    Orientation,
    /// Through cuts: the paper outline, run last.
    Cut,
    /// Not for the cutter: the 100 mm reference square, labels, alignment ticks.
    Reference,
}

/// How a layer of one role is named and coloured in every writer (DXF, SVG, PDF), so a CAM user
/// maps the same names and colours whichever file they import. The colours are AutoCAD's
/// indexed colours and their exact RGB values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LayerStyle {
    /// The layer's name (DXF layer, SVG group id and label, PDF layer).
    pub name: String,
    /// AutoCAD colour index (DXF).
    pub aci: u8,
    /// The same colour as RGB (SVG, PDF).
    pub rgb: [u8; 3],
}

impl Role {
    /// The role's layer name and colour (see [`LayerStyle`]): the pin holes, cut, in a colour
    /// of their own; the check marks and the glyph, drawn, in another.
    pub fn style(self) -> LayerStyle {
        let (name, aci, rgb) = match self {
            Role::Mountain => ("SCORE_MOUNTAIN", 1, [255, 0, 0]),
            Role::Valley => ("SCORE_VALLEY", 5, [0, 0, 255]),
            Role::Flat => ("SCORE_FLAT", 3, [0, 255, 0]),
            Role::Pins => ("PIN_HOLES", 30, [255, 127, 0]),
            Role::Registration => ("CHECK_MARKS", 6, [255, 0, 255]),
            Role::Orientation => ("ORIENTATION", 6, [255, 0, 255]),
            Role::Cut => ("CUT", 7, [0, 0, 0]),
            Role::Reference => ("REFERENCE", 8, [128, 128, 128]),
        };
        LayerStyle {
            name: name.to_string(),
            aci,
            rgb,
        }
    }
}

/// The colours of a calibration ladder's rungs per scoring role (AutoCAD index, RGB), shades of
/// the role's hue apart from each other and from every role's colour.
const RUNG_COLOURS: [(Role, [Colour; MAX_RUNGS]); 3] = [
    (
        Role::Mountain,
        [
            (240, [255, 0, 63]),
            (12, [165, 0, 0]),
            (20, [255, 63, 0]),
            (14, [127, 0, 0]),
            (230, [255, 0, 127]),
        ],
    ),
    (
        Role::Valley,
        [
            (150, [0, 127, 255]),
            (172, [0, 0, 165]),
            (174, [0, 0, 127]),
            (130, [0, 255, 255]),
            (134, [0, 127, 127]),
        ],
    ),
    (
        Role::Flat,
        [
            (92, [0, 165, 0]),
            (94, [0, 127, 0]),
            (60, [191, 255, 0]),
            (114, [0, 127, 63]),
            (74, [63, 127, 0]),
        ],
    ),
];

/// How many rungs a ladder may have: one colour each.
pub const MAX_RUNGS: usize = 5;

/// An AutoCAD colour index and its RGB.
type Colour = (u8, [u8; 3]);

/// Resolved tool settings of a layer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tool {
    /// Tool / pen number (HPGL `SP`).
    pub pen: u32,
    /// Force, g (the HPGL writer converts to the device's levels).
    pub force: f64,
    /// Speed, mm/s.
    pub speed_mm_s: f64,
    /// How many times each path is run.
    pub passes: u32,
}

impl Tool {
    /// The settings of a layer the device does not run (reference geometry, display pages).
    pub fn none() -> Tool {
        Tool {
            pen: 0,
            force: 0.0,
            speed_mm_s: 1.0,
            passes: 1,
        }
    }
}

/// What a score is of: the crease (its index among the segments the split was given), its kind
/// and signed fold angle (radians, S9). The side that scores it is its job's ([`Job::side`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Fold {
    /// Index of the crease among the split's segments.
    pub crease: usize,
    /// Mountain, valley or flat.
    pub kind: CreaseKind,
    /// The signed fold angle, radians.
    pub angle: f64,
}

/// A polyline in sheet millimetres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Path {
    /// The points, at least two.
    pub points: Vec<DVec2>,
    /// Whether the last point joins the first.
    pub closed: bool,
    /// The crease it scores, from the split until the ordering joins strokes (a stroke of two
    /// creases is of neither); `None` for cuts, marks and drawn lines.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fold: Option<Fold>,
}

impl Path {
    /// An open polyline.
    pub fn open(points: Vec<DVec2>) -> Path {
        Path {
            points,
            closed: false,
            fold: None,
        }
    }

    /// A closed polygon.
    pub fn closed(points: Vec<DVec2>) -> Path {
        Path {
            points,
            closed: true,
            fold: None,
        }
    }

    /// The score of one crease, `a` to `b`.
    pub fn score(a: DVec2, b: DVec2, fold: Fold) -> Path {
        Path {
            fold: Some(fold),
            ..Path::open(vec![a, b])
        }
    }

    /// Drawn length (mm), closing segment included.
    pub fn length(&self) -> f64 {
        let mut l: f64 = self.points.windows(2).map(|w| (w[1] - w[0]).length()).sum();
        if self.closed && self.points.len() > 2 {
            l += (self.points[0] - self.points[self.points.len() - 1]).length();
        }
        l
    }

    /// Start and end point (the end of a closed path is its start).
    pub fn ends(&self) -> (DVec2, DVec2) {
        let first = self.points[0];
        (
            first,
            if self.closed {
                first
            } else {
                *self.points.last().unwrap()
            },
        )
    }

    /// The points in drawing order, closing point repeated for closed paths.
    pub fn drawn_points(&self) -> Vec<DVec2> {
        let mut v = self.points.clone();
        if self.closed {
            v.push(self.points[0]);
        }
        v
    }
}

/// A text label (tile names, notes); only for readers that show text.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Label {
    /// Lower-left corner of the text, mm.
    pub at: DVec2,
    /// Cap height, mm.
    pub height: f64,
    /// The text (ASCII).
    pub text: String,
}

/// One layer of a job. What it is, is its role: every writer names and colours a layer by its
/// role in its own format's terms (DXF layers, SVG groups, PDF layers).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Layer {
    /// A name of its own where one role has several layers (the parts of a guide page); the
    /// writers that show names use it instead of the role's.
    pub label: Option<&'static str>,
    /// What it is.
    pub role: Role,
    /// The rung of a calibration ladder (0-based, below [`MAX_RUNGS`]) a scoring layer is: its
    /// own layer (`SCORE_MOUNTAIN_R1`, ..) and colour in every writer.
    pub rung: Option<usize>,
    /// Whether the cutter runs it (false for reference geometry).
    pub cut_by_device: bool,
    /// Tool settings (for `cut_by_device` layers).
    pub tool: Tool,
    /// Dash pattern for display (mm on, mm off), e.g. perforated lines in the PDF.
    pub dash_mm: Option<[f64; 2]>,
    /// The geometry.
    pub paths: Vec<Path>,
    /// Texts.
    pub labels: Vec<Label>,
}

impl Layer {
    /// An empty layer of `role` run with `tool` (reference layers are not run).
    pub fn new(role: Role, tool: Tool) -> Layer {
        Layer {
            label: None,
            role,
            rung: None,
            cut_by_device: role != Role::Reference,
            tool,
            dash_mm: None,
            paths: Vec::new(),
            labels: Vec::new(),
        }
    }

    /// The layer's name and colour in every writer: its role's, or its rung's.
    pub fn style(&self) -> LayerStyle {
        let base = self.role.style();
        let rung = self.rung.and_then(|k| {
            let (_, colours) = RUNG_COLOURS.iter().find(|(r, _)| *r == self.role)?;
            colours.get(k).map(|c| (k, *c))
        });
        match rung {
            Some((k, (aci, rgb))) => LayerStyle {
                name: format!("{}_R{}", base.name, k + 1),
                aci,
                rgb,
            },
            None => base,
        }
    }

    /// Total drawn length of the layer's paths, mm (one pass).
    pub fn length(&self) -> f64 {
        self.paths.iter().map(Path::length).sum()
    }
}

/// Which tile of a tiled pattern a job is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct TileId {
    /// Row from the bottom, 0-based.
    pub row: usize,
    /// Column from the left, 0-based.
    pub col: usize,
}

impl TileId {
    /// `A1`-style name: row letters from the bottom (A..Z, then AA, AB, .., as spreadsheet
    /// columns, so no two rows share a name), column number.
    pub fn name(&self) -> String {
        let mut letters = Vec::new();
        let mut n = self.row + 1;
        while n > 0 {
            n -= 1;
            letters.push(b'A' + (n % 26) as u8);
            n /= 26;
        }
        letters.reverse();
        format!(
            "{}{}",
            String::from_utf8(letters).expect("ASCII"),
            self.col + 1
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_rung_has_a_colour_and_name_of_its_own() {
        let roles = [
            Role::Mountain,
            Role::Valley,
            Role::Flat,
            Role::Pins,
            Role::Registration,
            Role::Orientation,
            Role::Cut,
            Role::Reference,
        ];
        let mut seen: Vec<LayerStyle> = roles.iter().map(|r| r.style()).collect();
        for role in [Role::Mountain, Role::Valley, Role::Flat] {
            for k in 0..MAX_RUNGS {
                let mut layer = Layer::new(role, Tool::none());
                layer.rung = Some(k);
                let style = layer.style();
                assert_eq!(style.name, format!("{}_R{}", role.style().name, k + 1));
                for other in &seen {
                    assert_ne!(style.name, other.name);
                    assert_ne!(style.aci, other.aci, "{} and {}", style.name, other.name);
                    assert_ne!(style.rgb, other.rgb, "{} and {}", style.name, other.name);
                }
                seen.push(style);
            }
        }
    }

    #[test]
    fn a_cam_user_can_tell_the_pin_holes_from_the_drawn_marks() {
        let all = [
            Role::Mountain,
            Role::Valley,
            Role::Flat,
            Role::Pins,
            Role::Registration,
            Role::Orientation,
            Role::Cut,
            Role::Reference,
        ];
        // One name per role; the pin holes' colour is no other layer's.
        let names: std::collections::BTreeSet<_> = all.iter().map(|r| r.style().name).collect();
        assert_eq!(names.len(), all.len());
        let pins = Role::Pins.style();
        for r in all.iter().filter(|r| **r != Role::Pins) {
            assert_ne!(r.style().aci, pins.aci, "{r:?}");
            assert_ne!(r.style().rgb, pins.rgb, "{r:?}");
        }
        // The drawn marks share one colour, not the cut's.
        assert_eq!(
            Role::Registration.style().rgb,
            Role::Orientation.style().rgb
        );
        assert_ne!(Role::Registration.style().rgb, Role::Cut.style().rgb);
        // ACI colours and their RGB values agree (AutoCAD's table).
        for (aci, rgb) in [
            (1, [255, 0, 0]),
            (3, [0, 255, 0]),
            (5, [0, 0, 255]),
            (6, [255, 0, 255]),
            (30, [255, 127, 0]),
        ] {
            for r in all.iter().filter(|r| r.style().aci == aci) {
                assert_eq!(r.style().rgb, rgb, "{r:?}");
            }
        }
    }

    #[test]
    fn tile_rows_past_z_get_two_letters() {
        let name = |row| TileId { row, col: 0 }.name();
        assert_eq!(name(0), "A1");
        assert_eq!(name(25), "Z1");
        assert_eq!(name(26), "AA1");
        assert_eq!(name(27), "AB1");
        assert_eq!(name(26 * 27), "AAA1");
        let names: std::collections::BTreeSet<String> = (0..2000).map(name).collect();
        assert_eq!(names.len(), 2000, "every row its own name");
    }
}

/// One file's worth of work: a side of a sheet.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Job {
    /// Design name.
    pub name: String,
    /// Sheet width and height, mm.
    pub sheet_mm: DVec2,
    /// Which run of the sheet (and so which side faces up).
    pub step: Step,
    /// The flip axis the back is mirrored about.
    pub flip_axis: FlipAxis,
    /// The tile, when the pattern was split over several sheets.
    pub tile: Option<TileId>,
    /// Material thickness, mm (for notes).
    pub thickness_mm: f64,
    /// Layers in run order.
    pub layers: Vec<Layer>,
}

impl Job {
    /// A file-name stem: `name-front`, `name-back-A2`, `name-cut`, ...
    pub fn stem(&self) -> String {
        match self.tile {
            Some(t) => format!("{}-{}-{}", self.name, self.step.as_str(), t.name()),
            None => format!("{}-{}", self.name, self.step.as_str()),
        }
    }

    /// The side of the sheet that faces up.
    pub fn side(&self) -> Side {
        self.step.side()
    }

    /// Apply `f` to every point of every layer (paths and label anchors).
    pub fn map_points(mut self, f: impl Fn(DVec2) -> DVec2) -> Job {
        for layer in &mut self.layers {
            for p in &mut layer.paths {
                for q in &mut p.points {
                    *q = f(*q);
                }
            }
            for l in &mut layer.labels {
                l.at = f(l.at);
            }
        }
        self
    }

    /// Every point of the job's device layers and reference layers.
    pub fn points(&self) -> impl Iterator<Item = DVec2> + '_ {
        self.layers
            .iter()
            .flat_map(|l| l.paths.iter().flat_map(|p| p.points.iter().copied()))
    }
}
