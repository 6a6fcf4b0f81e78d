//! Muscle paths: length x = Σ‖P_{s+1} − P_s‖ over the active path points,
//! B = ∂x/∂q and H = ∂²x/∂q∂q, exact.
//!
//! With segment vectors d_s, lengths ℓ_s and unit vectors u_s:
//! ∂x/∂θ_k = Σ_p w_p·∂P_p/∂θ_k with w_p = u_{p−1} − u_p (u outside the path = 0), and
//! ∂²x/∂θ_k∂θ_l = Σ_s [∂d_s/∂θ_k · (I − u_s u_sᵀ) · ∂d_s/∂θ_l] / ℓ_s
//!              + Σ_p w_p·∂²P_p/∂θ_k∂θ_l,
//! where ∂²P/∂θ_k∂θ_l = a_k × ∂P/∂θ_l for a rotation k nearer the ground than l
//! (see `markers.rs`). Only motions between the path's bodies enter: the
//! length does not change when all its points move rigidly together.
//! Path points are an enum (`PathPointKind`) so conditional, moving and
//! wrap-surface points change only the point and segment stage here.
use super::fk::FkState;
use crate::model::compile::{ElemKind, Model, PathPointKind, V3};
use nalgebra::{DMatrix, DVector};

/// Preallocated buffers for one muscle at a time.
#[derive(Clone, Debug)]
pub struct PathScratch {
    r_max: usize,
    active: Vec<usize>,
    pts: Vec<V3>,
    /// ∂P_p/∂θ for active point p and relevant motion s: `jac[p * r_max + s]`.
    jac: Vec<V3>,
    /// Projected segment derivatives of the current segment.
    dd: Vec<V3>,
    seg_u: Vec<V3>,
    seg_len: Vec<f64>,
    wv: Vec<V3>,
    g: Vec<f64>,
    h: Vec<f64>,
}

impl PathScratch {
    pub fn new(model: &Model) -> PathScratch {
        let r_max = model.muscles.iter().map(|m| m.elems.len()).max().unwrap_or(0).max(1);
        let p_max = model.muscles.iter().map(|m| m.path.len()).max().unwrap_or(0).max(2);
        PathScratch {
            r_max,
            active: Vec::with_capacity(p_max),
            pts: vec![V3::zeros(); p_max],
            jac: vec![V3::zeros(); p_max * r_max],
            dd: vec![V3::zeros(); r_max],
            seg_u: vec![V3::zeros(); p_max],
            seg_len: vec![0.0; p_max],
            wv: vec![V3::zeros(); p_max],
            g: vec![0.0; r_max],
            h: vec![0.0; r_max * r_max],
        }
    }
}

/// Lengths (m), B (zeroed and filled; m/rad or m/m) and, when given, the
/// Hessians (zeroed and filled).
pub(crate) fn muscle_paths(
    model: &Model,
    q: &[f64],
    fk: &FkState,
    s: &mut PathScratch,
    lengths: &mut DVector<f64>,
    b: &mut DMatrix<f64>,
    mut hess: Option<&mut [DMatrix<f64>]>,
) {
    b.fill(0.0);
    let rm = s.r_max;
    for (mi, m) in model.muscles.iter().enumerate() {
        s.active.clear();
        for (pi, p) in m.path.iter().enumerate() {
            let on = match &p.kind {
                PathPointKind::Fixed => true,
                PathPointKind::Conditional { coordinate, range } => q[*coordinate] >= range[0] && q[*coordinate] <= range[1],
            };
            if on {
                s.active.push(pi);
            }
        }
        let np = s.active.len();
        let rel = &m.elems[..];
        let r = rel.len();
        for (a, &pi) in s.active.iter().enumerate() {
            let p = &m.path[pi];
            let pw = fk.point(p.body, &p.location_m);
            s.pts[a] = pw;
            for (t, &k) in rel.iter().enumerate() {
                s.jac[a * rm + t] = if model.moves(k, p.body) { fk.point_derivative(model, k, &pw) } else { V3::zeros() };
            }
        }
        let mut len = 0.0;
        for sg in 0..np - 1 {
            let d = s.pts[sg + 1] - s.pts[sg];
            let l = d.norm();
            len += l;
            s.seg_len[sg] = l;
            s.seg_u[sg] = if l > 0.0 { d / l } else { V3::zeros() };
        }
        lengths[mi] = len;
        for a in 0..np {
            let before = if a > 0 { s.seg_u[a - 1] } else { V3::zeros() };
            let after = if a + 1 < np { s.seg_u[a] } else { V3::zeros() };
            s.wv[a] = before - after;
        }
        for t in 0..r {
            s.g[t] = (0..np).map(|a| s.wv[a].dot(&s.jac[a * rm + t])).sum();
        }
        let h_out = hess.as_deref_mut().map(|h| &mut h[mi]);
        if h_out.is_some() {
            for v in s.h[..r * r].iter_mut() {
                *v = 0.0;
            }
            for sg in 0..np - 1 {
                let l = s.seg_len[sg];
                if l <= 0.0 {
                    continue;
                }
                // (I − uuᵀ)/ℓ = PᵀP/ℓ with P the projection: e_t = P·∂d/∂θ_t / √ℓ.
                let u = s.seg_u[sg];
                let sq = 1.0 / l.sqrt();
                for t in 0..r {
                    let d = s.jac[(sg + 1) * rm + t] - s.jac[sg * rm + t];
                    s.dd[t] = (d - u * u.dot(&d)) * sq;
                }
                for t in 0..r {
                    let et = s.dd[t];
                    for v in t..r {
                        s.h[t * r + v] += et.dot(&s.dd[v]);
                    }
                }
            }
            for (a, &pi) in s.active.iter().enumerate() {
                let body = m.path[pi].body;
                let w = s.wv[a];
                for (t, &k) in rel.iter().enumerate() {
                    if model.elems[k].kind != ElemKind::Rotation || !model.moves(k, body) {
                        continue;
                    }
                    // w·(a_k × J_l) = (w × a_k)·J_l
                    let e = w.cross(&fk.axis[k]);
                    for v in t..r {
                        s.h[t * r + v] += e.dot(&s.jac[a * rm + v]);
                    }
                }
            }
            for t in 0..r {
                for v in 0..t {
                    s.h[t * r + v] = s.h[v * r + t];
                }
            }
        }
        let hs = if h_out.is_some() { Some(&s.h[..r * r]) } else { None };
        super::chain::add_to_q(model, fk, rel, &s.g[..r], hs, b, mi, h_out, m.simple);
    }
}
