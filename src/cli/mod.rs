//! Subcommands of the `armstiff` binary, one module each.
pub mod muscle;
