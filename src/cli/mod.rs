//! The commands of the `tuckplot` binary: their arguments (`args`), one module per subcommand
//! with its `run`, and what they share (`common`: exit-2 errors, writing files and output).
//! The library does the work; these read arguments, call it, and report.

pub mod args;
pub mod common;
pub mod export;
pub mod fit;
pub mod guide;
pub mod inspect;
pub mod plot;
pub mod profiles;
pub mod studio;
pub mod testcut;
