//! Causal estimate of q̇ and q̈ from samples of q, or pass-through of supplied derivatives.
//!
//! # Filter
//! Each coordinate runs a critically damped second-order state-variable filter
//!
//! q̈_f + 2ω q̇_f + ω² q_f = ω² q,  ω = 2π f_c,  i.e. H(s) = Q_f/Q = ω²/(s + ω)²,
//!
//! whose states give the estimates q̇ ≈ q̇_f = sH(s)q and q̈ ≈ q̈_f = s²H(s)q
//! (q̈_f = ω²(q − q_f) − 2ωq̇_f at each sample). All three share the same filter, so they are
//! mutually consistent (q̈_f is the derivative of q̇_f).
//!
//! * Gain |H(j2πf)| = 1/(1 + (f/f_c)²); phase −2 atan(f/f_c).
//! * Group delay τ_g(f) = (2/ω)/(1 + (f/f_c)²); at low frequency τ_g = 2/ω = 1/(π f_c), which is
//!   31.8 ms at the default f_c = 10 Hz.
//! * Order: the filter is of type 2, so after the transient (which decays as
//!   e^{−ωt}(1 + ωt)) the estimates are exact for polynomials up to degree 2: on a ramp
//!   q̇_f = q̇ and q̈_f = 0; on a parabola q̈_f = q̈ and q̇_f(t) = q̇(t − 2/ω) (velocity delayed by
//!   exactly τ_g), q_f = q(t − 2/ω) + q̈/ω².
//!
//! Default f_c = 10 Hz: reaching movements such as the 1.2 s trial of Piovesan & Bortoletto 2020 have their energy
//! below ~3 Hz, where the gain error is under 9 % and at 1 Hz 1 %, while marker noise above
//! 10 Hz is attenuated by 1/(f/f_c)² in q_f (the q̈ estimate's noise gain tends to ω²).
//!
//! # Discretisation (any, varying step h)
//! Between samples the input is taken as the quadratic through the last three samples (the
//! line through the last two right after a reset). For a quadratic input u(τ) the filter has
//! the exact particular solution q_p = u − 2u̇/ω + 3ü/ω², q̇_p = u̇ − 2ü/ω, and the deviation
//! from it evolves by the exact transition matrix
//! e^{Ah} = e^{−ωh} [[1 + ωh, h], [−ω²h, 1 − ωh]]. The update is therefore the exact response of
//! the continuous filter to the piecewise-quadratic interpolant, for any sequence of steps,
//! and exact on parabolic inputs.
use std::fmt;

mod state;

/// Default cut-off frequency f_c (Hz), see the module docs.
pub const DEFAULT_CUTOFF_HZ: f64 = 10.0;

/// Bad input of the differentiator.
#[derive(Clone, Debug, PartialEq)]
pub enum DifferentiatorError {
    /// f_c must be finite and positive (Hz).
    BadCutoff(f64),
    /// The step since the previous sample must be finite and positive (s).
    BadStep(f64),
    /// A slice has the wrong length.
    Dimension {
        /// Name of the input that is wrong.
        what: &'static str,
        /// Length the filters were built for.
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// A NaN or infinite entry.
    NonFinite {
        /// Name of the input that is wrong.
        what: &'static str,
        /// Index of the bad entry (0-based; messages name it 1-based).
        index: usize,
        /// The bad value.
        value: f64,
    },
}

impl fmt::Display for DifferentiatorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DifferentiatorError::BadCutoff(v) => write!(f, "cut-off frequency must be finite and positive, got {v} Hz"),
            DifferentiatorError::BadStep(v) => write!(f, "step since the previous sample must be finite and positive, got {v} s"),
            DifferentiatorError::Dimension { what, expected, got } => {
                write!(f, "{what}: expected size {expected}, got {got}")
            }
            DifferentiatorError::NonFinite { what, index, value } => {
                write!(f, "{what}[{}] is not finite ({value})", index + 1)
            }
        }
    }
}

impl std::error::Error for DifferentiatorError {}

