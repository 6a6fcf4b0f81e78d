//! Joint stiffness R = rᵀK_M r + Γ and its bounds (seed 001 Eqs. 7, 10–12). The Cartesian
//! stiffness at the markers is in [`super::cartesian`].
//!
//! # Sign conventions (derivation)
//! x (m) are the muscle–tendon lengths, q the generalized coordinates (rad or m). The moment
//! arms are r = −∂x/∂q (m×k, OpenSim's convention: a muscle that shortens as q_j grows has
//! r_mj > 0). Tensions Φ ≥ 0 do virtual work −Φᵀdx = Φᵀ r dq, so the generalized muscle
//! force is τ = rᵀΦ. The restoring joint stiffness is R = −∂τ/∂q:
//!
//! ∂τ_i/∂q_j = Σ_m (∂r_mi/∂q_j) Φ_m + Σ_m r_mi ∂Φ_m/∂q_j,
//! with ∂r_mi/∂q_j = −H_m,ij (H_m = ∂²x_m/∂q∂q) and ∂Φ_m/∂q_j = K_M,m ∂x_m/∂q_j = −K_M,m r_mj
//! (a stretched muscle pulls harder, dΦ/dx = K_M), hence
//!
//! R = rᵀ K_M r + Γ,  Γ = Σ_m Φ_m H_m,  K_M = diag(γ Φ_m / x₀_m)  (seed 001 Eqs. 7, 11, 12).
//!
//! Seed 001 writes B = ∂x/∂q = −r and T = BᵀΦ = −τ: BᵀK_M B = rᵀK_M r and dT/dq = R, the same
//! matrix. R_min and R_max are the same formula with Φ_min and Φ_max, the muscle model at
//! u = 0 and u = 1 (seed 001 §2.3, Fig. 6).
use nalgebra::DMatrix;
use std::fmt;

/// Bad input of the stiffness computations.
#[derive(Clone, Debug, PartialEq)]
pub enum StiffnessError {
    /// A size does not match what the assembler was built for.
    Dimension { what: &'static str, expected: usize, got: usize },
    /// A NaN or infinite entry (index in column-major order for matrices).
    NonFinite { what: &'static str, index: usize, value: f64 },
    /// x₀ must be positive (m).
    NonPositiveLength { muscle: usize, value: f64 },
    /// γ must be finite and positive (dimensionless).
    BadGamma(f64),
    /// Tensions are non-negative (N).
    NegativeForce { what: &'static str, muscle: usize, value: f64 },
    /// W is singular or too ill-conditioned to invert (1-norm condition number; ∞ when a pivot
    /// vanished).
    SingularJacobian { condition: f64, limit: f64 },
}

impl fmt::Display for StiffnessError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StiffnessError::Dimension { what, expected, got } => {
                write!(f, "{what}: expected size {expected}, got {got}")
            }
            StiffnessError::NonFinite { what, index, value } => {
                write!(f, "{what}[{index}] is not finite ({value})")
            }
            StiffnessError::NonPositiveLength { muscle, value } => {
                write!(f, "x0[{muscle}] must be positive, got {value} m")
            }
            StiffnessError::BadGamma(g) => write!(f, "gamma must be finite and positive, got {g}"),
            StiffnessError::NegativeForce { what, muscle, value } => {
                write!(f, "{what}[{muscle}] is negative ({value} N); tensions are >= 0")
            }
            StiffnessError::SingularJacobian { condition, limit } => write!(
                f,
                "marker Jacobian W is singular: 1-norm condition number {condition:e} exceeds {limit:e}"
            ),
        }
    }
}

impl std::error::Error for StiffnessError {}

/// One step's data for [`StiffnessAssembler::assemble`].
#[derive(Clone, Copy, Debug)]
pub struct StiffnessInput<'a> {
    /// Moment arms r = −∂x/∂q (m×k; m revolute, dimensionless prismatic).
    pub moment_arms: &'a DMatrix<f64>,
    /// H_m = ∂²x_m/∂q∂q, m matrices k×k (m/rad² revolute, 1/m prismatic, mixed off-diagonal).
    pub hessians: &'a [DMatrix<f64>],
    /// Estimated tensions Φ (m; N).
    pub phi: &'a [f64],
    /// Tensions at zero excitation Φ_min (m; N).
    pub phi_min: &'a [f64],
    /// Tensions at full excitation Φ_max (m; N).
    pub phi_max: &'a [f64],
    /// x₀ of seed 001 Eq. 7 per muscle (m; > 0).
    pub x0: &'a [f64],
    /// Short-range stiffness factor γ (dimensionless; seed 000 Eq. 29 uses 24.5).
    pub gamma: f64,
}

