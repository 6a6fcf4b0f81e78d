//! Subcommands of the `armstiff` tool, one module each.
pub mod lump;
pub mod muscle;
pub mod pt;
