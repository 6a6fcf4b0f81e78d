//! A fixed amount of arithmetic timed before, between and after the `doStep` benches, so that a
//! slow run can be told from a slow step. On a VM whose host shares the physical core with other
//! tenants, a run slows by up to 3.6× with nothing running in the guest and no steal time counted,
//! and this kernel slows with it (README, "Speed"): its median says how much of the core the run
//! had.
//!
//! Sixteen independent multiply-add chains keep the floating-point units as busy as the
//! estimator does (it retires 3–4 instructions a cycle) and touch no memory, so the kernel's time
//! depends on nothing but the clock and the share of the core the guest gets.
use std::hint::black_box;

/// Iterations of one call: about 0.17 ms on an idle core of this machine kind.
pub const ITERATIONS: usize = 100_000;

/// Runs the sixteen chains for `iterations` steps and returns their sum (for `black_box`).
pub fn multiply_add_chains(iterations: usize) -> f64 {
    let mut x = [0.0f64; 16];
    for (j, v) in x.iter_mut().enumerate() {
        *v = 1.0 + j as f64 * 1e-3;
    }
    // Opaque factors: the compiler cannot fold the chains.
    let (a, b) = (black_box(1.000_000_1), black_box(1e-9));
    for _ in 0..iterations {
        for v in &mut x {
            *v = *v * a + b;
        }
    }
    x.iter().sum()
}