/// Preallocated assembly of K_M, Γ and R for an estimate and its two bounds.
#[derive(Clone, Debug)]
pub struct StiffnessAssembler {
    m: usize,
    k: usize,
    k_m: [Vec<f64>; 3],
    gamma_mat: [DMatrix<f64>; 3],
    joint: [DMatrix<f64>; 3],
    nonzero: Vec<usize>,
}

pub(super) fn check_vec(what: &'static str, v: &[f64], n: usize) -> Result<(), StiffnessError> {
    if v.len() != n {
        return Err(StiffnessError::Dimension { what, expected: n, got: v.len() });
    }
    if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(StiffnessError::NonFinite { what, index, value });
    }
    Ok(())
}

pub(super) fn check_mat(what: &'static str, a: &DMatrix<f64>, rows: usize, cols: usize) -> Result<(), StiffnessError> {
    if a.nrows() != rows {
        return Err(StiffnessError::Dimension { what, expected: rows, got: a.nrows() });
    }
    if a.ncols() != cols {
        return Err(StiffnessError::Dimension { what, expected: cols, got: a.ncols() });
    }
    if let Some((index, &value)) = a.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(StiffnessError::NonFinite { what, index, value });
    }
    Ok(())
}

/// Which of the three force sets.
const EST: usize = 0;
const MIN: usize = 1;
const MAX: usize = 2;

impl StiffnessAssembler {
    /// Buffers for `m` muscles and `k` coordinates.
    pub fn new(m: usize, k: usize) -> Self {
        let z = || DMatrix::zeros(k, k);
        Self {
            m,
            k,
            k_m: [vec![0.0; m], vec![0.0; m], vec![0.0; m]],
            gamma_mat: [z(), z(), z()],
            joint: [z(), z(), z()],
            nonzero: vec![0; k],
        }
    }

    /// Computes everything for one step; no allocation.
    pub fn assemble(&mut self, inp: &StiffnessInput<'_>) -> Result<(), StiffnessError> {
        let (m, k) = (self.m, self.k);
        check_mat("moment_arms", inp.moment_arms, m, k)?;
        if inp.hessians.len() != m {
            return Err(StiffnessError::Dimension { what: "hessians", expected: m, got: inp.hessians.len() });
        }
        for h in inp.hessians {
            check_mat("hessian", h, k, k)?;
        }
        let sets = [("phi", inp.phi), ("phi_min", inp.phi_min), ("phi_max", inp.phi_max)];
        for (what, v) in sets {
            check_vec(what, v, m)?;
            if let Some((muscle, &value)) = v.iter().enumerate().find(|(_, x)| **x < 0.0) {
                return Err(StiffnessError::NegativeForce { what, muscle, value });
            }
        }
        check_vec("x0", inp.x0, m)?;
        if let Some((muscle, &value)) = inp.x0.iter().enumerate().find(|(_, x)| **x <= 0.0) {
            return Err(StiffnessError::NonPositiveLength { muscle, value });
        }
        if !(inp.gamma.is_finite() && inp.gamma > 0.0) {
            return Err(StiffnessError::BadGamma(inp.gamma));
        }

        for (s, (_, phi)) in sets.iter().enumerate() {
            for i in 0..m {
                self.k_m[s][i] = inp.gamma * phi[i] / inp.x0[i];
            }
        }
        // Γ for the three force sets in one pass over the Hessians.
        let [g0, g1, g2] = &mut self.gamma_mat;
        let (g0, g1, g2) = (g0.as_mut_slice(), g1.as_mut_slice(), g2.as_mut_slice());
        g0.fill(0.0);
        g1.fill(0.0);
        g2.fill(0.0);
        for (i, h) in inp.hessians.iter().enumerate() {
            let (p0, p1, p2) = (inp.phi[i], inp.phi_min[i], inp.phi_max[i]);
            for (n, &hv) in h.as_slice().iter().enumerate() {
                g0[n] += p0 * hv;
                g1[n] += p1 * hv;
                g2[n] += p2 * hv;
            }
        }
        for s in 0..3 {
            self.joint[s].copy_from(&self.gamma_mat[s]);
        }
        // rᵀK_M r = Σ_i K_i r_iᵀ r_i over each muscle's non-zero moment arms (few per muscle).
        let r = inp.moment_arms;
        for i in 0..m {
            let mut nnz = 0;
            for j in 0..k {
                if r[(i, j)] != 0.0 {
                    self.nonzero[nnz] = j;
                    nnz += 1;
                }
            }
            let cols = &self.nonzero[..nnz];
            for (s, joint) in self.joint.iter_mut().enumerate() {
                let km = self.k_m[s][i];
                for &c in cols {
                    let kc = km * r[(i, c)];
                    for &a in cols {
                        joint[(a, c)] += r[(i, a)] * kc;
                    }
                }
            }
        }
        Ok(())
    }