/// Where this step's derivatives come from.
#[derive(Clone, Copy, Debug)]
pub enum DerivativeSource<'a> {
    /// The filter's estimates.
    Filter,
    /// Derivatives supplied by the importer (rad/s and rad/s², or m/s and m/s²); the filter
    /// still runs so that a later step can fall back to it without a transient.
    Supplied {
        /// Generalized velocities, rad/s or m/s.
        qd: &'a [f64],
        /// Generalized accelerations, rad/s² or m/s².
        qdd: &'a [f64],
    },
}

/// Per-coordinate filters with preallocated state.
#[derive(Clone, Debug)]
pub struct Differentiator {
    omega: f64,
    /// Samples taken since `new` or `reset`, up to 3 (the filter needs 2, `predict` 3).
    samples: usize,
    /// The last step and the one before it, s.
    h_prev: f64,
    h_prev2: f64,
    /// The samples before the last, before that, and the last.
    u_prev: Vec<f64>,
    u_prev2: Vec<f64>,
    u_curr: Vec<f64>,
    pos: Vec<f64>,
    vel: Vec<f64>,
    acc: Vec<f64>,
    qd_out: Vec<f64>,
    qdd_out: Vec<f64>,
}

fn check(what: &'static str, v: &[f64], n: usize) -> Result<(), DifferentiatorError> {
    if v.len() != n {
        return Err(DifferentiatorError::Dimension { what, expected: n, got: v.len() });
    }
    if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(DifferentiatorError::NonFinite { what, index, value });
    }
    Ok(())
}

impl Differentiator {
    /// Filters for `n` coordinates with cut-off `cutoff_hz` (Hz).
    pub fn new(n: usize, cutoff_hz: f64) -> Result<Self, DifferentiatorError> {
        if !(cutoff_hz.is_finite() && cutoff_hz > 0.0) {
            return Err(DifferentiatorError::BadCutoff(cutoff_hz));
        }
        let z = || vec![0.0; n];
        Ok(Self {
            omega: 2.0 * std::f64::consts::PI * cutoff_hz,
            samples: 0,
            h_prev: 0.0,
            h_prev2: 0.0,
            u_prev: z(),
            u_prev2: z(),
            u_curr: z(),
            pos: z(),
            vel: z(),
            acc: z(),
            qd_out: z(),
            qdd_out: z(),
        })
    }

    /// Number of coordinates.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True for zero coordinates.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Cut-off frequency f_c (Hz).
    pub fn cutoff_hz(&self) -> f64 {
        self.omega / (2.0 * std::f64::consts::PI)
    }

    /// Low-frequency group delay 2/ω (s) of the filtered estimates.
    pub fn group_delay_s(&self) -> f64 {
        2.0 / self.omega
    }

    /// Forgets all samples; the next sample restarts the filter at rest at that value.
    pub fn reset(&mut self) {
        self.samples = 0;
        for v in [&mut self.pos, &mut self.vel, &mut self.acc, &mut self.qd_out, &mut self.qdd_out] {
            v.fill(0.0);
        }
    }

