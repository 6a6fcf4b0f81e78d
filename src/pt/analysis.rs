//! The whole analysis of one parameter set: roots, regime, ξ, ω_n, stability
//! and the critical-damping interval (seed 000 Eqs. 13–27).
use super::critical::omega_roots;
use super::params::{CharPoly, PtParams};
use super::roots::{solve_cubic, RootKind};
use nalgebra::Complex;

/// Result of [`analyse`]. Units: 1/s for roots and rates, rad/s for
/// frequencies, N·m·s/rad (or N·s/m) for damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PtAnalysis {
    /// κ = K^S/K^P.
    pub kappa: f64,
    /// Monic coefficients of Eq. 13.
    pub poly: CharPoly,
    /// Cardano's Q (1/s²) and R (1/s³), Eq. 14.
    pub q: f64,
    pub r: f64,
    /// Δ = Q³ + R² (1/s⁶), Eqs. 14–15, evaluated as −Π(r_i − r_j)²/108
    /// (identical, free of the cancellation of Q³ + R²; see [`CubicRoots`]).
    ///
    /// [`CubicRoots`]: super::roots::CubicRoots
    pub discriminant: f64,
    /// r1 (real), then r2, r3 (α ± jω with r2.im ≥ 0, or real with r2 ≤ r3).
    pub roots: [Complex<f64>; 3],
    pub kind: RootKind,
    /// The free response oscillates (Δ > 0): a complex pair.
    pub oscillatory: bool,
    /// Eq. 27: every root has a non-positive real part.
    pub stable: bool,
    /// ξ of the quadratic factor λ² + 2ξω_nλ + ω_n² of Eq. 24 (≥ 1 when not
    /// oscillatory).
    pub damping_ratio: f64,
    /// ω_n, rad/s (Eq. 25b).
    pub natural_frequency: f64,
    /// α = Re r2 (1/s), the decay rate of the oscillation (Eq. 26).
    pub decay_rate: f64,
    /// ω = |Im r2| (rad/s), the damped angular frequency (Eq. 26); 0 when not oscillatory.
    pub damped_frequency: f64,
    /// [C_low, C_high] for these M, K^P, K^S; `None` when κ < 8.
    pub critical_damping: Option<(f64, f64)>,
    /// Roots v₋, v₊ of Ω(v), (N·m·s/rad)² (Eq. 16); `None` when κ < 8.
    pub omega_roots: Option<(f64, f64)>,
}

/// Analyses validated parameters (build them with [`PtParams::new`]).
pub fn analyse(p: &PtParams) -> PtAnalysis {
    let poly = p.char_poly();
    let (q, r) = poly.cardano_q_r();
    let cubic = solve_cubic(&poly);
    let [_, r2, r3] = cubic.roots;
    let oscillatory = cubic.kind == RootKind::RealAndComplexPair;
    // Quadratic factor of Eq. 24: 2ξω_n = −(r2 + r3), ω_n² = r2·r3. From the
    // roots rather than Eq. 25 (a2 + r1, a1 + a2·r1 + r1²), which cancel.
    let omega_n2 = (r2 * r3).re;
    let natural_frequency = omega_n2.abs().sqrt();
    let two_xi_wn = -(r2 + r3).re;
    let damping_ratio = if natural_frequency > 0.0 { two_xi_wn / (2.0 * natural_frequency) } else { 0.0 };
    let stable = cubic.roots.iter().all(|z| z.re <= 0.0);
    let omega_roots = omega_roots(p);
    PtAnalysis {
        kappa: p.kappa(),
        poly,
        q,
        r,
        discriminant: cubic.discriminant(),
        roots: cubic.roots,
        kind: cubic.kind,
        oscillatory,
        stable,
        damping_ratio,
        natural_frequency,
        decay_rate: r2.re,
        damped_frequency: if oscillatory { r2.im.abs() } else { 0.0 },
        critical_damping: omega_roots.map(|(lo, hi)| (lo.sqrt(), hi.sqrt())),
        omega_roots,
    }
}

impl PtAnalysis {
    /// r1, the real root of Eq. 23 (1/s).
    pub fn real_root(&self) -> f64 {
        self.roots[0].re
    }
}