    /// Short-range muscle stiffness K_M = γΦ/x₀ of the estimate (m; N/m).
    pub fn muscle_stiffness(&self) -> &[f64] {
        &self.k_m[EST]
    }
    /// K_M at Φ_min (N/m).
    pub fn muscle_stiffness_min(&self) -> &[f64] {
        &self.k_m[MIN]
    }
    /// K_M at Φ_max (N/m).
    pub fn muscle_stiffness_max(&self) -> &[f64] {
        &self.k_m[MAX]
    }
    /// Γ = Σ Φ_m H_m of the estimate (k×k; N·m/rad for revolute pairs).
    pub fn geometric(&self) -> &DMatrix<f64> {
        &self.gamma_mat[EST]
    }
    /// Γ at Φ_min.
    pub fn geometric_min(&self) -> &DMatrix<f64> {
        &self.gamma_mat[MIN]
    }
    /// Γ at Φ_max.
    pub fn geometric_max(&self) -> &DMatrix<f64> {
        &self.gamma_mat[MAX]
    }
    /// Joint stiffness R of the estimate (k×k; N·m/rad revolute, N/m prismatic, N/rad mixed).
    pub fn joint(&self) -> &DMatrix<f64> {
        &self.joint[EST]
    }
    /// R at Φ_min.
    pub fn joint_min(&self) -> &DMatrix<f64> {
        &self.joint[MIN]
    }
    /// R at Φ_max.
    pub fn joint_max(&self) -> &DMatrix<f64> {
        &self.joint[MAX]
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index loops mirror the formulas they check
mod tests {
    use super::*;
    use crate::estimator::test_rng::TestRng;
    use proptest::prelude::*;

    fn input<'a>(
        r: &'a DMatrix<f64>,
        h: &'a [DMatrix<f64>],
        phi: &'a [f64],
        lo: &'a [f64],
        hi: &'a [f64],
        x0: &'a [f64],
        gamma: f64,
    ) -> StiffnessInput<'a> {
        StiffnessInput { moment_arms: r, hessians: h, phi, phi_min: lo, phi_max: hi, x0, gamma }
    }

    #[test]
    fn one_dof_two_muscles_by_hand() {
        let r = DMatrix::from_column_slice(2, 1, &[0.03, -0.02]);
        let h = [DMatrix::from_element(1, 1, 0.001), DMatrix::from_element(1, 1, -0.002)];
        let (phi, lo, hi, x0) = ([100.0, 50.0], [10.0, 5.0], [1000.0, 500.0], [0.1, 0.2]);
        let mut a = StiffnessAssembler::new(2, 1);
        a.assemble(&input(&r, &h, &phi, &lo, &hi, &x0, 23.4)).expect("assemble");
        // K_M = 23.4·100/0.1 = 23400 and 23.4·50/0.2 = 5850 N/m.
        assert!((a.muscle_stiffness()[0] - 23400.0).abs() < 1e-9);
        assert!((a.muscle_stiffness()[1] - 5850.0).abs() < 1e-9);
        // R = 0.03²·23400 + 0.02²·5850 + 100·0.001 − 50·0.002 = 21.06 + 2.34 + 0.1 − 0.1.
        assert!((a.geometric()[(0, 0)]).abs() < 1e-12);
        assert!((a.joint()[(0, 0)] - 23.4).abs() < 1e-9, "{}", a.joint()[(0, 0)]);
        // Bounds: R scales with Φ when all forces scale by 10 and 0.1.
        assert!((a.joint_max()[(0, 0)] - 234.0).abs() < 1e-9);
        assert!((a.joint_min()[(0, 0)] - 2.34).abs() < 1e-9);
    }

