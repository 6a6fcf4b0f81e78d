//! The ArmStiffness estimator as a `CoSimModel`: parameters and inputs are
//! held here, `initialize` builds the [`Estimator`] and takes its first
//! (h = 0) step at the start inputs, `do_step(t, h)` takes one estimator step
//! with the inputs the importer set for t + h.
//!
//! Inputs are sampled at the END of the communication step: before
//! `doStep(t, h)` the importer sets y, u and F_ext for time t + h, and the
//! outputs after the call describe t + h.
use crate::cosim::{CoSimModel, ModelError, StepError, VariableTable};
use crate::estimator::pipeline::{Estimator, EstimatorError, EstimatorOptions, StepInput};
use crate::estimator::qp::QpMode;
use crate::model::Model;

use super::variables::{
    arm_table, ArmIdx, ArmTable, DEFAULT_CUTOFF_HZ, DEFAULT_GAMMA, MODE_HYBRID, MODE_MIN_NORM,
};

/// Parameters as the importer set them.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Settings {
    gamma: f64,
    mode: i32,
    cutoff_hz: f64,
    /// m
    height: f64,
    /// kg
    mass: f64,
}

/// Input values (model order) and which input derivatives the importer gave.
#[derive(Debug, Clone, PartialEq)]
struct Inputs {
    y: Vec<f64>,
    u: Vec<f64>,
    f_ext: Vec<f64>,
    /// ẏ (m/s, rad/s) and ÿ (m/s², rad/s²), used once every element of both was set.
    y_dot: Vec<f64>,
    y_ddot: Vec<f64>,
    y_dot_set: Vec<bool>,
    y_ddot_set: Vec<bool>,
}

/// Why an ArmStiffness model could not be built for a model file.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmFmuError(pub String);

impl std::fmt::Display for ArmFmuError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ArmFmuError {}

/// The ArmStiffness co-simulation model.
pub struct ArmStiffnessModel {
    arm: ArmTable,
    model: Model,
    /// The model file bytes (hashed into the GUID / instantiation token).
    model_bytes: Vec<u8>,
    defaults: Settings,
    start_inputs: Inputs,
    settings: Settings,
    inputs: Inputs,
    estimator: Option<Estimator>,
}

impl ArmStiffnessModel {
    /// The model of `model`, identified by `model_bytes` (the JSON model file).
    pub fn new(model: Model, model_bytes: Vec<u8>) -> Result<Self, ArmFmuError> {
        let arm = arm_table(&model).map_err(ArmFmuError)?;
        let (ny, nm) = (arm.ny, arm.nm);
        let y0 = match arm.table.get(arm.idx.y).and_then(|v| v.start.clone()) {
            Some(crate::cosim::Start::Float64(y)) => y,
            _ => return Err(ArmFmuError("the y inputs have no start values".into())),
        };
        let defaults = Settings {
            gamma: DEFAULT_GAMMA,
            mode: MODE_MIN_NORM,
            cutoff_hz: DEFAULT_CUTOFF_HZ,
            height: model.subject.height_m,
            mass: model.subject.mass_kg,
        };
        let start_inputs = Inputs {
            y: y0,
            u: vec![0.0; nm],
            f_ext: vec![0.0; ny],
            y_dot: vec![0.0; ny],
            y_ddot: vec![0.0; ny],
            y_dot_set: vec![false; ny],
            y_ddot_set: vec![false; ny],
        };
        Ok(ArmStiffnessModel {
            arm,
            model,
            model_bytes,
            defaults,
            settings: defaults,
            inputs: start_inputs.clone(),
            start_inputs,
            estimator: None,
        })
    }

    /// The model from JSON model-file text (the bytes are what the token hashes).
    pub fn from_json(text: &str) -> Result<Self, ArmFmuError> {
        let model = Model::from_json_str(text).map_err(|e| ArmFmuError(e.to_string()))?;
        Self::new(model, text.as_bytes().to_vec())
    }

    /// The built-in default arm model (seed 001: 15 coordinates, 15 marker coordinates, 39 muscles).
    pub fn default_arm() -> Result<Self, ArmFmuError> {
        Self::from_json(&default_model_json())
    }

