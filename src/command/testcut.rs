//! `testcut`: the calibration pattern for tuning a profile on a device, a folder per run.

use super::plot::{PlotOutcome, write};
use super::{CommandError, input, pdf_text_warning};
use crate::plot::{Format, Manifest, PlotOptions};
use std::path::{Path, PathBuf};

/// What to calibrate; [`TestcutRequest::new`] has the defaults.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TestcutRequest {
    /// The material profile (a built-in's name or a file).
    pub profile: String,
    /// The device profile.
    pub device: String,
    /// The formats written, in this order (one asked twice is written once).
    pub formats: Vec<Format>,
    /// Send the nearest force a device has instead of refusing one out of its range.
    pub clamp_forces: bool,
    /// The folder written; `None`: `out/testcut-<material>-<device>`.
    pub out: Option<PathBuf>,
}

impl TestcutRequest {
    /// The default profile and device, every format.
    pub fn new() -> TestcutRequest {
        TestcutRequest {
            profile: crate::plot::DEFAULT_PROFILE.into(),
            device: crate::plot::DEFAULT_DEVICE.into(),
            formats: Format::ALL.to_vec(),
            clamp_forces: false,
            out: None,
        }
    }
}

impl Default for TestcutRequest {
    fn default() -> Self {
        TestcutRequest::new()
    }
}

/// Cut the calibration pattern as `request` says.
pub fn run(request: &TestcutRequest) -> Result<PlotOutcome, CommandError> {
    let material = crate::profile::material(&request.profile).map_err(input)?;
    let device = crate::profile::device(&request.device).map_err(input)?;
    let name = format!("testcut-{}-{}", material.name, device.name);
    let options = PlotOptions {
        sheet_mm: glam::DVec2::splat(crate::testcut::TESTCUT_SHEET_MM),
        clamp_forces: request.clamp_forces,
        ..PlotOptions::new(material, device)
    };
    let formats = super::plot::once_each(&request.formats);
    let remarks = if formats.contains(&Format::Pdf) {
        pdf_text_warning(&name).into_iter().collect()
    } else {
        Vec::new()
    };
    let plan = crate::testcut::testcut_plan(&name, &options).map_err(input)?;
    let files = crate::plot::render(&plan, &name, &formats, &options).map_err(input)?;
    let manifest = Manifest::new(&name, &options, &plan, &files);
    let out = request
        .out
        .clone()
        .unwrap_or_else(|| super::deliver::default_folder(&name));
    let inputs = [Path::new(&request.profile), Path::new(&request.device)];
    write(out, &plan, files, manifest, remarks, &inputs)
}
