//! Synthetic estimator data of the real size (39 muscles, 15 coordinates, the last 3
//! prismatic), shared by the allocation test and the benchmark through `#[path]`.
#![allow(dead_code)]
use nalgebra::DMatrix;

pub const MUSCLES: usize = 39;
pub const COORDS: usize = 15;

/// splitmix64, so the data are the same on every run.
pub struct Rng(pub u64);

impl Rng {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// One step's worth of data with a reachable torque.
pub struct Step {
    pub r: DMatrix<f64>,
    pub phi0: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
    pub emg: Vec<f64>,
    pub torque: Vec<f64>,
    pub x0: Vec<f64>,
    pub h: Vec<DMatrix<f64>>,
}

/// The coordinates muscle i crosses (the same in every step).
pub fn crossings() -> Vec<Vec<usize>> {
    (0..MUSCLES).map(|i| (0..3).map(|c| (i * 7 + c * 5) % COORDS).collect()).collect()
}

pub fn step(rng: &mut Rng) -> Step {
    let (m, k) = (MUSCLES, COORDS);
    let mut r = DMatrix::zeros(m, k);
    for (i, cross) in crossings().iter().enumerate() {
        for &j in cross {
            let sign = if rng.uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
            let mag = if j >= 12 { rng.uniform(0.1, 0.9) } else { rng.uniform(0.005, 0.05) };
            r[(i, j)] = sign * mag;
        }
    }
    let phi0: Vec<f64> = (0..m).map(|_| rng.uniform(100.0, 1500.0)).collect();
    let lo: Vec<f64> = phi0.iter().map(|p| p * rng.uniform(0.0, 0.05)).collect();
    let hi: Vec<f64> = phi0.iter().map(|p| p * rng.uniform(0.3, 1.0)).collect();
    let emg: Vec<f64> = (0..m).map(|i| rng.uniform(lo[i], hi[i])).collect();
    let feas: Vec<f64> = (0..m).map(|i| rng.uniform(lo[i], hi[i])).collect();
    let torque: Vec<f64> = (0..k).map(|j| (0..m).map(|i| r[(i, j)] * feas[i]).sum()).collect();
    let x0: Vec<f64> = (0..m).map(|_| rng.uniform(0.05, 0.3)).collect();
    let h = (0..m)
        .map(|_| {
            let a = DMatrix::from_fn(k, k, |_, _| rng.uniform(-0.01, 0.01));
            &a + a.transpose()
        })
        .collect();
    Step { r, phi0, lo, hi, emg, torque, x0, h }
}
