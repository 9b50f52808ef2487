//! The calibration pattern of `tuckplot testcut`: a force ladder per kind inside a square cut
//! out, planned like any plot (front, back, cut).

use crate::crease::CreaseKind;
use crate::job::{Layer, Role, Segment};
use crate::plot::{Plan, PlotError, PlotOptions, plan_with};
use crate::stage;
use glam::DVec2;

/// Force factors of the testcut's ladder: each kind is scored at these multiples of the
/// profile's force, so one run shows which setting folds cleanly.
pub const LADDER: [f64; 5] = [0.7, 0.85, 1.0, 1.15, 1.3];
const _: () = assert!(LADDER.len() <= crate::job::MAX_RUNGS, "a colour per rung");

/// The testcut's sheet, mm: room for the 110 mm square and the pins.
pub const TESTCUT_SHEET_MM: f64 = 160.0;

/// The hinge test's strip, mm: cut free inside the square, scored across near one end; a weight
/// hung at a lettered distance from the score turns it (the README's way to measure k).
pub const HINGE_STRIP: HingeStrip = HingeStrip {
    x: [-50.0, 50.0],
    y: [-39.0, -28.0],
    score_x: -35.0,
    marks_mm: [20.0, 40.0, 60.0, 80.0],
};

/// The hinge test's strip: where it is cut, where it is scored and where its lever arm is
/// lettered.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HingeStrip {
    /// Its ends, CP frame x, mm.
    pub x: [f64; 2],
    /// Its sides, CP frame y, mm (its width is their difference).
    pub y: [f64; 2],
    /// The score across it, x, mm (the clamped end is to its left).
    pub score_x: f64,
    /// The lever arm's marks, mm from the score.
    pub marks_mm: [f64; 4],
}

impl HingeStrip {
    /// Its width, mm: the hinge length of the test.
    pub fn width(&self) -> f64 {
        self.y[1] - self.y[0]
    }
}

/// The fixed part of the calibration pattern of `tuckplot testcut`, CP frame (mm, centred on
/// 0): a 110 mm square cut out, a crease folded to 180 deg (a double score) and the hinge
/// test's strip (cut free, scored across). The ladders of [`testcut_plan`] go inside the square.
pub fn testcut_segments() -> Vec<Segment> {
    let v = |x: f64, y: f64| DVec2::new(x, y);
    let s = |a: DVec2, b: DVec2, kind: CreaseKind, fold_deg: f64| Segment {
        a,
        b,
        kind,
        fold: fold_deg.to_radians(),
    };
    let c = [
        v(-55.0, -55.0),
        v(55.0, -55.0),
        v(55.0, 55.0),
        v(-55.0, 55.0),
    ];
    let mut out: Vec<Segment> = (0..4)
        .map(|k| s(c[k], c[(k + 1) % 4], CreaseKind::Boundary, 0.0))
        .collect();
    out.push(s(
        v(-30.0, -45.0),
        v(30.0, -45.0),
        CreaseKind::Mountain,
        -180.0,
    ));
    let h = HINGE_STRIP;
    let corner = [
        v(h.x[0], h.y[0]),
        v(h.x[1], h.y[0]),
        v(h.x[1], h.y[1]),
        v(h.x[0], h.y[1]),
    ];
    out.extend((0..4).map(|k| s(corner[k], corner[(k + 1) % 4], CreaseKind::Boundary, 0.0)));
    out.push(s(
        v(h.score_x, h.y[0]),
        v(h.score_x, h.y[1]),
        CreaseKind::Mountain,
        -90.0,
    ));
    out
}

