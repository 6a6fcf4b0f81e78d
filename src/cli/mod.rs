//! Subcommands of the `armstiff` binary: one module per subcommand, each with
//! its clap args struct and `run()`.
pub mod emg;
pub mod estimate;
pub mod export_osim;
pub mod fit_lengths;
pub mod import_osim;
pub mod lump;
pub mod model;
pub mod muscle;
pub mod prepare;
pub mod pt;
pub mod scale;
pub mod strength;
pub mod trial;
pub mod validate_moment_arms;
