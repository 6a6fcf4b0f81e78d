//! armstiff: an FMI co-simulation unit of the human arm.
//!
//! Physics modules are plain Rust and know nothing of FMI; the FMI layer is
//! thin and knows no physics (see `../shared/DESIGN.md` and the README).

pub mod muscle;
pub mod plot;
pub mod pt;
pub mod cosim;
pub mod fmi;
pub mod fmu_models;
pub mod pt_joint;
