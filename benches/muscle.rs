//! One step of all 39 Table C muscles × 3 activation cases at h = 0.4 ms (the
//! trial's frame interval: 3000 frames in 1.2 s).
use std::hint::black_box;

use armstiff::muscle::table_c::table_c;
use armstiff::muscle::{MuscleBank, MuscleOptions, MuscleParams};
use criterion::{criterion_group, criterion_main, Criterion};

fn bench_step(c: &mut Criterion) {
    let muscles = table_c();
    let named: Vec<(&str, &MuscleParams)> = muscles.iter().map(|(n, p)| (*n, p)).collect();
    let mut bank = MuscleBank::new_named(&named, MuscleOptions::default()).expect("Table C is valid");
    let n = muscles.len();
    let h = 4e-4;
    // A reach-like history: each path ±5 % of x₀ at 0.8 Hz about x₀ + x₀ᵀ, excitation 0.1…0.6.
    let frames = 3000;
    let w = 2.0 * std::f64::consts::PI * 0.8;
    let mut lengths = vec![vec![0.0; n]; frames];
    let mut velocities = vec![vec![0.0; n]; frames];
    let mut excitations = vec![vec![0.0; n]; frames];
    for f in 0..frames {
        let t = f as f64 * h;
        for (i, (_, p)) in muscles.iter().enumerate() {
            let a = 0.05 * p.optimal_fascicle_length_m;
            let phase = i as f64 * 0.3;
            lengths[f][i] = p.optimal_fascicle_length_m + p.tendon_length_m + a * (w * t + phase).sin();
            velocities[f][i] = a * w * (w * t + phase).cos();
            excitations[f][i] = 0.35 + 0.25 * (0.5 * w * t + phase).sin();
        }
    }
    bank.step(&lengths[0], &velocities[0], &excitations[0], h).unwrap();
    let mut f = 1;
    c.bench_function("muscle_bank_step_39x3_h0.4ms", |b| {
        b.iter(|| {
            let r = bank.step(&lengths[f], &velocities[f], &excitations[f], black_box(h)).unwrap();
            f = if f + 1 == frames { 1 } else { f + 1 };
            black_box(r);
            black_box(bank.force()[0]);
        })
    });
}

criterion_group!(benches, bench_step);
criterion_main!(benches);
