//! The default reaching trial (src/trial.rs): timing, minimum-jerk profile,
//! consistency with the model's forward and inverse kinematics, the CSV.
use armstiff::kinematics::ik::IkOptions;
use armstiff::model::default::default_model;
use armstiff::trial::{default_trial, Trial};

fn fingertip(t: &Trial, k: usize) -> [f64; 3] {
    [t.y[k][0], t.y[k][1], t.y[k][2]]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn trial_has_3000_frames_over_1_2_s() {
    let t = default_trial();
    assert_eq!(t.time.len(), 3000);
    assert_eq!(t.y.len(), 3000);
    assert_eq!(t.q.len(), 3000);
    assert_eq!(t.time[0], 0.0);
    assert!((t.time[2999] - 1.2).abs() < 1e-12);
    assert!(t.time.windows(2).all(|w| w[1] > w[0]));
}

#[test]
fn fingertip_follows_a_straight_sagittal_min_jerk_path() {
    let t = default_trial();
    let s = &t.spec;
    let p0 = fingertip(&t, 0);
    let pn = fingertip(&t, t.time.len() - 1);
    // Amplitude D, along the thorax x–z plane (y constant), going forward and down.
    assert!((dist(p0, pn) - s.distance_m).abs() < 1e-9, "amplitude {}", dist(p0, pn));
    assert!(pn[0] > p0[0] + 0.2 && pn[2] < p0[2]);
    for k in 0..t.time.len() {
        let p = fingertip(&t, k);
        assert!((p[1] - p0[1]).abs() < 1e-9, "frame {k} leaves the sagittal plane");
        assert!(dist(p, t.fingertip_target_m[k]) < 1e-9, "frame {k} off target");
    }
    // Rest before onset and after onset + T.
    for k in 0..t.time.len() {
        let tk = t.time[k];
        if tk <= s.onset_s {
            assert!(dist(fingertip(&t, k), p0) < 1e-12, "moves before onset at {tk}");
        }
        if tk >= s.onset_s + s.movement_s {
            assert!(dist(fingertip(&t, k), pn) < 1e-12, "moves after the end at {tk}");
        }
    }
    // Peak speed 1.875·D/T at mid-movement (Flash & Hogan 1985), by central differences.
    let mut peak = 0.0_f64;
    let mut t_peak = 0.0;
    for k in 1..t.time.len() - 1 {
        let v = dist(fingertip(&t, k + 1), fingertip(&t, k - 1)) / (t.time[k + 1] - t.time[k - 1]);
        if v > peak {
            peak = v;
            t_peak = t.time[k];
        }
    }
    let expected = 1.875 * s.distance_m / s.movement_s;
    assert!((peak - expected).abs() < 1e-4 * expected, "peak speed {peak} vs {expected}");
    assert!((t_peak - (s.onset_s + 0.5 * s.movement_s)).abs() < 1e-3, "peak at {t_peak}");
}

#[test]
fn inverse_kinematics_of_every_frame_recovers_q() {
    let model = default_model();
    let t = default_trial();
    let mut ws = model.ik_workspace();
    // Tight tolerances: with cond(W) ~ 1e3 a residual of 1e-10 leaves q uncertain by ~1e-7.
    let opts = IkOptions { residual_tolerance: 1e-14, step_tolerance: 1e-15, compute_condition: true, ..IkOptions::default() };
    let mut q = t.q[0].to_vec();
    let mut worst = 0.0_f64;
    let (mut cond_min, mut cond_max) = (f64::INFINITY, 0.0_f64);
    for k in 0..t.time.len() {
        let report = model.inverse_kinematics(&t.y[k], &mut q, &opts, &mut ws).expect("IK converges");
        assert!(report.converged, "frame {k}: {report:?}");
        for (qc, tc) in q.iter().zip(&t.q[k]) {
            worst = worst.max((qc - tc).abs());
        }
        cond_min = cond_min.min(report.cond_w);
        cond_max = cond_max.max(report.cond_w);
    }
    eprintln!("IK along the trial: worst |q - q_trial| = {worst:.2e}; cond(W) {cond_min:.0} ... {cond_max:.0}");
    assert!(worst < 1e-9, "IK recovers q to {worst:e}");
    // W is square (15 × 15) and well conditioned along the whole trial (mixed
    // units m and rad; see tests/default_model_kinematics.rs for the bound).
    assert!(cond_max < 2.0e3, "cond(W) up to {cond_max}");
}

#[test]
fn csv_has_the_header_names_and_parses() {
    let t = default_trial();
    let mut buf = Vec::new();
    t.write_csv(&mut buf).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mut expected = vec!["time".to_string()];
    expected.extend((1..=15).map(|i| format!("y[{i}]")));
    assert_eq!(header, expected);
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse::<f64>().expect("a number")).collect()).collect();
    assert_eq!(rows.len(), 3000);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 16);
        assert_eq!(r[0], t.time[k]);
        for i in 0..15 {
            assert_eq!(r[i + 1], t.y[k][i], "frame {k} y[{}] does not round-trip", i + 1);
        }
    }
}
