//! The stiffness assembly and the Cartesian congruence allocate nothing per step.
use armstiff::estimator::stiffness::{CartesianInput, CartesianStiffness, StiffnessAssembler, StiffnessInput};
use nalgebra::DMatrix;

#[path = "support/arm_sized.rs"]
mod arm_sized;
#[path = "support/counting_alloc.rs"]
mod counting_alloc;

#[global_allocator]
static GLOBAL: counting_alloc::Counting = counting_alloc::Counting;

#[test]
fn stiffness_steps_do_not_allocate() {
    let mut rng = arm_sized::Rng(12);
    let s = arm_sized::step(&mut rng);
    let k = arm_sized::COORDS;
    let mut asm = StiffnessAssembler::new(arm_sized::MUSCLES, k);
    let inp = StiffnessInput {
        moment_arms: &s.r,
        hessians: &s.h,
        phi: &s.emg,
        phi_min: &s.lo,
        phi_max: &s.hi,
        x0: &s.x0,
        gamma: 23.4,
    };
    let w = DMatrix::from_fn(k, k, |i, j| if i == j { 1.0 } else { 0.01 * ((i * 3 + j) % 7) as f64 });
    let hy: Vec<DMatrix<f64>> = s.h[..k].to_vec();
    let f = vec![1.0; k];
    let mut cart = CartesianStiffness::new(k);
    asm.assemble(&inp).expect("assemble");
    let counted = counting_alloc::count(|| {
        for _ in 0..3 {
            asm.assemble(&inp).expect("assemble");
            let ci = CartesianInput { joint_stiffness: asm.joint(), jacobian: &w, marker_hessians: &hy, external_force: &f };
            cart.compute(&ci).expect("cartesian");
        }
    });
    assert_eq!(counted, (0, 0), "allocations (count, bytes) in three assemblies + congruences");
}
