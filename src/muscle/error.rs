//! Typed errors of the muscle model; every variant names what was wrong and its value.
use std::fmt;

#[derive(Clone, Debug, PartialEq)]
pub enum MuscleError {
    /// A parameter of a muscle is NaN, infinite or outside its range.
    InvalidParameter { muscle: String, parameter: &'static str, value: f64, expected: &'static str },
    /// An option of the bank is NaN, infinite or outside its range.
    InvalidOption { option: &'static str, value: f64, expected: &'static str },
    /// A per-step input is NaN or infinite.
    NonFiniteInput { muscle: String, input: &'static str, value: f64 },
    /// A per-step input is finite but outside its physical range.
    InputOutOfRange { muscle: String, input: &'static str, value: f64, expected: &'static str },
    /// The step size is not a finite positive number of seconds.
    InvalidStep { h: f64 },
    /// An input slice does not have one entry per muscle.
    LengthMismatch { input: &'static str, expected: usize, got: usize },
    /// No force equilibrium exists at this path length (the fascicle would have
    /// to be shorter than the model allows).
    NoEquilibrium { muscle: String, path_length_m: f64 },
    /// The integrated state left the range where the Virtual Muscle curves are defined.
    StateOutOfRange { muscle: String, state: &'static str, value: f64, limit: f64 },
    /// A muscle name that the model does not have.
    UnknownMuscle { name: String, known: Vec<String> },
}

impl fmt::Display for MuscleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MuscleError::InvalidParameter { muscle, parameter, value, expected } => {
                write!(f, "muscle '{muscle}': parameter {parameter} = {value} is invalid (expected {expected})")
            }
            MuscleError::InvalidOption { option, value, expected } => {
                write!(f, "muscle option {option} = {value} is invalid (expected {expected})")
            }
            MuscleError::NonFiniteInput { muscle, input, value } => {
                write!(f, "muscle '{muscle}': input {input} is not finite ({value})")
            }
            MuscleError::InputOutOfRange { muscle, input, value, expected } => {
                write!(f, "muscle '{muscle}': input {input} = {value} is out of range (expected {expected})")
            }
            MuscleError::InvalidStep { h } => write!(f, "step size h = {h} s is invalid (expected finite and > 0)"),
            MuscleError::LengthMismatch { input, expected, got } => {
                write!(f, "input {input} has {got} entries, expected one per muscle ({expected})")
            }
            MuscleError::NoEquilibrium { muscle, path_length_m } => write!(
                f,
                "muscle '{muscle}': no force equilibrium at path length {path_length_m} m (too short for its tendon)"
            ),
            MuscleError::StateOutOfRange { muscle, state, value, limit } => write!(
                f,
                "muscle '{muscle}': state {state} = {value} left the model's range (limit {limit})"
            ),
            MuscleError::UnknownMuscle { name, known } => {
                write!(f, "unknown muscle '{name}'; known muscles: {}", known.join(", "))
            }
        }
    }
}

impl std::error::Error for MuscleError {}