    /// Takes sample `q` taken `h` seconds after the previous one (`h` is ignored on the first
    /// sample after [`new`](Self::new) or [`reset`](Self::reset)); no allocation.
    pub fn step(&mut self, h: f64, q: &[f64], source: DerivativeSource<'_>) -> Result<(), DifferentiatorError> {
        let n = self.len();
        check("q", q, n)?;
        if self.samples > 0 && !(h.is_finite() && h > 0.0) {
            return Err(DifferentiatorError::BadStep(h));
        }
        if let DerivativeSource::Supplied { qd, qdd } = source {
            check("qd", qd, n)?;
            check("qdd", qdd, n)?;
        }
        let w = self.omega;
        if self.samples == 0 {
            self.pos.copy_from_slice(q);
            self.vel.fill(0.0);
            self.acc.fill(0.0);
        } else {
            let e = (-w * h).exp();
            let (p11, p12, p21, p22) = (e * (1.0 + w * h), e * h, -e * w * w * h, e * (1.0 - w * h));
            for (i, &u1) in q.iter().enumerate() {
                let u0 = self.u_curr[i];
                let d1 = (u1 - u0) / h;
                // u(τ) = u0 + c1 τ + c2 τ² on [0, h].
                let (c1, c2) = if self.samples >= 2 {
                    let d0 = (u0 - self.u_prev[i]) / self.h_prev;
                    let c2 = (d1 - d0) / (h + self.h_prev);
                    (d1 - c2 * h, c2)
                } else {
                    (d1, 0.0)
                };
                let particular = |u: f64, du: f64| (u - 2.0 * du / w + 6.0 * c2 / (w * w), du - 4.0 * c2 / w);
                let (pp0, vp0) = particular(u0, c1);
                let (pp1, vp1) = particular(u1, c1 + 2.0 * c2 * h);
                let (e0, e1) = (self.pos[i] - pp0, self.vel[i] - vp0);
                self.pos[i] = pp1 + p11 * e0 + p12 * e1;
                self.vel[i] = vp1 + p21 * e0 + p22 * e1;
                self.acc[i] = w * w * (u1 - self.pos[i]) - 2.0 * w * self.vel[i];
            }
            self.h_prev2 = self.h_prev;
            self.h_prev = h;
        }
        std::mem::swap(&mut self.u_prev2, &mut self.u_prev);
        std::mem::swap(&mut self.u_prev, &mut self.u_curr);
        self.u_curr.copy_from_slice(q);
        self.samples = (self.samples + 1).min(3);
        match source {
            DerivativeSource::Filter => {
                self.qd_out.copy_from_slice(&self.vel);
                self.qdd_out.copy_from_slice(&self.acc);
            }
            DerivativeSource::Supplied { qd, qdd } => {
                self.qd_out.copy_from_slice(qd);
                self.qdd_out.copy_from_slice(qdd);
            }
        }
        Ok(())
    }

    /// The last three samples extrapolated to `h` (s) after the last by the parabola through
    /// them (Newton's form over uneven steps: q_k + h·(d₁ + c·(h + h₁)) with d₁ the last
    /// difference quotient and c the second divided difference), into `out` (rad or m): where a
    /// smooth motion will be, to O(q⃛h³), the inverse kinematics' start. With two samples, the
    /// line through them (O(q̈h²)); false (and `out` untouched) before two.
    pub fn predict(&self, h: f64, out: &mut [f64]) -> bool {
        if self.samples < 2 || out.len() != self.len() {
            return false;
        }
        let (h1, h2) = (self.h_prev, self.h_prev2);
        for (i, o) in out.iter_mut().enumerate() {
            let (p0, p1) = (self.u_curr[i], self.u_prev[i]);
            let d1 = (p0 - p1) / h1;
            let c = if self.samples >= 3 { (d1 - (p1 - self.u_prev2[i]) / h2) / (h1 + h2) } else { 0.0 };
            *o = p0 + h * (d1 + c * (h + h1));
        }
        true
    }

    /// q̇ of the last step (rad/s or m/s): the filter's or the supplied one.
    pub fn velocity(&self) -> &[f64] {
        &self.qd_out
    }

    /// q̈ of the last step (rad/s² or m/s²): the filter's or the supplied one.
    pub fn acceleration(&self) -> &[f64] {
        &self.qdd_out
    }

    /// The filter's q_f (rad or m), delayed like its derivatives.
    pub fn filtered_position(&self) -> &[f64] {
        &self.pos
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimator::test_rng::TestRng;
    use std::f64::consts::PI;

    /// Runs one coordinate through q(t) on the given step sequence; returns (t, q̇, q̈, q_f).
    fn run(cutoff: f64, steps: &[f64], q: impl Fn(f64) -> f64) -> Vec<(f64, f64, f64, f64)> {
        let mut d = Differentiator::new(1, cutoff).expect("new");
        let mut t = 0.0;
        let mut out = Vec::with_capacity(steps.len() + 1);
        d.step(0.0, &[q(t)], DerivativeSource::Filter).expect("step");
        out.push((t, d.velocity()[0], d.acceleration()[0], d.filtered_position()[0]));
        for &h in steps {
            t += h;
            d.step(h, &[q(t)], DerivativeSource::Filter).expect("step");
            out.push((t, d.velocity()[0], d.acceleration()[0], d.filtered_position()[0]));
        }
        out
    }

    fn varying_steps(rng: &mut TestRng, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| rng.uniform(lo, hi)).collect()
    }

