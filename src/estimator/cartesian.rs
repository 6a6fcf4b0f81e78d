//! Cartesian stiffness at the markers by the conservative congruence transformation
//! (Chen & Kao 2000, cited in seed 001 §2.1).
//!
//! y = f(q) are the marker coordinates, W = ∂y/∂q (square in seed 001's model, §2.4) and F the
//! generalized force the environment applies to the arm at y (the FMU's `F_ext`, entering the
//! inverse dynamics as T = … − WᵀF). In static equilibrium the muscles hold −WᵀF, so
//! R = ∂(WᵀF)/∂q with dF = K_y dy the force needed to deflect the markers by dy:
//! R = Wᵀ K_y W + Σ_i F_i ∂²y_i/∂q∂q (the geometric term K_g of Chen & Kao 2000), and therefore
//! K_y = W⁻ᵀ (R − Σ_i F_i ∂²y_i/∂q∂q) W⁻¹.
use crate::kinematics::linalg::one_norm;
use super::stiffness::{check_mat, check_vec, StiffnessError};
use nalgebra::DMatrix;

/// Default limit on the 1-norm condition number of W above which it counts as singular.
pub const DEFAULT_MAX_CONDITION: f64 = 1e12;

/// Preallocated K_y = W⁻ᵀ (R − Σ_i F_i ∂²y_i/∂q²) W⁻¹ for k coordinates and k marker coordinates.
#[derive(Clone, Debug)]
pub struct CartesianStiffness {
    k: usize,
    max_condition: f64,
    lu: DMatrix<f64>,
    perm: Vec<usize>,
    w_inv: DMatrix<f64>,
    /// (W⁻¹)ᵀ, for the second product of the congruence.
    w_inv_t: DMatrix<f64>,
    reduced: DMatrix<f64>,
    tmp: DMatrix<f64>,
    k_y: DMatrix<f64>,
    condition: f64,
}

/// One step's data for [`CartesianStiffness::compute`].
#[derive(Clone, Copy, Debug)]
pub struct CartesianInput<'a> {
    /// Joint stiffness R (k×k).
    pub joint_stiffness: &'a DMatrix<f64>,
    /// W = ∂y/∂q (k×k).
    pub jacobian: &'a DMatrix<f64>,
    /// ∂²y_i/∂q∂q, k matrices k×k (read only where `external_force` is non-zero).
    pub marker_hessians: &'a [DMatrix<f64>],
    /// Generalized force of the environment on the arm at y (k; N, or N·m for rotations).
    pub external_force: &'a [f64],
}

impl CartesianStiffness {
    /// Buffers for k coordinates, with the default condition-number limit.
    pub fn new(k: usize) -> Self {
        Self::with_max_condition(k, DEFAULT_MAX_CONDITION)
    }

    /// Buffers for k coordinates; W counts as singular when cond₁(W) exceeds `max_condition`.
    pub fn with_max_condition(k: usize, max_condition: f64) -> Self {
        let z = || DMatrix::zeros(k, k);
        Self {
            k,
            max_condition,
            lu: z(),
            perm: (0..k).collect(),
            w_inv: z(),
            w_inv_t: z(),
            reduced: z(),
            tmp: z(),
            k_y: z(),
            condition: f64::NAN,
        }
    }

