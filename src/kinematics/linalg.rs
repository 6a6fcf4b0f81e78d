//! Small dense routines on preallocated buffers (no allocation): Cholesky
//! solve and cyclic-Jacobi symmetric eigenvalues.
use nalgebra::{DMatrix, DVector};

/// Dot product with four partial sums (lets the compiler keep several
/// multiply-adds in flight).
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; 4];
    let mut ca = a.chunks_exact(4);
    let mut cb = b.chunks_exact(4);
    for (x, y) in (&mut ca).zip(&mut cb) {
        acc[0] += x[0] * y[0];
        acc[1] += x[1] * y[1];
        acc[2] += x[2] * y[2];
        acc[3] += x[3] * y[3];
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (x, y) in ca.remainder().iter().zip(cb.remainder()) {
        s += x * y;
    }
    s
}

/// Solves A·x = b for symmetric positive definite A (overwritten: its lower
/// triangle, read row-major, becomes the Cholesky factor L). Returns false
/// when A is not positive definite. `inv_diag` (≥ n entries) is scratch for
/// 1/L_ii, which keeps divisions out of the dependent chains.
pub fn cholesky_solve(a: &mut DMatrix<f64>, b: &DVector<f64>, x: &mut DVector<f64>, inv_diag: &mut [f64]) -> bool {
    let n = a.nrows();
    let inv = &mut inv_diag[..n];
    // A is symmetric, so its column-major storage read row-major is A too.
    let s = a.as_mut_slice();
    for i in 0..n {
        let (head, tail) = s.split_at_mut(i * n);
        let row_i = &mut tail[..n];
        for j in 0..i {
            let row_j = &head[j * n..j * n + n];
            row_i[j] = (row_i[j] - dot(&row_i[..j], &row_j[..j])) * inv[j];
        }
        let d = row_i[i] - dot(&row_i[..i], &row_i[..i]);
        if d.is_nan() || d <= 0.0 || d.is_infinite() {
            return false;
        }
        row_i[i] = d.sqrt();
        inv[i] = 1.0 / row_i[i];
    }
    let x = x.as_mut_slice();
    for i in 0..n {
        let row_i = &s[i * n..i * n + n];
        x[i] = (b[i] - dot(&row_i[..i], &x[..i])) * inv[i];
    }
    // Lᵀ x = y, eliminating with the rows of L (contiguous).
    for i in (0..n).rev() {
        let row_i = &s[i * n..i * n + n];
        x[i] *= inv[i];
        let xi = x[i];
        for (xk, lik) in x[..i].iter_mut().zip(&row_i[..i]) {
            *xk -= lik * xi;
        }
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
            let v = dot(ci, &ws[j * m..(j + 1) * m]);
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
        let mut inv = vec![0.0; n];
        assert!(cholesky_solve(&mut f, &rhs, &mut x, &mut inv));
        assert!((&a * &x - &rhs).amax() < 1e-10);
        let mut wtw = DMatrix::zeros(n, n);
        let c = condition_number(&b, &mut wtw, &mut eig);
        let sv = b.clone().singular_values();
        assert!((c - sv.max() / sv.min()).abs() < 1e-8 * c);
        let mut not_pd = -DMatrix::<f64>::identity(n, n);
        assert!(!cholesky_solve(&mut not_pd, &rhs, &mut x, &mut inv));
    }
}