    /// Least-squares fit of y ≈ A sin ωt + B cos ωt; returns (amplitude, phase) of A sin(ωt + φ).
    fn fit_sine(samples: &[(f64, f64)], omega: f64) -> (f64, f64) {
        let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for &(t, y) in samples {
            let (s, c) = (omega * t).sin_cos();
            ss += s * s;
            sc += s * c;
            cc += c * c;
            ys += y * s;
            yc += y * c;
        }
        let det = ss * cc - sc * sc;
        let a = (ys * cc - yc * sc) / det;
        let b = (yc * ss - ys * sc) / det;
        (a.hypot(b), b.atan2(a))
    }

    #[test]
    fn sine_phase_lag_and_gain_match_the_transfer_function() {
        let mut rng = TestRng::new(21);
        for (f, fc) in [(1.0, 10.0), (2.0, 10.0), (5.0, 10.0), (3.0, 6.0)] {
            let w = 2.0 * PI * f;
            for steps in [vec![4e-4; 12000], varying_steps(&mut rng, 12000, 2e-4, 6e-4)] {
                let out = run(fc, &steps, |t| (w * t).sin());
                let x: f64 = f / fc;
                let (gain, lag) = (1.0 / (1.0 + x * x), 2.0 * x.atan());
                // After 1 s the transient is below e^{-63}.
                let vel: Vec<(f64, f64)> = out.iter().filter(|s| s.0 > 1.0).map(|s| (s.0, s.1)).collect();
                let acc: Vec<(f64, f64)> = out.iter().filter(|s| s.0 > 1.0).map(|s| (s.0, s.2)).collect();
                // True q̇ = ω sin(ωt + π/2), q̈ = ω² sin(ωt + π).
                let (a, ph) = fit_sine(&vel, w);
                assert!((a / w - gain).abs() < 1e-5, "f {f}: velocity gain {} vs {gain}", a / w);
                let measured_lag = (PI / 2.0 - ph).rem_euclid(2.0 * PI);
                assert!((measured_lag - lag).abs() < 1e-5, "f {f}: velocity lag {measured_lag} vs {lag}");
                let (a, ph) = fit_sine(&acc, w);
                assert!((a / (w * w) - gain).abs() < 1e-5, "f {f}: acceleration gain {}", a / (w * w));
                let measured_lag = (PI - ph).rem_euclid(2.0 * PI);
                assert!((measured_lag - lag).abs() < 1e-5, "f {f}: acceleration lag {measured_lag} vs {lag}");
            }
        }
        // The stated low-frequency group delay: lag/ω → 2/ω_c.
        let d = Differentiator::new(1, 10.0).expect("new");
        assert!((d.group_delay_s() - 1.0 / (PI * 10.0)).abs() < 1e-15);
    }

    #[test]
    fn exact_on_ramps_after_the_transient_with_varying_steps() {
        let mut rng = TestRng::new(22);
        let steps = varying_steps(&mut rng, 4000, 1e-4, 1e-3);
        let out = run(10.0, &steps, |t| 0.3 - 1.7 * t);
        for s in out.iter().filter(|s| s.0 > 0.5) {
            assert!((s.1 + 1.7).abs() < 1e-9, "t {}: q̇ {}", s.0, s.1);
            assert!(s.2.abs() < 1e-7, "t {}: q̈ {}", s.0, s.2);
        }
    }

