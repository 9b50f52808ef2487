//! The fold path of a design, in the material it is made of: what `export --format fold`, the
//! guide, `inspect` and the studio show of the mechanics core.

use super::{CommandError, input};
use crate::Design;
use crate::mechanics::{FoldPath, MechanicsError, SheetStiffness, fold_path};
use crate::model::Model;
use crate::profile::Material;

/// The material of a design: its profile, else [`crate::plot::DEFAULT_PROFILE`].
pub fn material_of(design: &Design) -> Result<Material, CommandError> {
    let name = design
        .profile()
        .map_err(input)?
        .unwrap_or_else(|| crate::plot::DEFAULT_PROFILE.into());
    crate::profile::material(&name).map_err(input)
}

/// The fold path of a built design in `states` increments; the inner error when the sheet
/// does not settle somewhere on the way.
pub fn path_of(
    design: &Design,
    model: &Model,
    states: usize,
) -> Result<Result<FoldPath, MechanicsError>, CommandError> {
    let material = material_of(design)?;
    Ok(fold_path(
        &model.pattern,
        &SheetStiffness::of(&material),
        states,
    ))
}
