//! The transcendentals of the muscle step's hot path.
//!
//! `powf` (which the curves used for every L^β, |z|^ρ and x^n_f) is libm's
//! slowest routine, and `exp_m1`/`ln_1p` are slow general-purpose ones; the
//! curves only need x^y for x > 0, e^x − 1 and ln(1 + x) mostly for small
//! arguments. So: x^y = e^{y ln x} with libm's fast `exp` and `ln` (an inlined
//! table-driven exp and an fdlibm-style ln were both slower than libm's on this
//! machine, measured), and Taylor polynomials for the small-argument ranges of
//! `exp_m1` and `ln_1p`, long enough that their truncation is below 1e-17.
//! Errors (tests below): `exp_m1`, `ln_1p` within 4 ulp of libm; `pow_pos`
//! within ε·(4 + 2|y ln x|) relative (< 2e-14 on the curves' range). That is
//! far below the model's own accuracy (Virtual Muscle's curves fit data to a
//! few per cent); the bank's outputs stay within ~1e-11 relative of the libm
//! evaluation (`curves::tests` pins every curve to its textbook form at 1e-12).

use std::f64::consts::LN_2;

/// eʳ − 1 − r for |r| ≤ ln2/2 + tiny, Taylor to r¹³ (truncation r¹⁴/14! < 5e-18).
#[inline(always)]
fn expm1_poly_tail(r: f64) -> f64 {
    const C: [f64; 12] = [
        1.0 / 2.0,
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 120.0,
        1.0 / 720.0,
        1.0 / 5040.0,
        1.0 / 40320.0,
        1.0 / 362_880.0,
        1.0 / 3_628_800.0,
        1.0 / 39_916_800.0,
        1.0 / 479_001_600.0,
        1.0 / 6_227_020_800.0,
    ];
    // Estrin's scheme: shorter dependency chains than Horner, same terms.
    let r2 = r * r;
    let r4 = r2 * r2;
    let r8 = r4 * r4;
    let p01 = C[0] + r * C[1];
    let p23 = C[2] + r * C[3];
    let p45 = C[4] + r * C[5];
    let p67 = C[6] + r * C[7];
    let p89 = C[8] + r * C[9];
    let p1011 = C[10] + r * C[11];
    let q0 = p01 + r2 * p23;
    let q1 = p45 + r2 * p67;
    let q2 = p89 + r2 * p1011;
    r2 * ((q0 + r4 * q1) + r8 * q2)
}

/// eˣ (libm's: its table-driven routine beat every inlined polynomial tried here).
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    x.exp()
}

/// eˣ − 1, accurate also for small |x|.
#[inline(always)]
pub fn exp_m1(x: f64) -> f64 {
    if x.abs() <= 0.5 * LN_2 {
        x + expm1_poly_tail(x)
    } else {
        // |eˣ − 1| ≥ 0.29·eˣ here, so the subtraction costs at most ~2 ulp.
        exp(x) - 1.0
    }
}

/// ln x (libm's, as `exp`).
#[inline(always)]
pub fn ln(x: f64) -> f64 {
    x.ln()
}

/// ln(1 + x) for x ≥ 0 (the softplus of the passive elements and the tendon).
#[inline(always)]
pub fn ln_1p(x: f64) -> f64 {
    if (0.0..1.0 / 128.0).contains(&x) {
        // Σ (−1)ᵏ⁺¹ xᵏ/k to x⁹: truncation x⁹/10 < 1.1e-20 relative to x.
        const C: [f64; 8] = [-1.0 / 2.0, 1.0 / 3.0, -1.0 / 4.0, 1.0 / 5.0, -1.0 / 6.0, 1.0 / 7.0, -1.0 / 8.0, 1.0 / 9.0];
        let x2 = x * x;
        let x4 = x2 * x2;
        let p = (C[0] + x * C[1]) + x2 * (C[2] + x * C[3]) + x4 * ((C[4] + x * C[5]) + x2 * (C[6] + x * C[7]));
        return x + x2 * p;
    }
    if !(x > -1.0 && x < f64::INFINITY) {
        return x.ln_1p();
    }
    // u = 1 + x rounds; ln u plus the first-order correction for that rounding.
    let u = 1.0 + x;
    ln(u) - ((u - 1.0) - x) / u
}

/// xʸ for x > 0 as e^{y·ln x}: relative error ≤ ε·(4 + 2|y ln x|), below 2e-14
/// for the curves' |y ln x| < 40.
#[inline(always)]
pub fn pow_pos(x: f64, y: f64) -> f64 {
    exp(y * ln(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units of the last place (same-sign finite values).
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert!(a.is_finite() && b.is_finite() && a.signum() == b.signum(), "{a} vs {b}");
        (a.abs().to_bits() as i64 - b.abs().to_bits() as i64).unsigned_abs()
    }

    /// Deterministic points spread over [lo, hi] (a low-discrepancy sequence).
    fn points(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
        let g = 0.618_033_988_749_894_9;
        (0..n).map(move |i| lo + (hi - lo) * ((i as f64 * g) % 1.0))
    }

    #[test]
    fn exp_m1_is_within_4_ulp_of_std() {
        let mut worst = 0;
        for x in points(-40.0, 40.0, 100_000).chain(points(-0.5, 0.5, 100_000)).chain(points(1e-12, 1e-3, 10_000)) {
            worst = worst.max(ulps(exp_m1(x), x.exp_m1()));
            worst = worst.max(ulps(exp_m1(-x), (-x).exp_m1()));
        }
        assert!(worst <= 4, "worst {worst} ulp");
        assert_eq!(exp_m1(0.0), 0.0);
    }

    #[test]
    fn ln_1p_is_within_2_ulp_of_std() {
        let mut worst = 0;
        for x in points(0.0, 1.0, 200_000).chain(points(0.0, 0.01, 100_000)).chain(points(0.0, 1e-12, 1000)) {
            worst = worst.max(ulps(ln_1p(x), x.ln_1p()));
        }
        assert!(worst <= 2, "worst {worst} ulp");
        assert_eq!(ln_1p(0.0), 0.0);
        assert!(ln_1p(f64::NAN).is_nan());
    }

    #[test]
    fn pow_pos_error_grows_only_with_the_exponent_of_the_result() {
        // Bases and exponents of L^β, |z|^ρ and x^n_f: L in (0, 3], |z| down to 1e-12,
        // exponents 1.5…8. Rounding y·ln x costs ε·|y ln x| relative.
        for x in points(1e-12, 3.0, 100_000) {
            for y in [1.55, 1.62, 2.1, 2.12, 2.3, 3.3, 5.0, 7.9] {
                let (a, b) = (pow_pos(x, y), x.powf(y));
                let tol = f64::EPSILON * (4.0 + 2.0 * (y * x.ln()).abs());
                assert!((a - b).abs() <= tol * b, "{x}^{y}: {a} vs {b}");
            }
        }
    }
}
