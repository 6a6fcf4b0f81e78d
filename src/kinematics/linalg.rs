//! Small dense routines on preallocated buffers (no allocation): Cholesky
//! solve and cyclic-Jacobi symmetric eigenvalues.
use nalgebra::{DMatrix, DVector};

/// Solves A·x = b for symmetric positive definite A (overwritten by its
/// Cholesky factor). Returns false when A is not positive definite.
pub fn cholesky_solve(a: &mut DMatrix<f64>, b: &DVector<f64>, x: &mut DVector<f64>) -> bool {
    let n = a.nrows();
    // Column-major storage: a[(i, j)] = s[i + j n]; the factor L fills the
    // lower triangle, read row-wise as L[(j, k)] = s[j + k n].
    let s = a.as_mut_slice();
    for j in 0..n {
        let mut d = s[j + j * n];
        for k in 0..j {
            d -= s[j + k * n] * s[j + k * n];
        }
        if d.is_nan() || d <= 0.0 || d.is_infinite() {
            return false;
        }
        let d = d.sqrt();
        s[j + j * n] = d;
        for i in j + 1..n {
            let mut v = s[i + j * n];
            for k in 0..j {
                v -= s[i + k * n] * s[j + k * n];
            }
            s[i + j * n] = v / d;
        }
    }
    let x = x.as_mut_slice();
    for i in 0..n {
        let mut v = b[i];
        for k in 0..i {
            v -= s[i + k * n] * x[k];
        }
        x[i] = v / s[i + i * n];
    }
    for i in (0..n).rev() {
        let mut v = x[i];
        for k in i + 1..n {
            v -= s[k + i * n] * x[k];
        }
        x[i] = v / s[i + i * n];
    }
    true
}

/// Upper and lower triangles of WᵀW (columns of W dotted), into `out`.
pub fn gram(w: &DMatrix<f64>, out: &mut DMatrix<f64>) {
    let (m, n) = (w.nrows(), w.ncols());
    let ws = w.as_slice();
    for i in 0..n {
        let ci = &ws[i * m..(i + 1) * m];
        for j in i..n {
            let cj = &ws[j * m..(j + 1) * m];
            let v: f64 = ci.iter().zip(cj).map(|(a, b)| a * b).sum();
            out[(i, j)] = v;
            out[(j, i)] = v;
        }
    }
}

/// Eigenvalues of the symmetric matrix `a` (destroyed) into `eig`, by cyclic
/// Jacobi rotations until the off-diagonal mass is below 1e-15 of the total.
pub fn symmetric_eigenvalues(a: &mut DMatrix<f64>, eig: &mut DVector<f64>) {
    let n = a.nrows();
    for _sweep in 0..60 {
        let mut off = 0.0;
        let mut total = 0.0;
        for i in 0..n {
            for j in 0..n {
                let v = a[(i, j)] * a[(i, j)];
                total += v;
                if i != j {
                    off += v;
                }
            }
        }
        if off <= 1e-30 * total || off == 0.0 {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[(p, q)];
                if apq == 0.0 {
                    continue;
                }
                let theta = (a[(q, q)] - a[(p, p)]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let akp = a[(k, p)];
                    let akq = a[(k, q)];
                    a[(k, p)] = c * akp - s * akq;
                    a[(k, q)] = s * akp + c * akq;
                }
                for k in 0..n {
                    let apk = a[(p, k)];
                    let aqk = a[(q, k)];
                    a[(p, k)] = c * apk - s * aqk;
                    a[(q, k)] = s * apk + c * aqk;
                }
            }
        }
    }
    for i in 0..n {
        eig[i] = a[(i, i)];
    }
}

/// 2-norm condition number σ_max/σ_min of W (ny × nq, ny ≥ nq) from the
/// eigenvalues of WᵀW; `wtw` (nq × nq) and `eig` (nq) are scratch. Infinite
/// when W is rank-deficient.
pub fn condition_number(w: &DMatrix<f64>, wtw: &mut DMatrix<f64>, eig: &mut DVector<f64>) -> f64 {
    let n = w.ncols();
    gram(w, wtw);
    symmetric_eigenvalues(wtw, eig);
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..n {
        lo = lo.min(eig[i]);
        hi = hi.max(eig[i]);
    }
    if lo <= hi * 1e-300 || lo <= 0.0 {
        f64::INFINITY
    } else {
        (hi / lo).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_matches_nalgebra_and_cholesky_solves() {
        let n = 6;
        let b = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 5) as f64 - 1.7 + if i == j { 0.3 } else { 0.0 });
        let a = b.transpose() * &b + DMatrix::identity(n, n) * 0.1;
        let mut want: Vec<f64> = a.clone().symmetric_eigen().eigenvalues.iter().copied().collect();
        want.sort_by(|x, y| x.partial_cmp(y).unwrap());
        let mut work = a.clone();
        let mut eig = DVector::zeros(n);
        symmetric_eigenvalues(&mut work, &mut eig);
        let mut got: Vec<f64> = eig.iter().copied().collect();
        got.sort_by(|x, y| x.partial_cmp(y).unwrap());
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-10 * w.abs().max(1.0), "{got:?} vs {want:?}");
        }
        let rhs = DVector::from_fn(n, |i, _| i as f64 - 2.0);
        let mut x = DVector::zeros(n);
        let mut f = a.clone();
        assert!(cholesky_solve(&mut f, &rhs, &mut x));
        assert!((&a * &x - &rhs).amax() < 1e-10);
        let mut wtw = DMatrix::zeros(n, n);
        let c = condition_number(&b, &mut wtw, &mut eig);
        let sv = b.clone().singular_values();
        assert!((c - sv.max() / sv.min()).abs() < 1e-8 * c);
        let mut not_pd = -DMatrix::<f64>::identity(n, n);
        assert!(!cholesky_solve(&mut not_pd, &rhs, &mut x));
    }
}
