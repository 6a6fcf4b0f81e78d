//! One muscle run on its own (the `armstiff muscle` command): from rest, at a
//! path length changing at constant velocity, under constant excitation.
use serde::Serialize;

use super::bank::{MuscleBank, MuscleOptions, StepReport};
use super::error::MuscleError;
use super::params::MuscleParams;

/// Final values of a single-muscle run (SI units).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct UnitResult {
    /// Φ_emg, N.
    pub force: f64,
    /// Φ at u = 0, N.
    pub force_min: f64,
    /// Φ at u = 1, N.
    pub force_max: f64,
    /// φ₀, N.
    pub phi0: f64,
    /// Fascicle length at the input excitation, m.
    pub fascicle_length: f64,
    /// K_M = γΦ/x₀, N/m.
    pub k_m: f64,
    /// Tendon stiffness, N/m.
    pub k_s: f64,
    /// Fibre stiffness along the path, N/m.
    pub k_p: f64,
    /// Fibre damping, N·s/m.
    pub c_p: f64,
    /// K^S/K^P.
    pub kappa: f64,
    /// Whether the linearised unit oscillates.
    pub oscillatory: bool,
    /// Final path length, m.
    pub mtu_length: f64,
    /// Number of outer steps taken.
    pub steps: usize,
    /// Whether the excitation had to be clamped to [0, 1].
    pub excitation_clamped: bool,
}

/// Runs muscle `name` from rest for `duration_s` (s) in steps of `h` (s), its
/// path length `length_m` (m) at t = 0 changing at `velocity_m_s` (m/s), under
/// constant `excitation`. `options.steady_initial_activation` is ignored: the
/// run starts at rest (no firing) at force equilibrium.
#[allow(clippy::too_many_arguments)]
pub fn simulate_unit(
    name: &str,
    params: &MuscleParams,
    options: &MuscleOptions,
    length_m: f64,
    velocity_m_s: f64,
    excitation: f64,
    duration_s: f64,
    h: f64,
) -> Result<UnitResult, MuscleError> {
    let bad = |input: &'static str, value: f64, expected: &'static str| MuscleError::InputOutOfRange {
        muscle: name.to_string(),
        input,
        value,
        expected,
    };
    if !(duration_s.is_finite() && duration_s >= 0.0) {
        return Err(bad("duration (s)", duration_s, "finite and >= 0"));
    }
    if !(length_m.is_finite() && velocity_m_s.is_finite()) {
        return Err(MuscleError::NonFiniteInput {
            muscle: name.to_string(),
            input: if length_m.is_finite() { "path velocity (m/s)" } else { "path length (m)" },
            value: if length_m.is_finite() { velocity_m_s } else { length_m },
        });
    }
    let end_length = length_m + velocity_m_s * duration_s;
    if end_length <= 0.0 {
        return Err(bad("final path length L + V·T (m)", end_length, "> 0 m"));
    }
    let opts = MuscleOptions { steady_initial_activation: false, ..options.clone() };
    let mut bank = MuscleBank::new_named(&[(name, params)], opts)?;
    let mut report: StepReport = bank.step(&[length_m], &[velocity_m_s], &[excitation], h)?;
    let steps = (duration_s / h).ceil() as usize;
    let mut clamped = report.clamped_excitations > 0;
    let mut x = length_m;
    for j in 1..=steps {
        let t = (j as f64 * h).min(duration_s);
        let dt = t - (j - 1) as f64 * h;
        x = length_m + velocity_m_s * t;
        report = bank.step(&[x], &[velocity_m_s], &[excitation], dt.max(f64::MIN_POSITIVE))?;
        clamped |= report.clamped_excitations > 0;
    }
    Ok(UnitResult {
        force: bank.force()[0],
        force_min: bank.force_min()[0],
        force_max: bank.force_max()[0],
        phi0: params.phi0_n,
        fascicle_length: bank.fascicle_length()[0],
        k_m: bank.k_m()[0],
        k_s: bank.k_s()[0],
        k_p: bank.k_p()[0],
        c_p: bank.c_p()[0],
        kappa: bank.kappa()[0],
        oscillatory: bank.oscillatory(0),
        mtu_length: x,
        steps,
        excitation_clamped: clamped,
    })
}