    /// Table indices of the variables.
    pub fn idx(&self) -> &ArmIdx {
        &self.arm.idx
    }

    /// The estimator after initialisation.
    pub fn estimator(&self) -> Option<&Estimator> {
        self.estimator.as_ref()
    }

    fn name(&self, var: usize, element: usize) -> String {
        self.arm
            .table
            .get(var)
            .map(|v| v.element_name(element))
            .unwrap_or_else(|| format!("#{var}[{element}]"))
    }

    /// The estimator options this instance runs with at its present parameter values (`gamma`,
    /// `mode`, `cutoff_hz`, `height`, `mass`): the library's defaults otherwise, except that the
    /// Cartesian stiffness is off, since no variable reads K_y. Tools that measure the FMU's
    /// estimator outside the FMU (`examples/step_instructions.rs`) take them from here.
    pub fn estimator_options(&self) -> EstimatorOptions {
        let s = &self.settings;
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        EstimatorOptions {
            gamma: s.gamma,
            mode: if s.mode == MODE_HYBRID {
                QpMode::Hybrid
            } else {
                QpMode::MinNorm
            },
            cutoff_hz: s.cutoff_hz,
            // The model's own subject needs no scaling (and must give the unscaled model bit for bit).
            height_m: (!same(s.height, self.defaults.height) || !same(s.mass, self.defaults.mass))
                .then_some(s.height),
            mass_kg: (!same(s.height, self.defaults.height) || !same(s.mass, self.defaults.mass))
                .then_some(s.mass),
            // No variable reads K_y, so the FMU does not compute it (`EstimatorOptions`).
            cartesian_stiffness: false,
            ..EstimatorOptions::default()
        }
    }

    /// The 1-based FMI name of the input an estimator error is about, e.g. `y[8] (wrist_y)`.
    fn explain(&self, e: &EstimatorError) -> String {
        match e {
            EstimatorError::NonFinite { input, index, value } => {
                let (var, label) = match *input {
                    "y" => (self.arm.idx.y, self.model.marker_coordinates.get(*index).map(|c| c.name.clone())),
                    "u" => (self.arm.idx.u, self.model.muscles.get(*index).map(|m| m.name.clone())),
                    "f_ext" => (self.arm.idx.f_ext, self.model.marker_coordinates.get(*index).map(|c| c.name.clone())),
                    "y_dot" | "y_ddot" => {
                        return format!(
                            "input derivative {input} of {} = {value}: must be finite",
                            self.name(self.arm.idx.y, *index)
                        )
                    }
                    _ => return e.to_string(),
                };
                format!(
                    "input {} ({}) = {value}: must be finite",
                    self.name(var, *index),
                    label.unwrap_or_default()
                )
            }
            EstimatorError::Unreachable { index, name, residual, residual_norm } => format!(
                "markers unreachable: inputs y cannot be met by the model; worst {} ({name}) off by \
                 {residual:.3e} (m or rad), residual norm {residual_norm:.3e}",
                self.name(self.arm.idx.y, *index)
            ),
            other => other.to_string(),
        }
    }