    #[test]
    fn two_dof_two_muscles_by_hand() {
        // Muscle 1 crosses both joints, muscle 2 only the second.
        let r = DMatrix::from_row_slice(2, 2, &[0.02, 0.01, 0.0, -0.03]);
        let h = [
            DMatrix::from_row_slice(2, 2, &[0.001, 0.0005, 0.0005, 0.002]),
            DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, -0.001]),
        ];
        let (phi, x0) = ([200.0, 100.0], [0.1, 0.05]);
        let mut a = StiffnessAssembler::new(2, 2);
        a.assemble(&input(&r, &h, &phi, &phi, &phi, &x0, 20.0)).expect("assemble");
        let (k1, k2) = (20.0 * 200.0 / 0.1, 20.0 * 100.0 / 0.05); // 40000, 40000 N/m
        let expect = [
            [0.02 * 0.02 * k1 + 200.0 * 0.001, 0.02 * 0.01 * k1 + 200.0 * 0.0005],
            [0.01 * 0.02 * k1 + 200.0 * 0.0005, 0.01 * 0.01 * k1 + 0.03 * 0.03 * k2 + 200.0 * 0.002 - 100.0 * 0.001],
        ];
        // 16.2, 8.1 / 8.1, 4 + 36 + 0.4 − 0.1 = 40.3
        for a_ in 0..2 {
            for c in 0..2 {
                assert!((a.joint()[(a_, c)] - expect[a_][c]).abs() < 1e-9, "R[{a_},{c}] = {}", a.joint()[(a_, c)]);
            }
        }
        assert!((a.joint()[(1, 1)] - 40.3).abs() < 1e-9);
    }

    #[test]
    fn joint_stiffness_is_symmetric_when_hessians_are() {
        let mut rng = TestRng::new(7);
        let (m, k) = (39, 15);
        let r = DMatrix::from_fn(m, k, |_, _| rng.uniform(-0.05, 0.05));
        let h: Vec<DMatrix<f64>> = (0..m)
            .map(|_| {
                let a = DMatrix::from_fn(k, k, |_, _| rng.uniform(-0.01, 0.01));
                &a + a.transpose()
            })
            .collect();
        let phi: Vec<f64> = (0..m).map(|_| rng.uniform(0.0, 800.0)).collect();
        let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
        let mut a = StiffnessAssembler::new(m, k);
        a.assemble(&input(&r, &h, &phi, &phi, &phi, &x0, 23.4)).expect("assemble");
        let rr = a.joint();
        let scale = rr.amax();
        for i in 0..k {
            for j in 0..k {
                assert!((rr[(i, j)] - rr[(j, i)]).abs() <= 1e-13 * scale, "R[{i},{j}] {} vs {}", rr[(i, j)], rr[(j, i)]);
            }
        }
    }

    // R_jj = Σ_m c_mj Φ_m with c_mj = γ r_mj²/x₀_m + H_m,jj is linear in Φ; when every c_mj ≥ 0
    // ("H terms small": H_m,jj ≥ −γ r_mj²/x₀_m) it is non-decreasing in each Φ_m, so
    // Φ_min ≤ Φ ≤ Φ_max componentwise gives R_min,jj ≤ R_jj ≤ R_max,jj.
    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn diagonal_between_bounds_when_hessian_terms_are_small(seed in 0u64..u64::MAX) {
            let mut rng = TestRng::new(seed);
            let (m, k) = (8, 4);
            let gamma = 23.4;
            let r = DMatrix::from_fn(m, k, |_, _| rng.uniform(-0.05, 0.05));
            let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
            let h: Vec<DMatrix<f64>> = (0..m)
                .map(|i| {
                    let mut a = DMatrix::from_fn(k, k, |_, _| rng.uniform(-0.01, 0.01));
                    a = &a + a.transpose();
                    for j in 0..k {
                        let floor = -gamma * r[(i, j)] * r[(i, j)] / x0[i];
                        a[(j, j)] = a[(j, j)].max(floor * rng.uniform(0.0, 1.0));
                    }
                    a
                })
                .collect();
            let lo: Vec<f64> = (0..m).map(|_| rng.uniform(0.0, 50.0)).collect();
            let hi: Vec<f64> = lo.iter().map(|l| l + rng.uniform(0.0, 1000.0)).collect();
            let phi: Vec<f64> = (0..m).map(|i| rng.uniform(lo[i], hi[i])).collect();
            let mut a = StiffnessAssembler::new(m, k);
            a.assemble(&input(&r, &h, &phi, &lo, &hi, &x0, gamma)).expect("assemble");
            for j in 0..k {
                let (l, e, u) = (a.joint_min()[(j, j)], a.joint()[(j, j)], a.joint_max()[(j, j)]);
                let tol = 1e-12 * u.abs().max(1.0);
                prop_assert!(l <= e + tol && e <= u + tol, "joint {}: {} {} {}", j, l, e, u);
            }
        }
    }

    #[test]
    fn diagonal_can_leave_bounds_when_a_hessian_term_dominates() {
        // The property above needs H_jj ≥ −γr²/x₀: here γr²/x₀ = 23.4·1e-4/0.1 = 0.0234 < 0.1.
        let r = DMatrix::from_column_slice(1, 1, &[0.01]);
        let h = [DMatrix::from_element(1, 1, -0.1)];
        let mut a = StiffnessAssembler::new(1, 1);
        a.assemble(&input(&r, &h, &[100.0], &[10.0], &[1000.0], &[0.1], 23.4)).expect("assemble");
        assert!(a.joint()[(0, 0)] > a.joint_max()[(0, 0)]);
    }

    /// x_m(q) = L_m − Σ_j ρ_mj sin q_j − ½ Σ_ij β_m,ij q_i q_j, so r_mj = ρ_mj cos q_j + Σ_i β_m,ij q_i
    /// and H_m,ij = δ_ij ρ_mj sin q_j − β_m,ij; tensions Φ_m(x) = Φ_ref,m exp(γ(x_m − L_m)/x₀_m)
    /// have dΦ/dx = γΦ/x₀ = K_M exactly.
    struct Geometry {
        len: Vec<f64>,
        rho: DMatrix<f64>,
        beta: Vec<DMatrix<f64>>,
        phi_ref: Vec<f64>,
        x0: Vec<f64>,
        gamma: f64,
    }

    impl Geometry {
        fn lengths(&self, q: &[f64]) -> Vec<f64> {
            let (m, k) = self.rho.shape();
            (0..m)
                .map(|i| {
                    let mut x = self.len[i];
                    for j in 0..k {
                        x -= self.rho[(i, j)] * q[j].sin();
                        for a in 0..k {
                            x -= 0.5 * self.beta[i][(a, j)] * q[a] * q[j];
                        }
                    }
                    x
                })
                .collect()
        }
        fn moment_arms(&self, q: &[f64]) -> DMatrix<f64> {
            let (m, k) = self.rho.shape();
            DMatrix::from_fn(m, k, |i, j| self.rho[(i, j)] * q[j].cos() + (0..k).map(|a| self.beta[i][(a, j)] * q[a]).sum::<f64>())
        }
        fn hessians(&self, q: &[f64]) -> Vec<DMatrix<f64>> {
            let (m, k) = self.rho.shape();
            (0..m)
                .map(|i| DMatrix::from_fn(k, k, |a, j| -self.beta[i][(a, j)] + if a == j { self.rho[(i, j)] * q[j].sin() } else { 0.0 }))
                .collect()
        }
        fn tensions(&self, q: &[f64]) -> Vec<f64> {
            let x = self.lengths(q);
            (0..x.len()).map(|i| self.phi_ref[i] * (self.gamma * (x[i] - self.len[i]) / self.x0[i]).exp()).collect()
        }
        fn torque(&self, q: &[f64]) -> Vec<f64> {
            let r = self.moment_arms(q);
            let phi = self.tensions(q);
            (0..r.ncols()).map(|j| (0..r.nrows()).map(|i| r[(i, j)] * phi[i]).sum()).collect()
        }
    }

    fn geometry(rng: &mut TestRng, m: usize, k: usize) -> Geometry {
        Geometry {
            len: (0..m).map(|_| rng.uniform(0.1, 0.4)).collect(),
            rho: DMatrix::from_fn(m, k, |_, _| rng.uniform(-0.05, 0.05)),
            beta: (0..m)
                .map(|_| {
                    let a = DMatrix::from_fn(k, k, |_, _| rng.uniform(-0.01, 0.01));
                    &a + a.transpose()
                })
                .collect(),
            phi_ref: (0..m).map(|_| rng.uniform(50.0, 500.0)).collect(),
            x0: (0..m).map(|_| rng.uniform(0.05, 0.3)).collect(),
            gamma: 23.4,
        }
    }

    #[test]
    fn test_geometry_derivatives_match_central_differences() {
        let mut rng = TestRng::new(8);
        let g = geometry(&mut rng, 3, 2);
        let q = [0.3, -0.4];
        let (r, h) = (g.moment_arms(&q), g.hessians(&q));
        let d = 1e-5;
        for j in 0..2 {
            let (mut qp, mut qm) = (q, q);
            qp[j] += d;
            qm[j] -= d;
            let (xp, xm) = (g.lengths(&qp), g.lengths(&qm));
            let (rp, rm) = (g.moment_arms(&qp), g.moment_arms(&qm));
            for i in 0..3 {
                let fd = -(xp[i] - xm[i]) / (2.0 * d);
                assert!((r[(i, j)] - fd).abs() < 1e-9, "r[{i},{j}] {} vs {fd}", r[(i, j)]);
                for a in 0..2 {
                    let fd = -(rp[(i, a)] - rm[(i, a)]) / (2.0 * d);
                    assert!((h[i][(a, j)] - fd).abs() < 1e-8, "H[{i}][{a},{j}] {} vs {fd}", h[i][(a, j)]);
                }
            }
        }
    }

    #[test]
    fn joint_stiffness_equals_minus_central_difference_of_torque() {
        let mut rng = TestRng::new(9);
        let (m, k) = (5, 3);
        for _ in 0..5 {
            let g = geometry(&mut rng, m, k);
            let q: Vec<f64> = (0..k).map(|_| rng.uniform(-0.8, 0.8)).collect();
            let (r, h, phi) = (g.moment_arms(&q), g.hessians(&q), g.tensions(&q));
            let mut a = StiffnessAssembler::new(m, k);
            a.assemble(&input(&r, &h, &phi, &phi, &phi, &g.x0, g.gamma)).expect("assemble");
            let d = 1e-6;
            for j in 0..k {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[j] += d;
                qm[j] -= d;
                let (tp, tm) = (g.torque(&qp), g.torque(&qm));
                for i in 0..k {
                    let fd = -(tp[i] - tm[i]) / (2.0 * d);
                    let exact = a.joint()[(i, j)];
                    assert!((exact - fd).abs() < 1e-5 * a.joint().amax(), "R[{i},{j}] {exact} vs {fd}");
                }
            }
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let r = DMatrix::from_column_slice(2, 1, &[0.03, -0.02]);
        let h = [DMatrix::zeros(1, 1), DMatrix::zeros(1, 1)];
        let ok = [1.0, 1.0];
        let mut a = StiffnessAssembler::new(2, 1);
        assert!(matches!(
            a.assemble(&input(&r, &h, &[f64::NAN, 1.0], &ok, &ok, &ok, 23.4)),
            Err(StiffnessError::NonFinite { what: "phi", index: 0, .. })
        ));
        assert!(matches!(
            a.assemble(&input(&r, &h, &ok, &ok, &ok, &[0.1, 0.0], 23.4)),
            Err(StiffnessError::NonPositiveLength { muscle: 1, .. })
        ));
        assert!(matches!(a.assemble(&input(&r, &h, &ok, &ok, &ok, &ok, -1.0)), Err(StiffnessError::BadGamma(_))));
        assert!(matches!(
            a.assemble(&input(&r, &h, &ok, &[-1.0, 0.0], &ok, &ok, 23.4)),
            Err(StiffnessError::NegativeForce { what: "phi_min", muscle: 0, .. })
        ));
        assert!(matches!(
            a.assemble(&input(&r, &h[..1], &ok, &ok, &ok, &ok, 23.4)),
            Err(StiffnessError::Dimension { what: "hessians", .. })
        ));
        assert!(a.assemble(&input(&r, &h, &ok, &ok, &ok, &ok, 23.4)).is_ok());
    }
}
