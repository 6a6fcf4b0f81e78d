//! The exact propagator over random parameters and steps.
use armstiff::pt::{Propagator, PtParams, PtState};
use proptest::prelude::*;

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|e| 10f64.powf(e))
}

fn max_abs(s: &PtState) -> f64 {
    s.x.abs().max(s.v.abs()).max(s.z.abs())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn one_step_of_h_equals_two_of_h_over_2(
        m in log_uniform(1e-4, 1e4), kp in log_uniform(1e-4, 1e4), ks in log_uniform(1e-4, 1e4), cp in log_uniform(1e-4, 1e4),
        h in log_uniform(1e-5, 1e-1), x in -1.0f64..1.0, v in -1.0f64..1.0, z in -1.0f64..1.0, tau in -1.0f64..1.0, fa in -1.0f64..1.0,
    ) {
        let p = PtParams::new(m, kp, ks, cp).unwrap();
        let s0 = PtState::new(x, v, z);
        let big = Propagator::new(&p, h).unwrap();
        let half = Propagator::new(&p, h / 2.0).unwrap();
        let a = big.step(&s0, tau, fa);
        let b = half.step(&half.step(&s0, tau, fa), tau, fa);
        // Relative to the size of the state and of the input's effect on it.
        let scale = max_abs(&a).max(max_abs(&s0)).max(max_abs(&big.step(&PtState::default(), tau, fa)));
        let d = PtState::new(a.x - b.x, a.v - b.v, a.z - b.z);
        prop_assert!(max_abs(&d) <= 1e-12 * scale, "{p:?} h={h}: {a:?} vs {b:?}");
    }
}
