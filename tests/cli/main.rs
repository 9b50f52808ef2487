//! Integration tests: the `tuckplot` binary on every sample and on bad inputs, one file per
//! theme.

mod cutter;
mod errors;
mod fit;
mod gallery;
mod guide_export;
mod hostile;
mod inspect;
mod load;
mod names;
mod output;
mod plot;
mod studio;
mod util;
