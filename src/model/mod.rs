//! The musculoskeletal model: file format, validation, and the compiled,
//! index-based [`Model`] that kinematics, muscle paths and dynamics run on.
pub mod format;