/// The plan of `tuckplot testcut`: [`testcut_segments`] plus, inside the square, a ladder of
/// scores per kind (mountain on the front, valley on the back, light when the profile scores
/// almost flat creases) at the [`LADDER`] multiples of the profile's force, each rung its own
/// layer (its own name and colour in every writer) with its own force, lettered beside it on
/// the front in single strokes with the light tool (`M 180`, g; `V 260 FS31` where the device
/// counts in levels).
pub fn testcut_plan(name: &str, options: &PlotOptions) -> Result<Plan, PlotError> {
    let m = &options.material;
    let rungs_y = [40.0, 28.0, 16.0, 4.0, -8.0];
    let rung = |role: Role, op: &crate::profile::Operation, k: usize, a: DVec2, b: DVec2| {
        let mut tool = stage::split::tool_of(op);
        tool.force = rung_force(op, k);
        let mut l = Layer::new(role, tool);
        l.rung = Some(k);
        l.dash_mm = op.perforation.map(|p| [p.on_mm, p.off_mm]);
        l.paths.push(crate::job::Path::open(vec![a, b]));
        l
    };
    // What the device is sent, where it counts in levels (`V 260 FS31`).
    let force_text = |kind: &str, force: f64| {
        let text = format!("{kind} {}", crate::shown::number(force));
        match sent_level(force, &options.device) {
            Some(sent) => format!("{text} {sent}"),
            None => text,
        }
    };
    let letters =
        |text: &str, at: DVec2| stage::lettering::text_paths(text, at, DVec2::X, LETTER_MM);
    let mut plan = plan_with(&testcut_segments(), name, options, |[front, back, _]| {
        let mut lettering = Layer::new(Role::Registration, stage::split::tool_of(&m.flat));
        for (k, &y) in rungs_y.iter().enumerate() {
            let (a, b) = (DVec2::new(-50.0, y), DVec2::new(-20.0, y));
            let l = rung(Role::Mountain, &m.mountain, k, a, b);
            lettering.paths.extend(letters(
                &force_text("M", l.tool.force),
                DVec2::new(-18.0, y - 1.0),
            ));
            front.layers.push(l);
            let (a, b) = (DVec2::new(5.0, y), DVec2::new(35.0, y));
            let l = rung(Role::Valley, &m.valley, k, a, b);
            lettering.paths.extend(letters(
                &force_text("V", l.tool.force),
                DVec2::new(37.0, y - 1.0),
            ));
            back.layers.push(l);
        }
        if m.flat_creases == crate::profile::FlatCreases::Light {
            for k in 0..LADDER.len() {
                let x = -50.0 + 21.0 * k as f64;
                let (a, b) = (DVec2::new(x, -24.0), DVec2::new(x + 14.0, -24.0));
                let l = rung(Role::Flat, &m.flat, k, a, b);
                lettering.paths.extend(letters(
                    &force_text("L", l.tool.force),
                    DVec2::new(x, -21.5),
                ));
                front.layers.push(l);
            }
        }
        // The hinge strip's lever arm: a tick and its distance from the score at each mark.
        let h = HINGE_STRIP;
        for a in h.marks_mm {
            let x = h.score_x + a;
            lettering.paths.push(crate::job::Path::open(vec![
                DVec2::new(x, h.y[1] - 3.0),
                DVec2::new(x, h.y[1] - 0.5),
            ]));
            lettering.paths.extend(letters(
                &crate::shown::number(a),
                DVec2::new(x - 2.0, h.y[0] + 1.5),
            ));
        }
        lettering
            .paths
            .extend(letters("K", DVec2::new(h.x[0] + 3.0, h.y[0] + 4.5)));
        front.layers.insert(0, lettering);
        let mut labels = Layer::new(Role::Reference, crate::job::Tool::none());
        labels.labels.push(crate::job::Label {
            at: DVec2::new(-30.0, -42.0),
            height: 2.5,
            text: "180 deg: double score".into(),
        });
        front.layers.push(labels);
    })?;
    // The square cut out measures 110 mm: a scale check of its own, so no note.
    plan.notes.clear();
    plan.warnings.extend(alike_rungs(options));
    Ok(plan)
}

/// The height of the forces lettered beside the rungs, mm.
const LETTER_MM: f64 = 2.0;

/// A rung's force as the ladder sets it, g.
fn rung_force(op: &crate::profile::Operation, k: usize) -> f64 {
    (op.force_g * LADDER[k]).round().max(1.0)
}

/// What a rung of `force_g` sends (`FS31`) on a device that counts force in levels; `None`
/// where the file's force is the grams themselves (or set on the panel).
fn sent_level(force_g: f64, device: &crate::profile::Device) -> Option<String> {
    (device.dialect.force_command && device.dialect.grams_per_force_level.is_some())
        .then(|| format!("FS{}", crate::write::hpgl::force_arg(force_g, device)))
}

/// Rungs of one kind that send the same level (a clamped or coarse device): they score alike,
/// so the ladder cannot tell them apart.
fn alike_rungs(options: &PlotOptions) -> Vec<String> {
    let m = &options.material;
    let mut warnings = Vec::new();
    let kinds = [
        ("mountain", &m.mountain),
        ("valley", &m.valley),
        ("flat", &m.flat),
    ];
    for (kind, op) in kinds {
        if kind == "flat" && m.flat_creases != crate::profile::FlatCreases::Light {
            continue;
        }
        let rungs: Vec<(f64, Option<String>)> = (0..LADDER.len())
            .map(|k| rung_force(op, k))
            .map(|f| (f, sent_level(f, &options.device)))
            .collect();
        for (i, (_, sent)) in rungs.iter().enumerate() {
            let Some(sent) = sent else { continue };
            let first = rungs.iter().position(|(_, s)| s.as_ref() == Some(sent));
            if first == Some(i) {
                let same: Vec<String> = rungs
                    .iter()
                    .filter(|(_, s)| s.as_ref() == Some(sent))
                    .map(|(g, _)| format!("{g} g"))
                    .collect();
                if same.len() > 1 {
                    warnings.push(format!(
                        "the {kind} rungs of {} all send {sent} on {}: they score alike",
                        same.join(", "),
                        options.device.name
                    ));
                }
            }
        }
    }
    warnings
}
