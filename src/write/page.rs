//! A printed page: what the fold guide prints, a drawing on paper with pictures and a footer,
//! not a job for a cutter. The PDF writer draws pages; a cutter job is drawn as the page of
//! itself ([`Page::of_job`]), so jobs carry nothing only a display needs.

use crate::job::{Job, Label, Layer, Path, Role, Side, TileId};
use glam::DVec2;
use serde::Serialize;

/// A filled polygon or a coloured line of a picture, in page millimetres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Shape {
    /// Its outline.
    pub path: Path,
    /// Fill colour (RGB 0-255) of a closed path.
    pub fill: Option<[u8; 3]>,
    /// Line colour and width (mm).
    pub stroke: Option<([u8; 3], f64)>,
}

/// One page.
#[derive(Debug, Clone, PartialEq)]
pub struct Page {
    /// What the page is called; its PDF layers' names start with it (a job's stem).
    pub name: String,
    /// The paper (a job's sheet), mm.
    pub size_mm: DVec2,
    /// The side of the sheet it shows.
    pub side: Side,
    /// The tile of the pattern it holds, where the pattern is tiled over pages.
    pub tile: Option<TileId>,
    /// The footer line; empty for none.
    pub caption: String,
    /// What is drawn, bottom first.
    pub layers: Vec<PageLayer>,
}

/// A layer of a page: lines in its role's colour, pictures in their own, and text.
#[derive(Debug, Clone, PartialEq)]
pub struct PageLayer {
    /// Its name (the PDF layer is the page's name and this).
    pub name: String,
    /// What it is: its line width and dash.
    pub role: Role,
    /// The colour of its lines and text.
    pub rgb: [u8; 3],
    /// A dash (on, off mm) for its lines, if not its role's.
    pub dash_mm: Option<[f64; 2]>,
    /// Its lines.
    pub paths: Vec<Path>,
    /// Its pictures, drawn over its lines.
    pub shapes: Vec<Shape>,
    /// Its text.
    pub labels: Vec<Label>,
}

impl PageLayer {
    /// An empty layer of `role` in its colour, called `name`.
    pub fn new(role: Role, name: &str) -> PageLayer {
        PageLayer {
            name: name.into(),
            role,
            rgb: role.style().rgb,
            dash_mm: None,
            paths: Vec::new(),
            shapes: Vec::new(),
            labels: Vec::new(),
        }
    }

    /// A job's layer as a page draws it: named by its label or its style.
    pub fn of(layer: &Layer) -> PageLayer {
        let style = layer.style();
        PageLayer {
            name: layer.label.map_or(style.name, str::to_string),
            role: layer.role,
            rgb: style.rgb,
            dash_mm: layer.dash_mm,
            paths: layer.paths.clone(),
            shapes: Vec::new(),
            labels: layer.labels.clone(),
        }
    }
}

impl Page {
    /// A job as a page: its sheet, its layers, and a footer saying what it is and how to print
    /// it (name, side, tile, "1:1, print at 100 %", the sheet's size).
    pub fn of_job(job: &Job) -> Page {
        let caption = format!(
            "{} - {} side{} - 1:1, print at 100 % / actual size - sheet {} x {} mm",
            job.name,
            job.step.as_str(),
            job.tile
                .map(|t| format!(", tile {}", t.name()))
                .unwrap_or_default(),
            job.sheet_mm.x,
            job.sheet_mm.y
        );
        Page {
            name: job.stem(),
            size_mm: job.sheet_mm,
            side: job.side(),
            tile: job.tile,
            caption,
            layers: job.layers.iter().map(PageLayer::of).collect(),
        }
    }

    /// Every point drawn (lines and pictures).
    pub fn points(&self) -> impl Iterator<Item = DVec2> + '_ {
        self.layers.iter().flat_map(|l| {
            l.paths
                .iter()
                .chain(l.shapes.iter().map(|s| &s.path))
                .flat_map(|p| p.points.iter().copied())
                .chain(l.labels.iter().map(|t| t.at))
        })
    }
}
