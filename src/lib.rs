//! armstiff: an FMI co-simulation unit of the human arm.
//!
//! Physics modules are plain Rust and know nothing of FMI; the FMI layer is
//! thin and knows no physics (see `../shared/DESIGN.md` and the README).

pub mod dynamics;
pub mod geometry;
pub mod kinematics;
pub mod model;
pub mod muscle;
pub mod osim;
pub mod plot;
pub mod trial;