    /// Computes K_y; no allocation.
    pub fn compute(&mut self, inp: &CartesianInput<'_>) -> Result<&DMatrix<f64>, StiffnessError> {
        let k = self.k;
        check_mat("joint_stiffness", inp.joint_stiffness, k, k)?;
        check_mat("jacobian", inp.jacobian, k, k)?;
        if inp.marker_hessians.len() != k {
            return Err(StiffnessError::Dimension {
                what: "marker_hessians",
                expected: k,
                got: inp.marker_hessians.len(),
            });
        }
        check_vec("external_force", inp.external_force, k)?;
        // Only the Hessians of loaded marker coordinates enter K_y: the others are not read
        // (the estimator skips computing them when F_ext = 0).
        for (h, &f) in inp.marker_hessians.iter().zip(inp.external_force) {
            if f != 0.0 {
                check_mat("marker_hessian", h, k, k)?;
            }
        }

        self.invert(inp.jacobian)?;

        // k × k both (checked above).
        self.reduced.as_mut_slice().copy_from_slice(inp.joint_stiffness.as_slice());
        for (h, &f) in inp.marker_hessians.iter().zip(inp.external_force) {
            if f != 0.0 {
                for (a, b) in self.reduced.as_mut_slice().iter_mut().zip(h.as_slice()) {
                    *a -= f * b;
                }
            }
        }
        // Plain loops: nalgebra's dense products go through matrixmultiply, which allocates
        // packing buffers. Column-major slices: column c of X is x[c·k..(c+1)·k].
        let (red, inv) = (self.reduced.as_slice(), self.w_inv.as_slice());
        let tmp = self.tmp.as_mut_slice();
        tmp.fill(0.0);
        // tmp[:, c] = Σ_b reduced[:, b] · W⁻¹[b, c]
        accumulate_product(red, inv, tmp, k);
        // K_y[a, c] = Σ_b W⁻¹[b, a] tmp[b, c], as a sum of columns of W⁻ᵀ (contiguous axpys over
        // a that vectorise, instead of k² serial dot products), each entry from −0.0 and over b
        // ascending: bit for bit the `Iterator::sum` of the products.
        let inv_t = self.w_inv_t.as_mut_slice();
        for a in 0..k {
            for b in 0..k {
                inv_t[b * k + a] = inv[a * k + b];
            }
        }
        let tmp = self.tmp.as_slice();
        let ky = self.k_y.as_mut_slice();
        ky.fill(-0.0);
        accumulate_product(inv_t, tmp, ky, k);
        Ok(&self.k_y)
    }

    /// K_y of the last successful [`compute`](Self::compute) (N/m for positions).
    pub fn stiffness(&self) -> &DMatrix<f64> {
        &self.k_y
    }

    /// cond₁(W) of the last call (∞ when W had a zero pivot).
    pub fn condition(&self) -> f64 {
        self.condition
    }

    /// W⁻¹ by LU with partial pivoting in the preallocated buffers, and cond₁(W) = ‖W‖₁‖W⁻¹‖₁.
    fn invert(&mut self, w: &DMatrix<f64>) -> Result<(), StiffnessError> {
        let k = self.k;
        let limit = self.max_condition;
        self.lu.as_mut_slice().copy_from_slice(w.as_slice());
        for (i, p) in self.perm.iter_mut().enumerate() {
            *p = i;
        }
        let norm_w = one_norm(w.as_slice(), k);
        let lu = &mut self.lu;
        for c in 0..k {
            let (mut piv, mut best) = (c, lu[(c, c)].abs());
            for rr in c + 1..k {
                if lu[(rr, c)].abs() > best {
                    best = lu[(rr, c)].abs();
                    piv = rr;
                }
            }
            if best == 0.0 {
                self.condition = f64::INFINITY;
                return Err(StiffnessError::SingularJacobian { condition: f64::INFINITY, limit });
            }
            if piv != c {
                lu.swap_rows(piv, c);
                self.perm.swap(piv, c);
            }
            let d = lu[(c, c)];
            let ls = lu.as_mut_slice();
            for x in &mut ls[c * k + c + 1..(c + 1) * k] {
                *x /= d;
            }
            // Column-wise update (contiguous in column-major storage).
            let (head, tail) = ls.split_at_mut((c + 1) * k);
            let pivot_col = &head[c * k + c + 1..(c + 1) * k];
            for col in tail.chunks_exact_mut(k) {
                let v = col[c];
                for (x, f) in col[c + 1..].iter_mut().zip(pivot_col) {
                    *x -= f * v;
                }
            }
        }
        // Column e of W⁻¹ solves L U x = P e, by column-oriented substitution: each step is an
        // axpy with a contiguous column of L or U (column-major), not a strided row dot. Step j
        // is taken for every column e before step j + 1: the k substitutions (each with its
        // divisions by U_jj on its dependency chain) then overlap instead of running one after
        // another, with each column's operations unchanged.
        let lu_s = self.lu.as_slice();
        let inv = self.w_inv.as_mut_slice();
        for (e, x) in inv.chunks_exact_mut(k.max(1)).enumerate() {
            for (i, xi) in x.iter_mut().enumerate() {
                *xi = if self.perm[i] == e { 1.0 } else { 0.0 };
            }
        }
        for j in 0..k {
            let col = &lu_s[j * k..(j + 1) * k];
            for x in inv.chunks_exact_mut(k.max(1)) {
                let xj = x[j];
                if xj != 0.0 {
                    for (xi, l) in x[j + 1..].iter_mut().zip(&col[j + 1..]) {
                        *xi -= l * xj;
                    }
                }
            }
        }
        for j in (0..k).rev() {
            let col = &lu_s[j * k..(j + 1) * k];
            for x in inv.chunks_exact_mut(k.max(1)) {
                x[j] /= col[j];
                let xj = x[j];
                for (xi, u) in x[..j].iter_mut().zip(&col[..j]) {
                    *xi -= u * xj;
                }
            }
        }
        let norm_inv = one_norm(self.w_inv.as_slice(), k);
        let cond = norm_w * norm_inv;
        self.condition = if cond.is_finite() { cond } else { f64::INFINITY };
        // condition is never NaN here (non-finite values became ∞ above).
        if self.condition > limit {
            return Err(StiffnessError::SingularJacobian { condition: self.condition, limit });
        }
        Ok(())
    }
}