    #[test]
    fn exact_on_parabolas_after_the_transient_with_varying_steps() {
        let mut rng = TestRng::new(23);
        let steps = varying_steps(&mut rng, 4000, 1e-4, 1e-3);
        let (a, b, c) = (0.2, 0.8, -3.0);
        let fc = 8.0;
        let tau = 2.0 / (2.0 * PI * fc);
        let out = run(fc, &steps, |t| a + b * t + 0.5 * c * t * t);
        let mut checked = 0;
        for s in out.iter().filter(|s| s.0 > 0.6) {
            assert!((s.2 - c).abs() < 1e-7, "t {}: q̈ {}", s.0, s.2);
            let delayed = b + c * (s.0 - tau);
            assert!((s.1 - delayed).abs() < 1e-8, "t {}: q̇ {} vs q̇(t − τ) {delayed}", s.0, s.1);
            let w = 2.0 * PI * fc;
            let td = s.0 - tau;
            let pos = a + b * td + 0.5 * c * td * td + c / (w * w);
            assert!((s.3 - pos).abs() < 1e-9, "t {}: q_f {} vs {pos}", s.0, s.3);
            checked += 1;
        }
        assert!(checked > 1000);
    }

    #[test]
    fn first_sample_after_reset_restarts_at_rest() {
        let mut d = Differentiator::new(2, 10.0).expect("new");
        for n in 0..50 {
            let t = n as f64 * 1e-3;
            d.step(1e-3, &[t, -2.0 * t], DerivativeSource::Filter).expect("step");
        }
        assert!(d.velocity()[0] > 0.1);
        d.reset();
        d.step(f64::NAN, &[5.0, 6.0], DerivativeSource::Filter).expect("h is ignored on the first sample");
        assert_eq!(d.velocity(), &[0.0, 0.0]);
        assert_eq!(d.acceleration(), &[0.0, 0.0]);
        assert_eq!(d.filtered_position(), &[5.0, 6.0]);
        assert!(matches!(d.step(0.0, &[5.0, 6.0], DerivativeSource::Filter), Err(DifferentiatorError::BadStep(_))));
    }

    #[test]
    fn supplied_derivatives_pass_through_and_the_filter_keeps_running() {
        let mut a = Differentiator::new(1, 10.0).expect("new");
        let mut b = Differentiator::new(1, 10.0).expect("new");
        for n in 0..200 {
            let t = n as f64 * 1e-3;
            let q = [(3.0 * t).sin()];
            a.step(1e-3, &q, DerivativeSource::Filter).expect("step");
            b.step(1e-3, &q, DerivativeSource::Supplied { qd: &[7.0], qdd: &[-8.0] }).expect("step");
            assert_eq!(b.velocity(), &[7.0]);
            assert_eq!(b.acceleration(), &[-8.0]);
        }
        let q = [(3.0f64 * 0.2).sin()];
        a.step(1e-3, &q, DerivativeSource::Filter).expect("step");
        b.step(1e-3, &q, DerivativeSource::Filter).expect("step");
        assert_eq!(a.velocity(), b.velocity());
        assert_eq!(a.acceleration(), b.acceleration());
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        assert!(matches!(Differentiator::new(1, 0.0), Err(DifferentiatorError::BadCutoff(_))));
        assert!(matches!(Differentiator::new(1, f64::NAN), Err(DifferentiatorError::BadCutoff(_))));
        let mut d = Differentiator::new(2, 10.0).expect("new");
        assert!(matches!(
            d.step(1e-3, &[0.0, f64::INFINITY], DerivativeSource::Filter),
            Err(DifferentiatorError::NonFinite { what: "q", index: 1, .. })
        ));
        assert!(matches!(
            d.step(1e-3, &[0.0], DerivativeSource::Filter),
            Err(DifferentiatorError::Dimension { what: "q", expected: 2, got: 1 })
        ));
        assert!(matches!(
            d.step(1e-3, &[0.0, 0.0], DerivativeSource::Supplied { qd: &[0.0, f64::NAN], qdd: &[0.0, 0.0] }),
            Err(DifferentiatorError::NonFinite { what: "qd", index: 1, .. })
        ));
        d.step(1e-3, &[0.0, 0.0], DerivativeSource::Filter).expect("step");
        assert!(matches!(d.step(-1e-3, &[0.0, 0.0], DerivativeSource::Filter), Err(DifferentiatorError::BadStep(_))));
        assert!(DifferentiatorError::BadStep(-1e-3).to_string().contains("-0.001"));
    }

