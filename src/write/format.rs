//! The writer seam: what a format needs from a job, and the registry of formats. A format is
//! one file of this module implementing [`Writer`] and one variant of [`Format`]; the command
//! line's `--format` values, the manifest's `format`, the renderer and the README's table all
//! come from [`Format`].

use super::WriteError;
use crate::job::{Job, Role, Segment};
use crate::profile::Device;
use serde::Serialize;

/// A format a plot writes its jobs in.
pub trait Writer: Sync {
    /// The file name's extension.
    fn extension(&self) -> &'static str;
    /// What the file is and who reads it, in a line (the help and the README).
    fn about(&self) -> &'static str;
    /// The program CI reads every such file back with.
    fn reader(&self) -> &'static str;
    /// The job's files: one, or one per run of layers the device cannot switch between by
    /// itself, each with what is done at the cutter first.
    fn job_files(&self, job: &Job, device: &Device) -> Result<Vec<JobFile>, WriteError>;
    /// The whole crease pattern as one file of this format, where it has one.
    fn pattern_file(&self, _lines: &[Segment], _name: &str) -> Option<Result<Vec<u8>, WriteError>> {
        None
    }
    /// Whether its files are written on one thread, in job order (a library with process-wide
    /// state).
    fn one_thread(&self) -> bool {
        false
    }
    /// Whether its files go to the device as they are, so the sheet must lie in its range.
    fn sent_to_device(&self) -> bool {
        false
    }
}

/// One file of a job.
#[derive(Debug, Clone)]
pub struct JobFile {
    /// Added to the job's stem before the extension (`-1-tool2`), empty for the whole job.
    pub suffix: String,
    /// The file.
    pub bytes: Vec<u8>,
    /// The part of the job it holds (its layers).
    pub part: Job,
    /// What is done at the cutter before it is sent.
    pub before: Before,
    /// What each device layer is sent as (empty where the format sends no force).
    pub forces: Vec<LayerForce>,
}

impl JobFile {
    /// The whole job in one file, nothing to do first.
    pub fn whole(job: &Job, bytes: Vec<u8>) -> JobFile {
        JobFile {
            suffix: String::new(),
            bytes,
            part: job.clone(),
            before: Before::default(),
            forces: Vec::new(),
        }
    }
}

/// What is done at the cutter before a file is sent: the force to dial in (a device without a
/// force command), the tool to put in the one holder (a device without a pen command).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Before {
    /// Force to set on the panel, g.
    pub dial_force_g: Option<f64>,
    /// The tool to put in the holder (`the blade (tool 2)`).
    pub holder_tool: Option<String>,
}

/// The force a device layer sends.
#[derive(Debug, Clone, Serialize)]
pub struct LayerForce {
    /// The layer's role.
    pub layer: Role,
    /// The profile's force, g.
    pub force_g: f64,
    /// What the file sends (`FS26`), or `panel` where the device takes no force command.
    pub sent: String,
}

/// The formats of a plot's jobs: the registry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// DXF (cutting flavour per job, interchange flavour of the whole pattern).
    Dxf,
    /// HPGL per job.
    Hpgl,
    /// PDF per job.
    Pdf,
    /// Cutter SVG per job (hobby cutters' software, Inkscape).
    Svg,
}

impl std::fmt::Display for Format {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

impl Format {
    /// Every format, in the order a plot writes them by default.
    pub const ALL: [Format; 4] = [Format::Dxf, Format::Hpgl, Format::Pdf, Format::Svg];

    /// Its writer.
    pub fn writer(self) -> &'static dyn Writer {
        match self {
            Format::Dxf => &super::dxf::Dxf,
            Format::Hpgl => &super::hpgl::Hpgl,
            Format::Pdf => &super::pdf::Pdf,
            Format::Svg => &super::svg::CutterSvg,
        }
    }

    /// Its name on the command line and in the manifest (`hpgl`).
    pub fn name(self) -> String {
        use clap::ValueEnum;
        self.to_possible_value()
            .map_or_else(String::new, |v| v.get_name().to_string())
    }

    /// The README's table of formats (Markdown): name, extension, what it is, its reader.
    pub fn table() -> String {
        let mut text = String::from("| `--format` | file | what | read back in CI by |\n");
        text.push_str("|---|---|---|---|\n");
        for f in Format::ALL {
            let w = f.writer();
            text.push_str(&format!(
                "| `{}` | `.{}` | {} | {} |\n",
                f.name(),
                w.extension(),
                w.about(),
                w.reader()
            ));
        }
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_formats_name_is_its_extension_and_its_manifest_value() {
        for f in Format::ALL {
            assert_eq!(f.name(), f.writer().extension());
            let json = serde_json::to_string(&f).unwrap();
            assert_eq!(json, format!("\"{}\"", f.name()));
        }
        assert_eq!(Format::Hpgl.name(), "hpgl");
    }

    #[test]
    fn the_readme_lists_every_format_as_the_registry_says() {
        // The README indents the table under its list item.
        let readme: Vec<&str> = include_str!("../../README.md")
            .lines()
            .map(str::trim_start)
            .collect();
        let readme = readme.join("\n");
        let table = Format::table();
        assert!(
            readme.contains(&table),
            "README.md's table of formats is not the registry's; put this in it:\n{table}"
        );
    }
}