    fn float_slot(&self, var: usize, element: usize) -> Result<f64, ModelError> {
        let i = &self.arm.idx;
        let unknown = || ModelError::UnknownVariable { var, element };
        let at = |v: &[f64]| v.get(element).copied().ok_or_else(unknown);
        let scalar = |x: f64| if element == 0 { Ok(x) } else { Err(unknown()) };
        let s = &self.settings;
        if var == i.gamma {
            return scalar(s.gamma);
        } else if var == i.cutoff_hz {
            return scalar(s.cutoff_hz);
        } else if var == i.height {
            return scalar(s.height);
        } else if var == i.mass {
            return scalar(s.mass);
        } else if var == i.y {
            return at(&self.inputs.y);
        } else if var == i.u {
            return at(&self.inputs.u);
        } else if var == i.f_ext {
            return at(&self.inputs.f_ext);
        }
        let Some(est) = &self.estimator else {
            // Before initialisation the calculated outputs are not computed yet: 0.
            return if self.is_float_output(var) && element < self.len(var) {
                Ok(0.0)
            } else {
                Err(unknown())
            };
        };
        let o = est.output();
        let nq = self.arm.nq;
        let pt = |f: fn(&crate::estimator::joint_pt::JointPt) -> f64| {
            o.joint_pt.get(element).map(f).ok_or_else(unknown)
        };
        let mat = |m: &nalgebra::DMatrix<f64>| {
            // Row-major elements R[i,j] ↔ element i·nq + j.
            if element < nq * nq {
                Ok(m[(element / nq, element % nq)])
            } else {
                Err(unknown())
            }
        };
        let x = if var == i.q {
            at(&o.q)
        } else if var == i.qd {
            at(&o.qd)
        } else if var == i.tau {
            at(&o.tau)
        } else if var == i.contact_force {
            at(&o.contact_force)
        } else if var == i.phi {
            at(&o.phi)
        } else if var == i.phi_min {
            at(&o.phi_min)
        } else if var == i.phi_max {
            at(&o.phi_max)
        } else if var == i.phi_emg {
            at(&o.phi_emg)
        } else if var == i.r {
            mat(&o.r)
        } else if var == i.r_min {
            mat(&o.r_min)
        } else if var == i.r_max {
            mat(&o.r_max)
        } else if var == i.kappa {
            pt(|p| p.kappa)
        } else if var == i.c_crit_low {
            pt(|p| p.c_crit_low)
        } else if var == i.c_crit_high {
            pt(|p| p.c_crit_high)
        } else if var == i.damping_ratio {
            pt(|p| p.damping_ratio)
        } else if var == i.torque_residual {
            scalar(o.torque_residual)
        } else if var == i.torque_norm {
            scalar(o.torque_norm)
        } else if var == i.ik_residual {
            scalar(o.ik_residual)
        } else if var == i.cond_w {
            scalar(o.cond_w)
        } else {
            Err(unknown())
        }?;
        Ok(x)
    }

    fn is_float_output(&self, var: usize) -> bool {
        self.arm.table.get(var).is_some_and(|v| {
            v.kind == crate::cosim::Kind::Float64 && v.causality == crate::cosim::Causality::Output
        })
    }

    fn len(&self, var: usize) -> usize {
        self.arm
            .table
            .get(var)
            .map(|v| v.element_count())
            .unwrap_or(0)
    }

    fn step_input(&self) -> StepInput<'_> {
        step_input(&self.inputs)
    }
}

/// The estimator's view of the inputs: F_ext only when non-zero, the importer's
/// derivatives only when every element of both orders was given.
fn step_input(inp: &Inputs) -> StepInput<'_> {
    let derivatives = inp.y_dot_set.iter().all(|&s| s) && inp.y_ddot_set.iter().all(|&s| s);
    StepInput {
        y: &inp.y,
        u: &inp.u,
        f_ext: inp
            .f_ext
            .iter()
            .any(|&f| f != 0.0)
            .then_some(inp.f_ext.as_slice()),
        y_dot: derivatives.then_some(inp.y_dot.as_slice()),
        y_ddot: derivatives.then_some(inp.y_ddot.as_slice()),
    }
}

/// The default arm model as JSON model-file text (what the FMU's `resources/model.json` holds).
pub fn default_model_json() -> String {
    crate::model::default::default_model().to_json()
}

