//! arm26 imported from ../shared/models/arm26.osim against OpenSim 4.6's own
//! figures in ../shared/reference (arm26_reference.csv, arm26_frames.csv).
mod common;
use armstiff::osim::{kinematics::body_poses, moment_arms_fd, muscle_length, read_osim, ImportOptions, OsimModel, PathWorkspace};

/// 0.1 mm, the tolerance of issue 7.
const TOL_M: f64 = 1e-4;

fn load() -> Option<OsimModel> {
    let dir = common::shared_dir()?;
    let (m, report) = read_osim(dir.join("models/arm26.osim"), ImportOptions::default()).expect("arm26 imports without allow_unsupported");
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    Some(m)
}

fn pose(m: &OsimModel, shoulder_deg: f64, elbow_deg: f64) -> Vec<f64> {
    let mut q = m.default_q();
    q[m.coordinate_index("r_shoulder_elev").unwrap()] = shoulder_deg.to_radians();
    q[m.coordinate_index("r_elbow_flex").unwrap()] = elbow_deg.to_radians();
    q
}

fn col(h: &[String], n: &str) -> usize {
    h.iter().position(|x| x == n).unwrap_or_else(|| panic!("column {n}"))
}

#[test]
fn arm26_structure_is_imported() {
    let Some(m) = load() else { return };
    assert_eq!(m.bodies.len(), 3);
    assert_eq!(m.coordinates.iter().map(|c| c.name.as_str()).collect::<Vec<_>>(), ["r_shoulder_elev", "r_elbow_flex"]);
    assert_eq!(m.muscles.len(), 6);
    assert_eq!(m.wrap_objects.len(), 4);
    let (h, rows) = common::read_reference_csv("arm26_muscles.csv").unwrap();
    for r in rows {
        let mu = &m.muscles[m.muscle_index(&r[0]).unwrap()];
        assert_eq!(mu.type_name, r[col(&h, "muscle_class")]);
        assert!((mu.max_isometric_force_n - r[col(&h, "max_isometric_force_N")].parse::<f64>().unwrap()).abs() < 1e-9);
        assert!((mu.optimal_fiber_length_m - r[col(&h, "optimal_fiber_length_m")].parse::<f64>().unwrap()).abs() < 1e-12);
        assert!((mu.tendon_slack_length_m - r[col(&h, "tendon_slack_length_m")].parse::<f64>().unwrap()).abs() < 1e-12);
        assert!((mu.pennation_angle_rad - r[col(&h, "pennation_angle_at_optimal_rad")].parse::<f64>().unwrap()).abs() < 1e-9);
    }
}

#[test]
fn arm26_body_frames_match_opensim() {
    let Some(m) = load() else { return };
    let (h, rows) = common::read_reference_csv("arm26_frames.csv").unwrap();
    let mut poses = Vec::new();
    for r in &rows {
        let f = |n: &str| r[col(&h, n)].parse::<f64>().unwrap();
        let q = pose(&m, f("shoulder_deg"), f("elbow_deg"));
        body_poses(&m, &q, &mut poses);
        let b = m.body_index(&r[col(&h, "body")]).unwrap();
        let p = poses[b].translation.vector;
        let rot = poses[b].rotation.to_rotation_matrix();
        for (i, n) in ["x_m", "y_m", "z_m"].iter().enumerate() {
            assert!((p[i] - f(n)).abs() < 1e-9, "{} {n}: {} vs {}", r[3], p[i], f(n));
        }
        for i in 0..3 {
            for j in 0..3 {
                let v = f(&format!("R{i}{j}"));
                assert!((rot[(i, j)] - v).abs() < 1e-9, "{} R{i}{j}", r[3]);
            }
        }
    }
}

#[test]
fn arm26_lengths_and_moment_arms_match_opensim_within_0p1_mm() {
    let Some(m) = load() else { return };
    let (h, rows) = common::read_reference_csv("arm26_reference.csv").unwrap();
    let mut ws = PathWorkspace::new();
    let mut ma = vec![0.0; 2];
    let (ish, iel) = (m.coordinate_index("r_shoulder_elev").unwrap(), m.coordinate_index("r_elbow_flex").unwrap());
    let mut worst = (0.0f64, 0.0f64);
    let mut failures = Vec::new();
    for r in &rows {
        let f = |n: &str| r[col(&h, n)].parse::<f64>().unwrap();
        let q = pose(&m, f("shoulder_deg"), f("elbow_deg"));
        let name = &r[col(&h, "muscle")];
        let mi = m.muscle_index(name).unwrap();
        let st = muscle_length(&m, mi, &q, &mut ws);
        let dl = (st.length_m - f("length_m")).abs();
        let wraps = armstiff::osim::path::active_wrap_names(&m, &ws);
        let expected: Vec<&str> = r[col(&h, "active_wraps")].split(';').filter(|s| !s.is_empty()).collect();
        assert_eq!(wraps, expected, "{name} wraps in contact at ({}, {})", f("shoulder_deg"), f("elbow_deg"));
        assert_eq!(st.n_current_points, f("n_current_path_points") as usize, "{name} current path size");
        moment_arms_fd(&m, mi, &q, 1e-4, &mut ws, &mut ma);
        let dma = (ma[ish] - f("ma_shoulder_fd_m")).abs().max((ma[iel] - f("ma_elbow_fd_m")).abs());
        worst = (worst.0.max(dl), worst.1.max(dma));
        if dl > TOL_M || dma > TOL_M {
            failures.push(format!(
                "{name} at ({}, {}): L {:.6} vs {:.6}; r_sh {:.6} vs {:.6}; r_el {:.6} vs {:.6}; wraps {:?} vs '{}'",
                f("shoulder_deg"), f("elbow_deg"), st.length_m, f("length_m"), ma[ish], f("ma_shoulder_fd_m"), ma[iel], f("ma_elbow_fd_m"),
                wraps, r[col(&h, "active_wraps")]
            ));
        }
    }
    eprintln!("arm26: worst length error {:.3e} m, worst moment-arm error {:.3e} m over {} rows", worst.0, worst.1, rows.len());
    assert!(failures.is_empty(), "{} of {} rows off:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn arm26_second_derivatives_match_opensim_central_differences() {
    let Some(m) = load() else { return };
    let (h, rows) = common::read_reference_csv("arm26_reference.csv").unwrap();
    let mut ws = PathWorkspace::new();
    let mut hess = vec![0.0; 4];
    let (ish, iel) = (m.coordinate_index("r_shoulder_elev").unwrap(), m.coordinate_index("r_elbow_flex").unwrap());
    let mut worst = 0.0f64;
    for r in &rows {
        let f = |n: &str| r[col(&h, n)].parse::<f64>().unwrap();
        let q = pose(&m, f("shoulder_deg"), f("elbow_deg"));
        let mi = m.muscle_index(&r[col(&h, "muscle")]).unwrap();
        armstiff::osim::length_hessian_fd(&m, mi, &q, 1e-4, &mut ws, &mut hess);
        for (a, b, n) in [(ish, ish, "d2L_ss"), (ish, iel, "d2L_se"), (iel, iel, "d2L_ee")] {
            let d = (hess[a * 2 + b] - f(n)).abs();
            worst = worst.max(d);
            assert!(d < 1e-5, "{} at ({}, {}) {n}: {} vs {}", r[col(&h, "muscle")], f("shoulder_deg"), f("elbow_deg"), hess[a * 2 + b], f(n));
        }
    }
    eprintln!("arm26: worst d2L error {worst:.3e} m/rad²");
}
