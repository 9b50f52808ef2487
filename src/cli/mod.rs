//! The commands of the `tuckplot` binary: the subcommands (`args`), one module per subcommand
//! with its arguments and its `run`, and what they share (`common`: printing what a command
//! did; `error`: the exit-2 error; `values`: what clap does not parse; `stdout`: the standard
//! streams). Each `run` turns its arguments into a request, makes the one library call
//! (`tuckplot::command`), and prints the outcome.

pub mod args;
pub mod common;
pub mod error;
pub mod export;
pub mod fit;
pub mod guide;
pub mod inspect;
pub mod load;
pub mod plot;
pub mod profiles;
pub mod stdout;
pub mod studio;
pub mod testcut;
pub mod values;
