//! Least-squares solve of W·x = b through the normal equations, on
//! preallocated buffers (Gaussian elimination with partial pivoting), for
//! mapping importer-supplied marker derivatives to coordinate derivatives.
use nalgebra::DMatrix;

/// Buffers for an ny×nq W.
#[derive(Clone, Debug)]
pub(crate) struct NormalSolver {
    a: DMatrix<f64>,
    rhs: Vec<f64>,
}

impl NormalSolver {
    pub(crate) fn new(nq: usize) -> Self {
        NormalSolver { a: DMatrix::zeros(nq, nq), rhs: vec![0.0; nq] }
    }

    /// x = (WᵀW)⁻¹Wᵀb. Err(pivot) when a pivot falls below 1e-12 of the largest diagonal entry.
    pub(crate) fn solve(&mut self, w: &DMatrix<f64>, b: &[f64], x: &mut [f64]) -> Result<(), f64> {
        let (ny, nq) = (w.nrows(), w.ncols());
        for i in 0..nq {
            for j in 0..nq {
                self.a[(i, j)] = (0..ny).map(|k| w[(k, i)] * w[(k, j)]).sum();
            }
            self.rhs[i] = (0..ny).map(|k| w[(k, i)] * b[k]).sum();
        }
        let scale = (0..nq).map(|i| self.a[(i, i)].abs()).fold(0.0, f64::max);
        for c in 0..nq {
            let p = (c..nq).max_by(|&i, &j| self.a[(i, c)].abs().total_cmp(&self.a[(j, c)].abs())).unwrap_or(c);
            let pivot = self.a[(p, c)];
            // NaN pivots fail too.
            if pivot.abs().partial_cmp(&(1e-12 * scale)) != Some(std::cmp::Ordering::Greater) {
                return Err(pivot);
            }
            if p != c {
                self.a.swap_rows(p, c);
                self.rhs.swap(p, c);
            }
            for r in c + 1..nq {
                let f = self.a[(r, c)] / pivot;
                if f != 0.0 {
                    for k in c..nq {
                        self.a[(r, k)] -= f * self.a[(c, k)];
                    }
                    self.rhs[r] -= f * self.rhs[c];
                }
            }
        }
        for r in (0..nq).rev() {
            let s: f64 = (r + 1..nq).map(|k| self.a[(r, k)] * x[k]).sum();
            x[r] = (self.rhs[r] - s) / self.a[(r, r)];
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_square_system_and_a_least_squares_one() {
        let w = DMatrix::from_row_slice(3, 3, &[2.0, 1.0, 0.0, 0.0, 3.0, 1.0, 1.0, 0.0, 4.0]);
        let x_true = [0.5, -1.0, 2.0];
        let b: Vec<f64> = (0..3).map(|i| (0..3).map(|j| w[(i, j)] * x_true[j]).sum()).collect();
        let mut s = NormalSolver::new(3);
        let mut x = [0.0; 3];
        s.solve(&w, &b, &mut x).expect("regular");
        for i in 0..3 {
            assert!((x[i] - x_true[i]).abs() < 1e-12, "x[{i}] = {}", x[i]);
        }
        // Overdetermined: the fit of y = a + b t to three exact points.
        let w = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0]);
        let mut s = NormalSolver::new(2);
        let mut x = [0.0; 2];
        s.solve(&w, &[1.0, 3.0, 5.0], &mut x).expect("regular");
        assert!((x[0] - 1.0).abs() < 1e-12 && (x[1] - 2.0).abs() < 1e-12, "{x:?}");
    }

    #[test]
    fn singular_normal_matrix_is_an_error() {
        let w = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        let mut s = NormalSolver::new(2);
        let mut x = [0.0; 2];
        assert!(s.solve(&w, &[1.0, 2.0], &mut x).is_err());
    }
}
