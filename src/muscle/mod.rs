//! Virtual-Muscle-type Hill model (Cheng, Brown & Loeb 2000) and its parameters.
pub mod params;
pub use params::MuscleParams;