    /// With two samples the prediction is the line through them, exact for a linear motion and
    /// off by ½q̈h(h + h₁) for a parabola; with three, the parabola through them, exact for a
    /// parabola and off by q⃛/6·h(h + h₁)(h + h₁ + h₂) for a cubic, over uneven steps. None
    /// before two samples, after `reset`, or into a slice of the wrong length.
    #[test]
    fn predict_extrapolates_the_line_then_the_parabola_through_the_last_samples() {
        let mut d = Differentiator::new(2, 10.0).expect("new");
        let mut out = [7.0, 7.0];
        assert!(!d.predict(1e-3, &mut out));
        d.step(0.0, &[0.5, -1.0], DerivativeSource::Filter).expect("step");
        assert!(!d.predict(1e-3, &mut out), "one sample has no slope");
        assert_eq!(out, [7.0, 7.0], "untouched without a prediction");
        // q = 0.5 + 2t and −1 − 3t, sampled at t = 2 ms, then predicted for t = 2 ms + 0.5 ms.
        d.step(2e-3, &[0.5 + 2.0 * 2e-3, -1.0 - 3.0 * 2e-3], DerivativeSource::Filter).expect("step");
        assert!(d.predict(0.5e-3, &mut out));
        for (got, want) in out.iter().zip([0.5 + 2.0 * 2.5e-3, -1.0 - 3.0 * 2.5e-3]) {
            assert!((got - want).abs() <= 4.0 * f64::EPSILON, "{got} vs {want}");
        }
        assert!(!d.predict(1e-3, &mut [0.0]), "wrong length");
        d.reset();
        assert!(!d.predict(1e-3, &mut out), "nothing after reset");
        // Samples of q at t = 1, 2 (and 3.5) ms, predicted 1.5 ms (then 0.7 ms) later.
        let sampled = |q: &dyn Fn(f64) -> f64, times: &[f64], h: f64| {
            let mut p = Differentiator::new(1, 10.0).expect("new");
            let mut last = 0.0;
            for &t in times {
                p.step(if last == 0.0 { 0.0 } else { t - last }, &[q(t)], DerivativeSource::Filter).expect("step");
                last = t;
            }
            let mut one = [0.0];
            assert!(p.predict(h, &mut one));
            q(last + h) - one[0]
        };
        let (h, h1, h2) = (1.5e-3, 1e-3, 1e-3);
        let line_error = sampled(&|t| t * t, &[1e-3, 2e-3], h);
        assert!((line_error - h * (h + h1)).abs() < 1e-16, "line, q = t²: error {line_error:e}");
        let parabola_error = sampled(&|t| 0.3 + 2.0 * t - 40.0 * t * t, &[1e-3, 2e-3, 3e-3], h);
        assert!(parabola_error.abs() < 1e-15, "parabola through 3 samples: error {parabola_error:e}");
        let cubic_error = sampled(&|t| 1e4 * t * t * t, &[1e-3, 2e-3, 3e-3], h);
        let want = 1e4 * h * (h + h1) * (h + h1 + h2);
        assert!((cubic_error - want).abs() < 1e-6 * want, "cubic: error {cubic_error:e}, want {want:e}");
        // Uneven steps: samples 1, 1.6 and 3.5 ms, predicted 0.7 ms on.
        let (h, h1, h2) = (0.7e-3, 1.9e-3, 0.6e-3);
        let uneven = sampled(&|t| 1e4 * t * t * t, &[1e-3, 1.6e-3, 3.5e-3], h);
        let want = 1e4 * h * (h + h1) * (h + h1 + h2);
        assert!((uneven - want).abs() < 1e-6 * want, "uneven steps: error {uneven:e}, want {want:e}");
    }
}
