//! LU factorisation with partial pivoting of a small dense square matrix in a caller's buffer,
//! factored once and solved many times (the active-set solver's full KKT system, with iterative
//! refinement). Row-major, allocation-free.

/// Factors the n×n row-major `a` in place (L unit lower, U upper) with row permutation `perm`
/// (row r of the factors is row `perm[r]` of the input). False when a pivot is not above
/// `1e-13` of the largest input entry (singular to working precision) or not finite.
pub(crate) fn factor(a: &mut [f64], n: usize, perm: &mut [usize]) -> bool {
    let big = a[..n * n].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !(big > 0.0 && big.is_finite()) {
        return false;
    }
    for (r, p) in perm[..n].iter_mut().enumerate() {
        *p = r;
    }
    for c in 0..n {
        let mut p = c;
        for r in c + 1..n {
            if a[r * n + c].abs() > a[p * n + c].abs() {
                p = r;
            }
        }
        let pivot = a[p * n + c];
        // A NaN pivot is not Greater either.
        if pivot.abs().partial_cmp(&(1e-13 * big)) != Some(std::cmp::Ordering::Greater) {
            return false;
        }
        if p != c {
            for k in 0..n {
                a.swap(p * n + k, c * n + k);
            }
            perm.swap(p, c);
        }
        // Rows below the pivot row against its tail, as slices: no index checks in the update,
        // which then vectorises (the same operations in the same order).
        let (head, below) = a[..n * n].split_at_mut((c + 1) * n);
        let pivot_tail = &head[c * n + c + 1..(c + 1) * n];
        for row in below.chunks_exact_mut(n) {
            let f = row[c] / pivot;
            row[c] = f;
            if f != 0.0 {
                for (x, &u) in row[c + 1..].iter_mut().zip(pivot_tail) {
                    *x -= f * u;
                }
            }
        }
    }
    true
}

/// Solves A x = b with the factors of [`factor`]: `b` (n) in, x out in `x` (n).
pub(crate) fn solve(a: &[f64], n: usize, perm: &[usize], b: &[f64], x: &mut [f64]) {
    // Rows as slices: no index checks in the dot products (the same sums in the same order).
    for (r, row) in a[..n * n].chunks_exact(n.max(1)).enumerate() {
        let mut s = b[perm[r]];
        for (&l, &xk) in row[..r].iter().zip(&x[..r]) {
            s -= l * xk;
        }
        x[r] = s;
    }
    for (r, row) in a[..n * n].chunks_exact(n.max(1)).enumerate().rev() {
        let mut s = x[r];
        for (&u, &xk) in row[r + 1..].iter().zip(&x[r + 1..n]) {
            s -= u * xk;
        }
        x[r] = s / row[r];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_pivoting_and_refuses_a_singular_one() {
        // Zero leading entry: without row exchanges the elimination would divide by 0.
        let m = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 4.0];
        let x_true = [1.5, -2.0, 0.25];
        let b: Vec<f64> = (0..3).map(|i| (0..3).map(|j| m[i * 3 + j] * x_true[j]).sum()).collect();
        let (mut a, mut perm, mut x) = (m, [0; 3], [0.0; 3]);
        assert!(factor(&mut a, 3, &mut perm));
        solve(&a, 3, &perm, &b, &mut x);
        for i in 0..3 {
            assert!((x[i] - x_true[i]).abs() < 1e-14, "x[{i}] = {} vs {}", x[i], x_true[i]);
        }
        // Row 3 = row 1 + row 2.
        let mut s = [1.0, 2.0, 3.0, 0.5, -1.0, 2.0, 1.5, 1.0, 5.0];
        assert!(!factor(&mut s, 3, &mut perm));
        let mut nan = [f64::NAN, 1.0, 1.0, 1.0];
        assert!(!factor(&mut nan, 2, &mut perm));
    }

    #[test]
    fn symmetric_indefinite_kkt_matrix_is_solved_to_rounding() {
        // [P Gᵀ; G 0] with P = diag(2, 1, 0): a zero-cost variable, as the contact forces are.
        // G = [[1, 0, 1], [0.5, 1, 2]].
        #[rustfmt::skip]
        let k = [
            2.0, 0.0, 0.0, 1.0, 0.5,
            0.0, 1.0, 0.0, 0.0, 1.0,
            0.0, 0.0, 0.0, 1.0, 2.0,
            1.0, 0.0, 1.0, 0.0, 0.0,
            0.5, 1.0, 2.0, 0.0, 0.0,
        ];
        let x_true = [0.3, -0.7, 1.1, 2.0, -0.4];
        let b: Vec<f64> = (0..5).map(|i| (0..5).map(|j| k[i * 5 + j] * x_true[j]).sum()).collect();
        let (mut a, mut perm, mut x) = (k, [0; 5], [0.0; 5]);
        assert!(factor(&mut a, 5, &mut perm));
        solve(&a, 5, &perm, &b, &mut x);
        for i in 0..5 {
            assert!((x[i] - x_true[i]).abs() < 1e-13, "x[{i}] = {} vs {}", x[i], x_true[i]);
        }
    }
}
