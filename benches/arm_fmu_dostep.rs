//! Cost of one `fmi2DoStep` of ArmStiffness (default arm model, 15 coordinates,
//! 39 muscles) at the default trial's frame rate (h = 1.2 s / 2999 = 0.4 ms),
//! through the exported C functions as an importer calls them. Each iteration
//! sets the next frame of the reaching trial (y and the synthetic excitations u;
//! the frames run forward then backward so consecutive inputs stay one frame apart), and the
//! same frames held for four steps of 0.1 ms each (a zero-order hold).
use std::hint::black_box;

use armstiff::arm_fmu::ArmStiffnessModel;
use armstiff::cosim::CoSimModel;
use armstiff::estimator::pipeline::default_trial_excitations;
use armstiff::fmi::fmi2::*;
use armstiff::fmi::types::*;
use armstiff::fmu_models::{token, ModelKind};
use armstiff::model::default::default_model;
use armstiff::trial::default_trial;
use criterion::{criterion_group, criterion_main, Criterion};

mod common;

/// The trial's inputs and where they go.
struct Frames<'a> {
    y: &'a [[f64; 15]],
    u: &'a [Vec<f64>],
    y_vrs: &'a [u32],
    u_vrs: &'a [u32],
    /// The trial's frame step, s.
    h: f64,
}

impl Frames<'_> {
    /// Sets frame k's y and u.
    unsafe fn set(&self, comp: Fmi2Component, k: usize) {
        fmi2SetReal(comp, self.y_vrs.as_ptr(), 15, self.y[k].as_ptr());
        fmi2SetReal(comp, self.u_vrs.as_ptr(), 39, self.u[k].as_ptr());
    }
}

/// An instance initialised at frame 0 and stepped through frames 1..=last at the trial's step;
/// returns it with its time, s. NULL resource location: the embedded default model, found by
/// its GUID.
unsafe fn approach(guid: &str, frames: &Frames<'_>, last: usize) -> (common::Instance, f64) {
    let inst = common::instantiate(guid);
    let comp = inst.comp;
    frames.set(comp, 0);
    assert_eq!(fmi2EnterInitializationMode(comp), Fmi2Status::Ok);
    assert_eq!(fmi2ExitInitializationMode(comp), Fmi2Status::Ok);
    let mut t = 0.0;
    for k in 1..=last {
        frames.set(comp, k);
        assert_eq!(fmi2DoStep(comp, t, frames.h, 1), Fmi2Status::Ok, "approach frame {k}");
        t += frames.h;
    }
    (inst, t)
}

fn bench(c: &mut Criterion) {
    let trial = default_trial();
    let excitations = default_trial_excitations(&default_model(), &trial);
    let h = trial.time[1] - trial.time[0];
    let model = ArmStiffnessModel::default_arm().expect("default ArmStiffness model");
    let idx = *model.idx();
    let table = model.variables().clone();
    let y_vrs: Vec<u32> = (0..15).map(|k| table.fmi2_vr(idx.y, k)).collect();
    let u_vrs: Vec<u32> = (0..39).map(|k| table.fmi2_vr(idx.u, k)).collect();
    let elbow = default_model().coordinate_index("elbow_rz").expect("elbow_rz");
    let r_elbow = table.fmi2_vr(idx.r, elbow * 15 + elbow);
    let guid = token(ModelKind::ArmStiffness, &model);
    let frames = Frames { y: &trial.y, u: &excitations, y_vrs: &y_vrs, u_vrs: &u_vrs, h };
    // The whole trial (forward then backward: the backward half is a different, time-reversed
    // motion), and frames 1201–1599 forward only, rewound by fmi2SetFMUstate as
    // `estimator_step` rewinds its estimator, so that the two benches compare like for like.
    for (label, lo, hi) in [
        ("ArmStiffness fmi2SetReal(y, u) + fmi2DoStep h=0.4ms", 0usize, trial.time.len() - 1),
        ("ArmStiffness fmi2SetReal(y, u) + fmi2DoStep h=0.4ms frames 1201-1599", 1200, 1600),
    ] {
        unsafe {
            let (inst, mut t) = approach(&guid, &frames, lo);
            let comp = inst.comp;
            let rewind = lo > 0;
            let mut saved: Fmi2FmuState = std::ptr::null_mut();
            if rewind {
                assert_eq!(fmi2GetFMUstate(comp, &mut saved), Fmi2Status::Ok);
            }
            let t_lo = t;
            let mut k = lo;
            let mut forward = true;
            let mut r = [0.0];
            c.bench_function(label, |b| {
                b.iter(|| {
                    if rewind && k + 1 == hi {
                        assert_eq!(fmi2SetFMUstate(comp, saved), Fmi2Status::Ok);
                        k = lo;
                        t = t_lo;
                    }
                    if forward && k == hi {
                        forward = false;
                    } else if !forward && k == lo {
                        forward = true;
                    }
                    k = if forward { k + 1 } else { k - 1 };
                    frames.set(comp, k);
                    let s = fmi2DoStep(comp, black_box(t), h, 1);
                    assert_eq!(s, Fmi2Status::Ok, "frame {k}");
                    t += h;
                    fmi2GetReal(comp, [r_elbow].as_ptr(), 1, r.as_mut_ptr());
                    black_box(r[0])
                })
            });
            if rewind {
                fmi2FreeFMUstate(comp, &mut saved);
            }
            fmi2FreeInstance(comp);
        }
    }
    // Frames 1201–1599 with each frame's markers and excitations held for HOLD communication
    // steps of h/HOLD (a zero-order hold of the 2500 Hz stream by an importer stepping at 10 kHz),
    // rewound at frame 1600: the held steps reuse the model evaluation at their q (README, "Held
    // inputs"), the first step of each frame does not.
    const HOLD: usize = 4;
    unsafe {
        let (inst, mut t) = approach(&guid, &frames, 1200);
        let comp = inst.comp;
        let mut saved: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(comp, &mut saved), Fmi2Status::Ok);
        let (t_lo, step) = (t, h / HOLD as f64);
        let mut held = 0usize;
        let mut r = [0.0];
        c.bench_function("ArmStiffness fmi2SetReal(y, u) + fmi2DoStep h=0.1ms, inputs held 4 steps, frames 1201-1599", |b| {
            b.iter(|| {
                if held == 399 * HOLD {
                    assert_eq!(fmi2SetFMUstate(comp, saved), Fmi2Status::Ok);
                    held = 0;
                    t = t_lo;
                }
                let k = 1201 + held / HOLD;
                frames.set(comp, k);
                let s = fmi2DoStep(comp, black_box(t), step, 1);
                assert_eq!(s, Fmi2Status::Ok, "frame {k}, held step {}", held % HOLD);
                t += step;
                held += 1;
                fmi2GetReal(comp, [r_elbow].as_ptr(), 1, r.as_mut_ptr());
                black_box(r[0])
            })
        });
        fmi2FreeFMUstate(comp, &mut saved);
        fmi2FreeInstance(comp);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
