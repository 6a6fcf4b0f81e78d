//! Evaluation of an imported model at a pose in the shape of the
//! `armstiff model --json` output: coordinates, marker coordinates y (an .osim
//! model defines none: empty) and muscles with length and moment arms
//! r = −∂L/∂q (OpenSim's sign), by central differences of the OpenSim-faithful
//! path length with h = 1e-4 (rad or m), as the reference tables do.
use super::ir::{MotionType, OsimModel};
use super::path::{moment_arms_fd, muscle_length, PathWorkspace};
use serde_json::{json, Map, Value};

/// Step of the central differences, rad or m.
pub const FD_STEP: f64 = 1e-4;

/// Error of a pose.
#[derive(Debug, Clone, PartialEq)]
pub enum PoseError {
    Syntax(String),
    UnknownCoordinate { name: String, valid: String },
    NotFinite { name: String, value: String },
    OutOfRange { name: String, value: f64, min: f64, max: f64, unit: &'static str },
}

impl std::fmt::Display for PoseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PoseError::Syntax(item) => write!(f, "--pose entry \"{item}\" is not NAME=VALUE"),
            PoseError::UnknownCoordinate { name, valid } => write!(f, "--pose: unknown coordinate \"{name}\"; valid coordinates: {valid}"),
            PoseError::NotFinite { name, value } => write!(f, "--pose: value \"{value}\" of {name} is not a finite number"),
            PoseError::OutOfRange { name, value, min, max, unit } => {
                write!(f, "--pose: {name} = {value}{unit} is outside its range [{min:.4}{unit}, {max:.4}{unit}]")
            }
        }
    }
}

impl std::error::Error for PoseError {}

fn is_rotational(m: &OsimModel, i: usize) -> bool {
    m.coordinates[i].motion == MotionType::Rotational
}

/// Parses `NAME=VALUE,…` (degrees for rotational, metres for translational
/// coordinates) into q (SI), starting from the defaults; values must lie in
/// the coordinate's range.
pub fn parse_pose(m: &OsimModel, pose: &str) -> Result<Vec<f64>, PoseError> {
    let mut q = m.default_q();
    for item in pose.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (name, value) = item.split_once('=').ok_or_else(|| PoseError::Syntax(item.to_string()))?;
        let (name, value) = (name.trim(), value.trim());
        let i = m.coordinate_index(name).ok_or_else(|| PoseError::UnknownCoordinate {
            name: name.to_string(),
            valid: m.coordinates.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", "),
        })?;
        let v: f64 = value.parse().ok().filter(|v: &f64| v.is_finite()).ok_or_else(|| PoseError::NotFinite { name: name.into(), value: value.into() })?;
        let c = &m.coordinates[i];
        let (si, unit, scale) = if is_rotational(m, i) { (v.to_radians(), "°", 180.0 / std::f64::consts::PI) } else { (v, " m", 1.0) };
        if si < c.range[0] || si > c.range[1] {
            return Err(PoseError::OutOfRange { name: name.into(), value: v, min: c.range[0] * scale, max: c.range[1] * scale, unit });
        }
        q[i] = si;
    }
    Ok(q)
}

/// Muscle lengths (m) and moment arms (`arms[m][j]`, m) at q.
pub fn lengths_and_moment_arms(m: &OsimModel, q: &[f64]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let mut ws = PathWorkspace::new();
    let mut lengths = Vec::with_capacity(m.muscles.len());
    let mut arms = Vec::with_capacity(m.muscles.len());
    for i in 0..m.muscles.len() {
        lengths.push(muscle_length(m, i, q, &mut ws).length_m);
        let mut r = vec![0.0; m.coordinates.len()];
        moment_arms_fd(m, i, q, FD_STEP, &mut ws, &mut r);
        arms.push(r);
    }
    (lengths, arms)
}

/// The `armstiff model --json` object for an imported model at q.
pub fn model_json(m: &OsimModel, q: &[f64]) -> Value {
    let coordinates: Vec<Value> = m
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let kind = if is_rotational(m, i) { "revolute" } else { "prismatic" };
            json!({"name": c.name, "kind": kind, "min": c.range[0], "max": c.range[1], "default": c.default_value, "value": q[i]})
        })
        .collect();
    let (lengths, arms) = lengths_and_moment_arms(m, q);
    let muscles: Vec<Value> = m
        .muscles
        .iter()
        .enumerate()
        .map(|(i, mu)| {
            let mut r = Map::new();
            for (j, c) in m.coordinates.iter().enumerate() {
                r.insert(c.name.clone(), json!(arms[i][j]));
            }
            json!({"name": mu.name, "length": lengths[i], "moment_arms": Value::Object(r)})
        })
        .collect();
    json!({"coordinates": coordinates, "y": Vec::<f64>::new(), "muscles": muscles})
}

/// A readable summary: bodies, coordinates, markers, muscles with length and
/// largest moment arm.
pub fn summary(m: &OsimModel, q: &[f64]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "OpenSim model {}: {} bodies, {} coordinates, {} markers, {} muscles", m.name, m.bodies.len(), m.coordinates.len(), m.markers.len(), m.muscles.len());
    for b in &m.bodies {
        let _ = writeln!(s, "  body {:<24} {:8.4} kg", b.name, b.mass_kg);
    }
    for (i, c) in m.coordinates.iter().enumerate() {
        let (k, f, u) = if is_rotational(m, i) { ("revolute", 180.0 / std::f64::consts::PI, "°") } else { ("prismatic", 1.0, " m") };
        let _ = writeln!(s, "  coordinate {:<22} {k:<9} {:9.3}{u} in [{:.3}, {:.3}]", c.name, q[i] * f, c.range[0] * f, c.range[1] * f);
    }
    for mk in &m.markers {
        let _ = writeln!(s, "  marker {}", mk.name);
    }
    let (lengths, arms) = lengths_and_moment_arms(m, q);
    for (i, mu) in m.muscles.iter().enumerate() {
        let (j, r) = arms[i].iter().enumerate().fold((0, 0.0f64), |acc, (j, &r)| if r.abs() > acc.1.abs() { (j, r) } else { acc });
        let _ = writeln!(s, "  muscle {:<20} length {:.4} m, largest moment arm {:+.4} m about {}", mu.name, lengths[i], r, m.coordinates.get(j).map_or("-", |c| c.name.as_str()));
    }
    s
}