fn invalid(name: String, value: impl ToString, reason: &str) -> ModelError {
    ModelError::InvalidValue {
        name,
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

impl CoSimModel for ArmStiffnessModel {
    fn variables(&self) -> &VariableTable {
        &self.arm.table
    }

    fn model_data(&self) -> &[u8] {
        &self.model_bytes
    }

    fn get_float64(&self, var: usize, element: usize) -> Result<f64, ModelError> {
        let x = self.float_slot(var, element)?;
        // The estimator never publishes NaN after a successful step; cond_w is NaN only
        // before the first one, which initialisation takes.
        Ok(if x.is_finite() { x } else { 0.0 })
    }

    fn check_float64(&self, var: usize, element: usize, value: f64) -> Result<(), ModelError> {
        let i = &self.arm.idx;
        let v = self
            .arm
            .table
            .get(var)
            .ok_or(ModelError::UnknownVariable { var, element })?;
        if element >= v.element_count() || v.kind != crate::cosim::Kind::Float64 {
            return Err(ModelError::UnknownVariable { var, element });
        }
        // The name is formatted only for an error: a String per set value was ~2 % of a doStep
        // (54 inputs) and allocated on every step.
        let name = || self.name(var, element);
        if [i.gamma, i.cutoff_hz, i.height, i.mass].contains(&var) {
            if !value.is_finite() {
                return Err(invalid(name(), value, "not a finite number"));
            }
            if value <= 0.0 {
                return Err(invalid(name(), value, "must be > 0"));
            }
            return Ok(());
        }
        if [i.y, i.u, i.f_ext].contains(&var) {
            // Non-finite inputs are accepted here and refused by the step that would use
            // them (discard, naming the input), so the importer can retry with good values.
            return Ok(());
        }
        Err(ModelError::NotSettable { name: name() })
    }

    fn set_float64(&mut self, var: usize, element: usize, value: f64) -> Result<(), ModelError> {
        self.check_float64(var, element, value)?;
        let i = self.arm.idx;
        let s = &mut self.settings;
        if var == i.gamma {
            s.gamma = value;
        } else if var == i.cutoff_hz {
            s.cutoff_hz = value;
        } else if var == i.height {
            s.height = value;
        } else if var == i.mass {
            s.mass = value;
        } else if var == i.y {
            self.inputs.y[element] = value;
        } else if var == i.u {
            self.inputs.u[element] = value;
        } else if var == i.f_ext {
            self.inputs.f_ext[element] = value;
        }
        Ok(())
    }

    fn get_int32(&self, var: usize, element: usize) -> Result<i32, ModelError> {
        let i = &self.arm.idx;
        let unknown = ModelError::UnknownVariable { var, element };
        if element != 0 {
            return Err(unknown);
        }
        let o = self.estimator.as_ref().map(|e| e.output());
        if var == i.mode {
            Ok(self.settings.mode)
        } else if var == i.qp_status {
            Ok(o.map_or(0, |o| o.qp_status))
        } else if var == i.clamped_excitations {
            Ok(o.map_or(0, |o| o.clamped_excitations.min(i32::MAX as u32) as i32))
        } else {
            Err(unknown)
        }
    }

    fn set_int32(&mut self, var: usize, element: usize, value: i32) -> Result<(), ModelError> {
        let i = self.arm.idx;
        if var == i.mode && element == 0 {
            if value != MODE_MIN_NORM && value != MODE_HYBRID {
                return Err(invalid(
                    "mode".into(),
                    value,
                    "must be 0 (min_norm) or 1 (hybrid)",
                ));
            }
            self.settings.mode = value;
            return Ok(());
        }
        if var == i.qp_status || var == i.clamped_excitations {
            return Err(ModelError::NotSettable {
                name: self.name(var, element),
            });
        }
        Err(ModelError::UnknownVariable { var, element })
    }

    fn get_bool(&self, var: usize, element: usize) -> Result<bool, ModelError> {
        let i = &self.arm.idx;
        let unknown = ModelError::UnknownVariable { var, element };
        if var != i.has_critical_interval && var != i.oscillatory {
            return Err(unknown);
        }
        if element >= self.arm.nq {
            return Err(unknown);
        }
        let Some(est) = &self.estimator else {
            return Ok(false);
        };
        let p = est.output().joint_pt.get(element).ok_or(unknown)?;
        Ok(if var == i.oscillatory {
            p.oscillatory
        } else {
            p.has_critical_interval
        })
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        let s = self.settings;
        for (name, v) in [
            ("gamma", s.gamma),
            ("cutoff_hz", s.cutoff_hz),
            ("height", s.height),
            ("mass", s.mass),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ModelError::InvalidParameters {
                    name: name.into(),
                    reason: format!("{v} is not > 0"),
                });
            }
        }
        let param_name = |e: &EstimatorError| match e {
            EstimatorError::Option { option, .. } => match *option {
                "height_m" => "height",
                "mass_kg" => "mass",
                o => o,
            },
            EstimatorError::Scaling(_) => "height, mass",
            _ => "gamma, mode, cutoff_hz, height, mass",
        };
        let mut est = Estimator::new(self.model.clone(), self.estimator_options()).map_err(|e| {
            ModelError::InvalidParameters {
                name: param_name(&e).into(),
                reason: e.to_string(),
            }
        })?;
        // The first step solves IK at the start inputs, so the outputs describe the start time.
        est.step(0.0, &self.step_input())
            .map_err(|e| ModelError::InvalidValue {
                name: "y, u, F_ext (start inputs)".into(),
                value: String::new(),
                reason: self.explain(&e),
            })?;
        self.estimator = Some(est);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        let input = step_input(&self.inputs);
        let Some(est) = self.estimator.as_mut() else {
            return Err(StepError {
                last_successful_time: t,
                reason: "the model is not initialised".into(),
                recoverable: false,
            });
        };
        let result = est.step(h, &input).map(|_| ());
        match result {
            Ok(()) => Ok(()),
            Err(e) => {
                // The estimator is exactly as before the call: the importer may retry at t.
                let reason = self.explain(&e);
                Err(StepError {
                    last_successful_time: t,
                    reason,
                    recoverable: true,
                })
            }
        }
    }

    fn reset(&mut self) {
        self.settings = self.defaults;
        self.inputs = self.start_inputs.clone();
        self.estimator = None;
    }

    fn save_state(&self) -> Vec<u8> {
        let mut out = Vec::new();
        let s = &self.settings;
        for v in [s.gamma, s.cutoff_hz, s.height, s.mass] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&s.mode.to_le_bytes());
        let inp = &self.inputs;
        for v in [&inp.y, &inp.u, &inp.f_ext, &inp.y_dot, &inp.y_ddot] {
            for x in v.iter() {
                out.extend_from_slice(&x.to_le_bytes());
            }
        }
        for flags in [&inp.y_dot_set, &inp.y_ddot_set] {
            out.extend(flags.iter().map(|&b| b as u8));
        }
        match &self.estimator {
            Some(est) => {
                out.push(1);
                out.extend_from_slice(&est.save_state());
            }
            None => out.push(0),
        }
        out
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let (ny, nm) = (self.arm.ny, self.arm.nm);
        let n_floats = 4 + ny + nm + ny + ny + ny;
        let head = n_floats * 8 + 4 + 2 * ny + 1;
        if bytes.len() < head {
            return Err(ModelError::BadState(format!(
                "ArmStiffness state has {} bytes, at least {head} expected",
                bytes.len()
            )));
        }
        let f = |k: usize| {
            let mut a = [0u8; 8];
            a.copy_from_slice(&bytes[k * 8..k * 8 + 8]);
            f64::from_le_bytes(a)
        };
        let mut mode = [0u8; 4];
        mode.copy_from_slice(&bytes[32..36]);
        let settings = Settings {
            gamma: f(0),
            cutoff_hz: f(1),
            height: f(2),
            mass: f(3),
            mode: i32::from_le_bytes(mode),
        };
        let floats = |start: usize, n: usize| -> Vec<f64> {
            (0..n)
                .map(|k| {
                    let o = 36 + (start + k) * 8;
                    let mut a = [0u8; 8];
                    a.copy_from_slice(&bytes[o..o + 8]);
                    f64::from_le_bytes(a)
                })
                .collect()
        };
        let flags_at = n_floats * 8 + 4;
        let flag = |k: usize| bytes[flags_at + k] != 0;
        let inputs = Inputs {
            y: floats(0, ny),
            u: floats(ny, nm),
            f_ext: floats(ny + nm, ny),
            y_dot: floats(2 * ny + nm, ny),
            y_ddot: floats(3 * ny + nm, ny),
            y_dot_set: (0..ny).map(flag).collect(),
            y_ddot_set: (ny..2 * ny).map(flag).collect(),
        };
        let initialised = bytes[head - 1];
        let estimator = match initialised {
            0 if bytes.len() == head => None,
            1 if self.estimator.is_some() && self.settings == settings => {
                // Same parameters: restore in place (no rebuild).
                let mut est = self.estimator.take();
                if let Some(e) = est.as_mut() {
                    if let Err(err) = e.restore_state(&bytes[head..]) {
                        self.estimator = est;
                        return Err(ModelError::BadState(err.to_string()));
                    }
                }
                est
            }
            1 => {
                let old = self.settings;
                self.settings = settings;
                let built = Estimator::new(self.model.clone(), self.estimator_options());
                self.settings = old;
                let mut est = built.map_err(|e| ModelError::BadState(e.to_string()))?;
                est.restore_state(&bytes[head..])
                    .map_err(|e| ModelError::BadState(e.to_string()))?;
                Some(est)
            }
            _ => {
                return Err(ModelError::BadState(
                    "ArmStiffness state: bad initialisation flag or length".into(),
                ))
            }
        };
        if !(settings.mode == MODE_MIN_NORM || settings.mode == MODE_HYBRID) {
            return Err(ModelError::BadState(format!(
                "mode {} in the saved state",
                settings.mode
            )));
        }
        self.settings = settings;
        self.inputs = inputs;
        self.estimator = estimator;
        Ok(())
    }

    fn max_input_derivative_order(&self) -> u32 {
        2
    }

    fn set_input_derivative(
        &mut self,
        var: usize,
        element: usize,
        order: u32,
        value: f64,
    ) -> Result<(), ModelError> {
        let ny = self.arm.ny;
        if var != self.arm.idx.y || element >= ny || !(1..=2).contains(&order) {
            return Err(ModelError::Unsupported(format!(
                "input derivative of order {order} for {}: only y has derivatives (orders 1, 2)",
                self.name(var, element)
            )));
        }
        let inp = &mut self.inputs;
        if order == 1 {
            inp.y_dot[element] = value;
            inp.y_dot_set[element] = true;
        } else {
            inp.y_ddot[element] = value;
            inp.y_ddot_set[element] = true;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trial::{generate_trial, Trial, TrialSpec};

    /// 30 frames at the default trial's 2500 Hz frame rate, a 2 mm reach (quick in debug builds).
    fn default_trial() -> Trial {
        let spec = TrialSpec {
            duration_s: 30.0 * 1.2 / 2999.0,
            frames: 31,
            onset_s: 0.0,
            movement_s: 30.0 * 1.2 / 2999.0,
            distance_m: 0.002,
            ..TrialSpec::default()
        };
        generate_trial(&crate::model::default::default_model(), &spec).unwrap()
    }

    fn model() -> ArmStiffnessModel {
        ArmStiffnessModel::default_arm().unwrap()
    }

    fn set_frame(m: &mut ArmStiffnessModel, y: &[f64]) {
        let iy = m.idx().y;
        for (k, &v) in y.iter().enumerate() {
            m.set_float64(iy, k, v).unwrap();
        }
    }

    fn outputs(m: &ArmStiffnessModel) -> Vec<u64> {
        let i = *m.idx();
        let mut v = Vec::new();
        for var in [
            i.q,
            i.qd,
            i.tau,
            i.phi,
            i.r,
            i.r_max,
            i.kappa,
            i.torque_residual,
        ] {
            for e in 0..m.len(var) {
                v.push(m.get_float64(var, e).unwrap().to_bits());
            }
        }
        v
    }

    #[test]
    fn steps_the_trial_and_reports_forces_within_bounds() {
        let trial = default_trial();
        let mut m = model();
        set_frame(&mut m, &trial.y[0]);
        m.initialize(0.0).unwrap();
        let h = trial.time[1] - trial.time[0];
        let i = *m.idx();
        for k in 1..6 {
            set_frame(&mut m, &trial.y[k]);
            m.do_step(trial.time[k - 1], h).unwrap();
            for e in 0..m.len(i.phi) {
                let (lo, x, hi) = (
                    m.get_float64(i.phi_min, e).unwrap(),
                    m.get_float64(i.phi, e).unwrap(),
                    m.get_float64(i.phi_max, e).unwrap(),
                );
                assert!(
                    lo - 1e-6 <= x && x <= hi + 1e-6,
                    "muscle {e}: {lo} <= {x} <= {hi}"
                );
            }
        }
        let elbow = m.model.coordinate_index("elbow_rz").unwrap();
        let q = m.get_float64(i.q, elbow).unwrap();
        assert!(
            (q - trial.q[5][elbow]).abs() < 1e-3,
            "IK elbow {q} vs trial {}",
            trial.q[5][elbow]
        );
        assert!(m.get_int32(i.qp_status, 0).unwrap() <= 1);
    }

    /// The FMU's estimator options are the library's defaults without K_y (what
    /// `examples/step_instructions.rs fmu` counts), follow the parameters, and are the ones the
    /// instance's estimator was built with.
    #[test]
    fn the_estimator_runs_with_the_library_defaults_without_k_y_and_follows_the_parameters() {
        let mut m = model();
        let fmu_defaults = EstimatorOptions { cartesian_stiffness: false, ..EstimatorOptions::default() };
        assert_eq!(m.estimator_options(), fmu_defaults);
        let i = *m.idx();
        m.set_float64(i.gamma, 0, 30.0).unwrap();
        m.set_float64(i.cutoff_hz, 0, 6.0).unwrap();
        m.set_int32(i.mode, 0, MODE_HYBRID).unwrap();
        // A heavier subject of the same height: the trial's markers stay within reach.
        let (height, mass) = (m.defaults.height, m.defaults.mass * 1.1);
        m.set_float64(i.mass, 0, mass).unwrap();
        let o = m.estimator_options();
        assert_eq!((o.gamma, o.cutoff_hz, o.mode), (30.0, 6.0, QpMode::Hybrid));
        assert_eq!((o.height_m, o.mass_kg), (Some(height), Some(mass)));
        assert!(!o.cartesian_stiffness);
        set_frame(&mut m, &default_trial().y[0]);
        m.initialize(0.0).unwrap();
        assert_eq!(m.estimator().expect("initialised").options(), &o);
    }

    #[test]
    fn a_nan_marker_is_refused_by_name_and_the_next_good_step_equals_a_clean_run() {
        let trial = default_trial();
        let h = trial.time[1] - trial.time[0];
        let mut clean = model();
        let mut bad = model();
        for m in [&mut clean, &mut bad] {
            set_frame(m, &trial.y[0]);
            m.initialize(0.0).unwrap();
        }
        let iy = bad.idx().y;
        let mut y = trial.y[1];
        y[7] = f64::NAN;
        set_frame(&mut bad, &y);
        let e = bad.do_step(0.0, h).unwrap_err();
        assert!(e.recoverable);
        assert_eq!(e.last_successful_time, 0.0);
        assert!(
            e.reason.contains("y[8]") && e.reason.contains("elbow_y"),
            "{}",
            e.reason
        );
        bad.set_float64(iy, 7, trial.y[1][7]).unwrap();
        set_frame(&mut clean, &trial.y[1]);
        bad.do_step(0.0, h).unwrap();
        clean.do_step(0.0, h).unwrap();
        assert_eq!(outputs(&bad), outputs(&clean));
    }

    #[test]
    fn unreachable_markers_are_a_recoverable_discard() {
        let trial = default_trial();
        let h = trial.time[1] - trial.time[0];
        let mut m = model();
        set_frame(&mut m, &trial.y[0]);
        m.initialize(0.0).unwrap();
        let before = outputs(&m);
        let mut y = trial.y[1];
        y[0] += 2.0; // fingertip 2 m away from the rest of the arm
        set_frame(&mut m, &y);
        let e = m.do_step(0.0, h).unwrap_err();
        assert!(
            e.recoverable && e.reason.contains("unreachable"),
            "{}",
            e.reason
        );
        assert_eq!(outputs(&m), before, "state and outputs unchanged");
        set_frame(&mut m, &trial.y[1]);
        m.do_step(0.0, h).unwrap();
    }

    #[test]
    fn bad_parameters_are_rejected_at_set() {
        let mut m = model();
        let i = *m.idx();
        for (var, v) in [
            (i.gamma, 0.0),
            (i.gamma, -1.0),
            (i.cutoff_hz, f64::NAN),
            (i.mass, 0.0),
        ] {
            assert!(matches!(
                m.set_float64(var, 0, v),
                Err(ModelError::InvalidValue { .. })
            ));
        }
        let e = m.set_int32(i.mode, 0, 7).unwrap_err();
        assert!(e.to_string().contains("mode = 7"), "{e}");
        assert!(matches!(
            m.set_float64(i.phi, 0, 1.0),
            Err(ModelError::NotSettable { .. })
        ));
        m.set_int32(i.mode, 0, MODE_HYBRID).unwrap();
        assert_eq!(m.get_int32(i.mode, 0).unwrap(), MODE_HYBRID);
    }

    #[test]
    fn state_round_trip_continues_bit_identically() {
        let trial = default_trial();
        let h = trial.time[1] - trial.time[0];
        let mut m = model();
        set_frame(&mut m, &trial.y[0]);
        m.initialize(0.0).unwrap();
        set_frame(&mut m, &trial.y[1]);
        m.do_step(0.0, h).unwrap();
        let saved = m.save_state();
        set_frame(&mut m, &trial.y[2]);
        m.do_step(h, h).unwrap();
        let after = outputs(&m);
        m.restore_state(&saved).unwrap();
        set_frame(&mut m, &trial.y[2]);
        m.do_step(h, h).unwrap();
        assert_eq!(outputs(&m), after, "restored in place");
        let mut other = model();
        other.restore_state(&saved).unwrap();
        set_frame(&mut other, &trial.y[2]);
        other.do_step(h, h).unwrap();
        assert_eq!(outputs(&other), after);
        assert!(matches!(
            other.restore_state(&saved[..10]),
            Err(ModelError::BadState(_))
        ));
        m.reset();
        assert!(m.estimator().is_none());
    }

    #[test]
    fn a_small_model_initialises_and_steps_at_its_default_pose() {
        // The fixture's Table-C-like lengths do not fit its paths: "mono" is shorter than its
        // tendon at the default pose, and starting is refused by name. With its lengths fitted
        // (`armstiff model --fit-lengths`) it starts and steps.
        let raw = include_str!("../../tests/model_fixtures/test_arm.json");
        let mut m = ArmStiffnessModel::from_json(raw).unwrap();
        let e = m.initialize(0.0).unwrap_err().to_string();
        assert!(e.contains("mono") && e.contains("too short for its tendon"), "{e}");
        let unfitted = Model::from_json_str(raw).unwrap();
        let fits = crate::model::length_fit::fit_length_scales::<Vec<f64>>(&unfitted, &[]).unwrap();
        let text = serde_json::to_string(&crate::model::length_fit::with_length_scales(&unfitted.spec, &fits)).unwrap();
        let mut m = ArmStiffnessModel::from_json(&text).unwrap();
        m.initialize(0.0).unwrap();
        let i = *m.idx();
        for k in 0..3 {
            m.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let q0 = m.model.default_q();
        for (e, q) in q0.iter().enumerate() {
            assert!((m.get_float64(i.q, e).unwrap() - q).abs() < 1e-6, "q[{e}]");
        }
        assert_eq!(m.model_data(), text.as_bytes());
    }

    #[test]
    fn input_derivatives_of_y_replace_the_differentiator_once_complete() {
        let trial = default_trial();
        let h = trial.time[1] - trial.time[0];
        let mut with = model();
        let mut without = model();
        for m in [&mut with, &mut without] {
            set_frame(m, &trial.y[0]);
            m.initialize(0.0).unwrap();
        }
        let i = *with.idx();
        assert_eq!(with.max_input_derivative_order(), 2);
        assert!(matches!(
            with.set_input_derivative(i.u, 0, 1, 1.0),
            Err(ModelError::Unsupported(_))
        ));
        for k in 0..15 {
            with.set_input_derivative(i.y, k, 1, 0.0).unwrap();
            with.set_input_derivative(i.y, k, 2, 0.0).unwrap();
        }
        for k in 1..4 {
            set_frame(&mut with, &trial.y[k]);
            set_frame(&mut without, &trial.y[k]);
            with.do_step(trial.time[k - 1], h).unwrap();
            without.do_step(trial.time[k - 1], h).unwrap();
        }
        // ẏ = 0 given by the importer maps to q̇ = 0; the differentiator sees the motion.
        let qd = |m: &ArmStiffnessModel| {
            (0..15)
                .map(|e| m.get_float64(i.qd, e).unwrap().abs())
                .sum::<f64>()
        };
        assert_eq!(qd(&with), 0.0);
        assert!(qd(&without) > 0.0);
    }
}
