//! One line per step of the default trial through `Estimator::step`, forward then backward as the
//! doStep bench plays it: step, frame, and an FNV-1a hash of the bits of every output (q, q̇, q̈, T,
//! Φ and its bounds, Φ_emg, R, R_min, R_max, the Cartesian stiffness, the joint PT values and the
//! step scalars). A change meant to leave the results bit for bit as they were (a speed-up) is
//! checked by `cmp` of this output before and after it (README, "Speed").
use armstiff::estimator::pipeline::{default_trial_excitations, Estimator, EstimatorOptions, StepInput};
fn main() {
    let trial = armstiff::trial::default_trial();
    let model = armstiff::model::default::default_model();
    let u = default_trial_excitations(&model, &trial);
    let h = trial.time[1] - trial.time[0];
    let mut est = Estimator::new(model, EstimatorOptions::default()).expect("estimator on the default model");
    let n = trial.time.len();
    let frames: Vec<usize> = (0..n).chain((0..n - 1).rev()).collect();
    for (s, &k) in frames.iter().enumerate() {
        let o = est.step(if s == 0 { 0.0 } else { h }, &StepInput { y: &trial.y[k], u: &u[k], f_ext: None, y_dot: None, y_ddot: None }).expect("estimator step on the default trial");
        let mut hsh: u64 = 0xcbf29ce484222325;
        let mut eat = |v: f64| { hsh ^= v.to_bits(); hsh = hsh.wrapping_mul(0x100000001b3); };
        for v in o.q.iter().chain(&o.qd).chain(&o.qdd).chain(&o.tau).chain(&o.phi).chain(&o.phi_min).chain(&o.phi_max).chain(&o.phi_emg) { eat(*v); }
        for v in o.r.iter().chain(o.r_min.iter()).chain(o.r_max.iter()).chain(o.k_cartesian.iter()) { eat(*v); }
        for p in &o.joint_pt { eat(p.kappa); eat(p.c_crit_low); eat(p.c_crit_high); eat(p.damping_ratio); eat(p.natural_frequency); }
        eat(o.torque_residual); eat(o.ik_residual); eat(o.cond_w); eat(o.qp_status as f64); eat(o.qp_solves as f64);
        println!("{s} {k} {hsh:016x}");
    }
}
