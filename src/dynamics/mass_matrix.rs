//! Joint-space mass matrix M(q) = Σ_b m_b J_vᵀJ_v + J_ωᵀ I_b J_ω (COM Jacobians).
use super::DynamicsWorkspace;
use crate::model::compile::{ElemKind, Model, V3};
use crate::model::error::{check_input, EvalError};
use nalgebra::DMatrix;

impl Model {
    /// M(q) into `m` (nq × nq; kg·m², kg·m or kg). Allocation-free.
    pub fn mass_matrix(&self, q: &[f64], ws: &mut DynamicsWorkspace, m: &mut DMatrix<f64>) -> Result<(), EvalError> {
        let n = self.nq();
        check_input("q", q, n)?;
        if m.nrows() != n || m.ncols() != n {
            return Err(EvalError::WrongLength { what: "mass matrix rows×cols", expected: n * n, got: m.nrows() * m.ncols() });
        }
        ws.fk.update(self, q);
        m.as_mut_slice().fill(0.0);
        for (b, body) in self.bodies.iter().enumerate() {
            ws.jv.iter_mut().for_each(|v| *v = V3::zeros());
            ws.jw.iter_mut().for_each(|v| *v = V3::zeros());
            let r = ws.fk.body_rot[b];
            let c = ws.fk.body_pos[b] + r * body.com_m;
            for (k, e) in self.elems.iter().enumerate() {
                let Some(j) = e.coordinate else { continue };
                if !self.moves(k, Some(b)) {
                    continue;
                }
                let d1 = ws.fk.theta_d1[k];
                ws.jv[j] += ws.fk.point_derivative(self, k, &c) * d1;
                if e.kind == ElemKind::Rotation {
                    ws.jw[j] += ws.fk.axis[k] * d1;
                }
            }
            let iw = r * body.inertia_kg_m2 * r.transpose();
            for i in 0..n {
                let iwi = iw * ws.jw[i];
                for j in i..n {
                    let v = body.mass_kg * ws.jv[i].dot(&ws.jv[j]) + iwi.dot(&ws.jw[j]);
                    m[(i, j)] += v;
                    if j != i {
                        m[(j, i)] += v;
                    }
                }
            }
        }
        Ok(())
    }
}
