//! Chain rule from elementary-motion values θ to coordinates q:
//! ∂/∂q_i = Σ_k θ′_k ∂/∂θ_k and
//! ∂²/∂q_i∂q_j = Σ_kl θ′_k θ′_l ∂²/∂θ_k∂θ_l + δ_ij Σ_k θ″_k ∂/∂θ_k.
use super::fk::FkState;
use crate::model::compile::Model;
use nalgebra::DMatrix;

/// Every motion in `rel` is θ = q of its own coordinate (identity function,
/// no two motions on one coordinate).
pub(crate) fn is_simple(model: &Model, rel: &[usize]) -> bool {
    rel.iter().enumerate().all(|(s, &k)| {
        let e = &model.elems[k];
        e.identity && e.coordinate.is_some() && rel[..s].iter().all(|&l| model.elems[l].coordinate != e.coordinate)
    })
}

/// Adds the q-gradient of a scalar (θ-gradient `g` over motions `rel`) to
/// row `row` of `grad`, and its q-Hessian (`h`, r×r, both triangles) to `hess`.
/// `simple` (see [`is_simple`]) lets the map be a copy; otherwise `hess` is
/// zeroed first. `grad`'s row must be zero on entry.
/// Longest chain the copy path handles on the stack (longer ones take the general path).
const MAX_COPY: usize = 64;

#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn add_to_q(
    model: &Model,
    fk: &FkState,
    rel: &[usize],
    g: &[f64],
    h: Option<&[f64]>,
    grad: &mut DMatrix<f64>,
    row: usize,
    mut hess: Option<&mut DMatrix<f64>>,
    simple: bool,
) {
    let r = rel.len();
    if simple && r <= MAX_COPY {
        // θ = q one-to-one: copy (entries outside these coordinates stay zero).
        for (s, &k) in rel.iter().enumerate() {
            if let Some(c) = model.elem_coordinate[k] {
                grad[(row, c)] = g[s];
            }
        }
        let (Some(h), Some(hess)) = (h, hess) else { return };
        let n = hess.nrows();
        let mut coord = [0usize; MAX_COPY];
        for (s, &k) in rel.iter().enumerate() {
            // `simple` guarantees a coordinate.
            coord[s] = model.elem_coordinate[k].unwrap_or(0);
        }
        let coord = &coord[..r];
        let hs = hess.as_mut_slice();
        // Column t of the symmetric h is its row t: contiguous reads.
        for (row, &cj) in h.chunks_exact(r.max(1)).zip(coord) {
            let col = &mut hs[cj * n..(cj + 1) * n];
            for (&v, &ci) in row.iter().zip(coord) {
                col[ci] = v;
            }
        }
        return;
    }
    if let Some(hess) = hess.as_deref_mut() {
        hess.as_mut_slice().fill(0.0);
    }
    for (s, &k) in rel.iter().enumerate() {
        if let Some(c) = model.elem_coordinate[k] {
            grad[(row, c)] += fk.theta_d1[k] * g[s];
        }
    }
    let (Some(h), Some(hess)) = (h, hess) else { return };
    for (s, &k) in rel.iter().enumerate() {
        let Some(ci) = model.elem_coordinate[k] else { continue };
        let d1 = fk.theta_d1[k];
        hess[(ci, ci)] += fk.theta_d2[k] * g[s];
        for (t, &l) in rel.iter().enumerate() {
            if let Some(cj) = model.elem_coordinate[l] {
                hess[(ci, cj)] += d1 * fk.theta_d1[l] * h[s * r + t];
            }
        }
    }
}
