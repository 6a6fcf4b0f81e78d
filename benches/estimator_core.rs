//! One force-QP solve at the arm's size (39 muscles, 15 coordinates) in both modes, reachable
//! and out-of-reach torques, and one stiffness assembly (R, R_min, R_max).
use armstiff::estimator::qp::{ForceSolver, ForceSolverConfig, QpMode, QpProblem};
use armstiff::estimator::stiffness::{StiffnessAssembler, StiffnessInput};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

#[path = "../tests/support/arm_sized.rs"]
mod arm_sized;

fn qp(c: &mut Criterion) {
    let mut rng = arm_sized::Rng(31);
    let s = arm_sized::step(&mut rng);
    let big: Vec<f64> = s.torque.iter().map(|t| 3.0 * t.signum() * t.abs().max(1.0)).collect();
    for (name, mode) in [("min_norm", QpMode::MinNorm), ("hybrid", QpMode::Hybrid)] {
        // Dense moment-arm block, and the declared 3 crossings per muscle.
        for (pattern, crossings) in [("dense", None), ("crossings", Some(arm_sized::crossings()))] {
            let cfg = ForceSolverConfig { crossings, ..ForceSolverConfig::new(mode, s.phi0.clone()) };
            let mut solver = ForceSolver::new(arm_sized::MUSCLES, arm_sized::COORDS, &cfg).expect("new");
            for (label, torque) in [("reachable", &s.torque), ("unreachable", &big)] {
                let p = QpProblem { moment_arms: &s.r, torque, phi_min: &s.lo, phi_max: &s.hi, phi_emg: Some(&s.emg) };
                c.bench_function(&format!("qp_39x15_{name}_{pattern}_{label}"), |b| {
                    b.iter(|| black_box(solver.solve(black_box(&p)).expect("solve")))
                });
            }
        }
    }
}

fn stiffness(c: &mut Criterion) {
    let mut rng = arm_sized::Rng(32);
    let s = arm_sized::step(&mut rng);
    let mut asm = StiffnessAssembler::new(arm_sized::MUSCLES, arm_sized::COORDS);
    let inp = StiffnessInput {
        moment_arms: &s.r,
        hessians: &s.h,
        phi: &s.emg,
        phi_min: &s.lo,
        phi_max: &s.hi,
        x0: &s.x0,
        gamma: 23.4,
    };
    c.bench_function("stiffness_assembly_39x15", |b| b.iter(|| asm.assemble(black_box(&inp)).expect("assemble")));
}

criterion_group!(benches, qp, stiffness);
criterion_main!(benches);
