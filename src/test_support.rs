//! Helpers shared by the unit tests: a hand-made job, a strip designed and edited in one call,
//! and one pseudo-random generator, so every test builds them the same way.

use crate::geometry::{Edit, EditMode, ForwardSpec, Strip, apply_edit, forward};
use crate::job::{FlipAxis, Job, Layer, Path, Role, Step, Tool};
use crate::tolerance::Tolerances;
use glam::DVec2;

/// A job built by hand: a front job on a sheet, layers added one by one.
pub struct TestJob {
    job: Job,
}

impl TestJob {
    /// An empty front job called `name` on a `sheet_mm` sheet, 0.5 mm material.
    pub fn new(name: &str, sheet_mm: DVec2) -> TestJob {
        TestJob {
            job: Job {
                name: name.into(),
                sheet_mm,
                step: Step::Front,
                flip_axis: FlipAxis::Vertical,
                tile: None,
                thickness_mm: 0.5,
                layers: Vec::new(),
            },
        }
    }

    /// Material thickness (mm).
    pub fn thickness(mut self, mm: f64) -> TestJob {
        self.job.thickness_mm = mm;
        self
    }

    /// A layer of `role` drawn with `tool`, holding `paths`.
    pub fn layer(self, role: Role, tool: Tool, paths: Vec<Path>) -> TestJob {
        let mut l = Layer::new(role, tool);
        l.paths = paths;
        self.with(l)
    }

    /// A layer as it is.
    pub fn with(mut self, layer: Layer) -> TestJob {
        self.job.layers.push(layer);
        self
    }

    pub fn build(self) -> Job {
        self.job
    }
}

/// A tool on `pen` at `force` grams, 100 mm/s, one pass.
pub fn tool(pen: u32, force: f64) -> Tool {
    Tool {
        pen,
        force,
        speed_mm_s: 100.0,
        passes: 1,
    }
}

/// The tests' generator: the library's one (SplitMix64).
pub use crate::seeded::Rng;

/// The strip of `spec`, then each `(vertex, du, dv)` edit applied in turn (propagate mode).
pub fn edited_strip(spec: &ForwardSpec, edits: &[(usize, f64, f64)], tol: &Tolerances) -> Strip {
    let mut strip = forward(spec, tol).unwrap();
    for &(vertex, du, dv) in edits {
        let edit = Edit {
            vertex,
            du,
            dv,
            mode: EditMode::Propagate,
        };
        strip = apply_edit(&strip, &edit, tol).unwrap().0;
    }
    strip
}
