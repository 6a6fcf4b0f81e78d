//! External forces at the marker coordinates mapped to generalized forces.
use crate::model::compile::Model;
use crate::model::error::{check_input, EvalError};
use nalgebra::DMatrix;

impl Model {
    /// τ_ext = Wᵀ·F_ext: `f_ext` holds one generalized force per marker
    /// coordinate (N along position entries, N·m about angle entries) and `w`
    /// is W = ∂y/∂q at the current pose (e.g. `ModelWorkspace::w`).
    pub fn marker_forces_to_generalized(&self, w: &DMatrix<f64>, f_ext: &[f64], tau_ext: &mut [f64]) -> Result<(), EvalError> {
        check_input("f_ext", f_ext, self.ny())?;
        if w.nrows() != self.ny() || w.ncols() != self.nq() {
            return Err(EvalError::WrongLength { what: "W rows×cols", expected: self.ny() * self.nq(), got: w.nrows() * w.ncols() });
        }
        if tau_ext.len() != self.nq() {
            return Err(EvalError::WrongLength { what: "tau_ext", expected: self.nq(), got: tau_ext.len() });
        }
        for (j, t) in tau_ext.iter_mut().enumerate() {
            *t = (0..self.ny()).map(|i| w[(i, j)] * f_ext[i]).sum();
        }
        Ok(())
    }
}
