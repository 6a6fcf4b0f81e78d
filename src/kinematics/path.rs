//! Muscle paths: length x = Σ_s ℓ_s, ℓ_s = ‖P_B − P_A‖ over the segments between
//! consecutive active path points, B = ∂x/∂q and H = ∂²x/∂q∂q, exact.
//!
//! A segment's length changes only with the motions that move exactly one of
//! its two points (those moving both carry the segment rigidly), so each
//! segment is differentiated over that set S alone; a segment between two
//! points on one body contributes nothing. With d = P_B − P_A, u = d/ℓ and
//! J_X,t = ∂P_X/∂θ_t (a_t × (P_X − o_t) for a rotation, a_t for a translation,
//! 0 when t does not move X):
//! ∂ℓ/∂θ_t = u·(J_B,t − J_A,t), and for t ≤ v in S (t nearer the ground)
//! ∂²ℓ/∂θ_t∂θ_v = e_t·e_v + u·(a_t × J_B,v − a_t × J_A,v)  [rotation t moving that point],
//! with e_t = (I − u uᵀ)(J_B,t − J_A,t)/√ℓ; the second term is u·∂²d/∂θ_t∂θ_v
//! by ∂²P/∂θ_t∂θ_v = a_t × ∂P/∂θ_v (see `markers.rs`).
//! Path points are an enum (`PathPointKind`) so conditional, moving and
//! wrap-surface points change only the point and segment stage here.
use super::fk::FkState;
use crate::model::compile::{Model, PathPointKind, V3};
use nalgebra::{DMatrix, DVector};

/// Preallocated buffers for one muscle at a time.
#[derive(Clone, Debug)]
pub struct PathScratch {
    r_max: usize,
    active: Vec<usize>,
    pts: Vec<V3>,
    /// ∂P_p/∂θ for active point p and relevant motion t: `jac[p * r_max + t]`.
    jac: Vec<V3>,
    /// The current segment's motions S (slot indices), e_t and u × a_t.
    set: Vec<usize>,
    e: Vec<V3>,
    ua: Vec<V3>,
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
            set: Vec::with_capacity(r_max),
            e: vec![V3::zeros(); r_max],
            ua: vec![V3::zeros(); r_max],
            g: vec![0.0; r_max],
            h: vec![0.0; r_max * r_max],
        }
    }
}

/// Lengths (m), B (zeroed and filled; m/rad or m/m) and, when given, the
/// Hessians (filled).
pub(crate) fn muscle_paths(
    model: &Model,
    q: &[f64],
    fk: &FkState,
    s: &mut PathScratch,
    lengths: &mut DVector<f64>,
    b: &mut DMatrix<f64>,
    mut hess: Option<&mut [DMatrix<f64>]>,
) {
    b.as_mut_slice().fill(0.0);
    let rm = s.r_max;
    let want_h = hess.is_some();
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
                s.jac[a * rm + t] = if m.point_moves[pi * r + t] { fk.point_derivative(model, k, &pw) } else { V3::zeros() };
            }
        }
        s.g[..r].fill(0.0);
        if want_h {
            s.h[..r * r].fill(0.0);
        }
        let mut len = 0.0;
        for sg in 0..np - 1 {
            let (pa, pb) = (s.active[sg], s.active[sg + 1]);
            let d = s.pts[sg + 1] - s.pts[sg];
            let l = d.norm();
            len += l;
            s.set.clear();
            for t in 0..r {
                if m.point_moves[pa * r + t] != m.point_moves[pb * r + t] {
                    s.set.push(t);
                }
            }
            if s.set.is_empty() || l <= 0.0 {
                continue;
            }
            let u = d * (1.0 / l);
            let sq = 1.0 / l.sqrt();
            let (ja, jb) = (sg * rm, (sg + 1) * rm);
            for (i, &t) in s.set.iter().enumerate() {
                let dd = s.jac[jb + t] - s.jac[ja + t];
                let ud = u.dot(&dd);
                s.g[t] += ud;
                s.e[i] = (dd - u * ud) * sq;
                s.ua[i] = if m.slot_rotation[t] { u.cross(&fk.axis[rel[t]]) } else { V3::zeros() };
            }
            if !want_h {
                continue;
            }
            let n = s.set.len();
            for i in 0..n {
                let t = s.set[i];
                let (et, ct) = (s.e[i], s.ua[i]);
                let (ta, tb) = (m.point_moves[pa * r + t], m.point_moves[pb * r + t]);
                for j in i..n {
                    let v = s.set[j];
                    // (u × a_t)·J_X,v = u·(a_t × J_X,v), for the point X rotation t moves.
                    let jv = if tb { s.jac[jb + v] } else if ta { -s.jac[ja + v] } else { V3::zeros() };
                    s.h[t * r + v] += et.dot(&s.e[j]) + ct.dot(&jv);
                }
            }
        }
        lengths[mi] = len;
        let h_out = hess.as_deref_mut().map(|h| &mut h[mi]);
        if want_h {
            for t in 0..r {
                for v in 0..t {
                    s.h[t * r + v] = s.h[v * r + t];
                }
            }
        }
        let hs = if want_h { Some(&s.h[..r * r]) } else { None };
        super::chain::add_to_q(model, fk, rel, &s.g[..r], hs, b, mi, h_out, m.simple);
    }
}

#[cfg(test)]
mod tests {
    use crate::model::compile::ElemKind;

    #[test]
    fn rotation_flag_matches_elem_kind() {
        // The per-slot flag is what the Hessian's second term keys on.
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/model_fixtures/test_arm.json")).unwrap();
        let model = crate::model::Model::from_json_str(&text).unwrap();
        for m in &model.muscles {
            for (t, &k) in m.elems.iter().enumerate() {
                assert_eq!(m.slot_rotation[t], model.elems[k].kind == ElemKind::Rotation);
            }
        }
    }
}