/// out += A·B for column-major k×k slices, column by column: out[:, c] += A[:, b]·B[b, c] for b
/// ascending (each entry's terms in that order). For the default arm's k = 15 with fixed-size
/// columns, which unrolls each axpy (the same operations without the loop overheads of
/// 15-element slices).
fn accumulate_product(a: &[f64], b: &[f64], out: &mut [f64], k: usize) {
    if k == 15 {
        return accumulate_product_fixed::<15>(a, b, out);
    }
    for c in 0..k {
        let out = &mut out[c * k..(c + 1) * k];
        for bb in 0..k {
            let f = b[c * k + bb];
            for (o, x) in out.iter_mut().zip(&a[bb * k..(bb + 1) * k]) {
                *o += x * f;
            }
        }
    }
}

fn accumulate_product_fixed<const K: usize>(a: &[f64], b: &[f64], out: &mut [f64]) {
    let (a_cols, _) = a.as_chunks::<K>();
    let (b_cols, _) = b.as_chunks::<K>();
    let (out_cols, _) = out.as_chunks_mut::<K>();
    for (out_c, b_c) in out_cols.iter_mut().zip(b_cols) {
        for (a_col, &f) in a_cols.iter().zip(b_c) {
            for i in 0..K {
                out_c[i] += a_col[i] * f;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Planar two-link arm: y = (l₁cos q₁ + l₂cos(q₁+q₂), l₁sin q₁ + l₂sin(q₁+q₂)) (m).
    fn two_link(q: &[f64]) -> ([f64; 2], DMatrix<f64>, Vec<DMatrix<f64>>) {
        let (l1, l2) = (0.3, 0.35);
        let (s1, c1, s12, c12) = (q[0].sin(), q[0].cos(), (q[0] + q[1]).sin(), (q[0] + q[1]).cos());
        let y = [l1 * c1 + l2 * c12, l1 * s1 + l2 * s12];
        let w = DMatrix::from_row_slice(2, 2, &[-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12]);
        let hx = DMatrix::from_row_slice(2, 2, &[-l1 * c1 - l2 * c12, -l2 * c12, -l2 * c12, -l2 * c12]);
        let hy = DMatrix::from_row_slice(2, 2, &[-l1 * s1 - l2 * s12, -l2 * s12, -l2 * s12, -l2 * s12]);
        (y, w, vec![hx, hy])
    }

    #[test]
    fn cartesian_stiffness_inverts_the_congruence_of_a_loaded_spring() {
        let q0 = [0.4, 1.1];
        let k_y = DMatrix::from_row_slice(2, 2, &[800.0, 150.0, 150.0, 400.0]);
        let f0 = [12.0, -30.0];
        let (y0, w0, h0) = two_link(&q0);
        // External load F(y) = F0 + K_y (y − y0); R = ∂(WᵀF)/∂q by central differences.
        let load = |q: &[f64]| -> Vec<f64> {
            let (y, w, _) = two_link(q);
            let f = [
                f0[0] + k_y[(0, 0)] * (y[0] - y0[0]) + k_y[(0, 1)] * (y[1] - y0[1]),
                f0[1] + k_y[(1, 0)] * (y[0] - y0[0]) + k_y[(1, 1)] * (y[1] - y0[1]),
            ];
            (0..2).map(|j| w[(0, j)] * f[0] + w[(1, j)] * f[1]).collect()
        };
        let d = 1e-6;
        let mut r = DMatrix::zeros(2, 2);
        for j in 0..2 {
            let (mut qp, mut qm) = (q0, q0);
            qp[j] += d;
            qm[j] -= d;
            let (tp, tm) = (load(&qp), load(&qm));
            for i in 0..2 {
                r[(i, j)] = (tp[i] - tm[i]) / (2.0 * d);
            }
        }
        let mut c = CartesianStiffness::new(2);
        let got = c
            .compute(&CartesianInput { joint_stiffness: &r, jacobian: &w0, marker_hessians: &h0, external_force: &f0 })
            .expect("compute")
            .clone();
        for i in 0..2 {
            for j in 0..2 {
                assert!((got[(i, j)] - k_y[(i, j)]).abs() < 1e-4 * 800.0, "K_y[{i},{j}] {} vs {}", got[(i, j)], k_y[(i, j)]);
            }
        }
        // Without the load term the result is wrong by W⁻ᵀ(ΣF_i H_i)W⁻¹, so the term matters.
        let zero = [0.0, 0.0];
        let plain = c
            .compute(&CartesianInput { joint_stiffness: &r, jacobian: &w0, marker_hessians: &h0, external_force: &zero })
            .expect("compute")
            .clone();
        assert!((plain - &k_y).amax() > 1.0);
        assert!(c.condition() > 1.0 && c.condition().is_finite());
    }

    #[test]
    fn marker_hessians_are_read_only_where_a_force_acts() {
        let q0 = [0.4, 1.1];
        let (_, w, h) = two_link(&q0);
        let r = DMatrix::from_row_slice(2, 2, &[30.0, 5.0, 5.0, 12.0]);
        let mut h_nan = h.clone();
        h_nan[1][(0, 1)] = f64::NAN;
        let mut c = CartesianStiffness::new(2);
        let clean = c
            .compute(&CartesianInput { joint_stiffness: &r, jacobian: &w, marker_hessians: &h, external_force: &[3.0, 0.0] })
            .expect("compute")
            .clone();
        // y[1] carries no force: its Hessian is not read, the result is the same.
        let unread = c
            .compute(&CartesianInput { joint_stiffness: &r, jacobian: &w, marker_hessians: &h_nan, external_force: &[3.0, 0.0] })
            .expect("compute")
            .clone();
        assert_eq!(clean, unread);
        assert!(matches!(
            c.compute(&CartesianInput { joint_stiffness: &r, jacobian: &w, marker_hessians: &h_nan, external_force: &[3.0, -1.0] }),
            Err(StiffnessError::NonFinite { what: "marker_hessian", index: 2, .. })
        ));
    }

    #[test]
    fn singular_jacobian_is_an_error_naming_the_condition_number() {
        // Straight arm (q₂ = 0): the two columns of W are parallel.
        let (_, w, h) = two_link(&[0.3, 0.0]);
        let r = DMatrix::identity(2, 2);
        let mut c = CartesianStiffness::new(2);
        let err = c
            .compute(&CartesianInput { joint_stiffness: &r, jacobian: &w, marker_hessians: &h, external_force: &[0.0, 0.0] })
            .unwrap_err();
        match err {
            StiffnessError::SingularJacobian { condition, .. } => assert!(condition > 1e12, "{condition}"),
            other => panic!("unexpected {other:?}"),
        }
        assert!(err.to_string().contains("condition number"), "{err}");
        let zero = DMatrix::zeros(2, 2);
        assert!(matches!(
            c.compute(&CartesianInput { joint_stiffness: &r, jacobian: &zero, marker_hessians: &h, external_force: &[0.0, 0.0] }),
            Err(StiffnessError::SingularJacobian { condition, .. }) if condition.is_infinite()
        ));
    }
}
