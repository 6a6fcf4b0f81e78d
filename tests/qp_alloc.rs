//! Heap allocations per step of the force QP, counted by a global allocator.
//!
//! Our own code (validation, scaling, data updates) must not allocate. Clarabel 0.11 itself
//! allocates one block (404 B at this size) per call of its `solve`: `Info::reset` calls
//! `Timers::reset_timer("solve")`, which clears the nested timer maps, and the first
//! `start_as_current` of the next solve re-creates one of them (found with a backtrace-printing
//! allocator; Clarabel's timers cannot be switched off from its public API). So a reachable
//! step (one Clarabel solve) costs one allocation and a penalised step (two solves) two.
use armstiff::estimator::qp::{ForceSolver, ForceSolverConfig, QpMode, QpProblem, QpStatus};
#[path = "support/arm_sized.rs"]
mod arm_sized;
#[path = "support/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::count;

#[global_allocator]
static GLOBAL: counting_alloc::Counting = counting_alloc::Counting;

#[test]
fn force_qp_allocations_per_step() {
    let mut rng = arm_sized::Rng(11);
    let steps: Vec<_> = (0..6).map(|_| arm_sized::step(&mut rng)).collect();
    for mode in [QpMode::MinNorm, QpMode::Hybrid] {
        let phi0 = steps[0].phi0.clone();
        let mut solver =
            ForceSolver::new(arm_sized::MUSCLES, arm_sized::COORDS, &ForceSolverConfig::new(mode, phi0)).expect("new");
        let mut per_step = Vec::new();
        for (n, s) in steps.iter().enumerate() {
            let big: Vec<f64> = s.torque.iter().map(|t| 1e4 * t.signum() * t.abs().max(1.0)).collect();
            // Even steps reachable, odd steps not, so both Clarabel problems are exercised.
            let torque = if n % 2 == 0 { &s.torque } else { &big };
            let p = QpProblem { moment_arms: &s.r, torque, phi_min: &s.lo, phi_max: &s.hi, phi_emg: Some(&s.emg) };
            let mut status = None;
            let counted = count(|| {
                status = Some(solver.solve(&p).expect("solve").status);
            });
            let expected_penalised = n % 2 == 1;
            assert_eq!(matches!(status, Some(QpStatus::Penalised(_))), expected_penalised, "step {n}: {status:?}");
            per_step.push(counted);
        }
        eprintln!("{mode:?}: (allocations, bytes) per solve = {per_step:?}");
        // Steps 2.. come after both forms have run once: one allocation per Clarabel solve.
        for (n, &(allocs, bytes)) in per_step.iter().enumerate().skip(2) {
            let clarabel_solves = if n % 2 == 0 { 1 } else { 2 };
            assert_eq!(allocs, clarabel_solves, "{mode:?} step {n}: {allocs} allocations ({bytes} B)");
            assert!(bytes <= 1024 * clarabel_solves, "{mode:?} step {n}: {bytes} B");
        }
    }
}
