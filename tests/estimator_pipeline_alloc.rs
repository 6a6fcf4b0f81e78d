//! `Estimator::step` allocates nothing after `new` outside Clarabel. Clarabel allocates its
//! internal timer once per solve (see tests/qp_alloc.rs), and up to one block more in some
//! solves: frame 1005 below, after the jump from frame 2, falls back to Clarabel for both
//! forms (the equality form barely out of reach) and costs 4 blocks, 1616 B, for the 2 solves.
//! So at most 2 allocations and 1 KiB per Clarabel solve, and none in a step the active-set
//! fast path solves.
use armstiff::estimator::pipeline::{default_trial_excitations, Estimator, EstimatorOptions, StepInput};
use armstiff::model::default::default_model;
use armstiff::trial::default_trial;

#[path = "support/counting_alloc.rs"]
mod counting_alloc;

#[global_allocator]
static GLOBAL: counting_alloc::Counting = counting_alloc::Counting;

#[test]
fn estimator_step_allocates_only_inside_clarabel() {
    let trial = default_trial();
    let u = default_trial_excitations(&default_model(), &trial);
    let mut e = Estimator::new(default_model(), EstimatorOptions::default()).expect("estimator");
    let input = |k: usize| StepInput { y: &trial.y[k], u: &u[k], f_ext: None, y_dot: None, y_ddot: None };
    for k in 0..3 {
        e.step(if k == 0 { 0.0 } else { trial.time[k] - trial.time[k - 1] }, &input(k)).expect("warm-up");
    }
    // Mid-movement frames, and one with an external force.
    let f_ext = vec![1.0; e.ny()];
    for k in 1000..1006 {
        let h = trial.time[k] - trial.time[k - 1];
        let inp = if k == 1003 { StepInput { f_ext: Some(&f_ext), ..input(k) } } else { input(k) };
        let mut solves = 0;
        let (allocs, bytes) = counting_alloc::count(|| {
            solves = e.step(h, &inp).expect("step").qp_solves;
        });
        assert!(allocs <= 2 * solves as usize, "frame {k}: {allocs} allocations ({bytes} B) for {solves} Clarabel solves");
        assert!(bytes <= 1024 * solves as usize, "frame {k}: {bytes} B");
    }
}
