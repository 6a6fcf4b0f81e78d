//! DAS4 (../shared/models/das4_v4.osim) against OpenSim 4.6's figures in
//! ../shared/reference: the supported elements only (WrapTorus and the two
//! CoordinateCouplerConstraints are unsupported and dropped with
//! `allow_unsupported`; elements whose path needs a dropped wrap, coordinates
//! driven by a coupler are not validated). The elements the reference README
//! calls physiologically unreliable (serratus, PL, PT, …) are validated too:
//! the importer reproduces OpenSim, quirks included.
mod common;
use armstiff::osim::{kinematics::body_poses, kinematics::point_in_ground, muscle_length, read_osim, ImportOptions, OsimError, OsimModel, PathWorkspace};
use std::collections::HashMap;

const TOL_M: f64 = 1e-4;

fn load() -> Option<OsimModel> {
    let dir = common::shared_dir()?;
    let (m, report) = read_osim(dir.join("models/das4_v4.osim"), ImportOptions { allow_unsupported: true }).expect("das4 imports with allow_unsupported");
    assert!(!report.warnings.is_empty());
    Some(m)
}

fn col(h: &[String], n: &str) -> usize {
    h.iter().position(|x| x == n).unwrap_or_else(|| panic!("column {n}"))
}

/// Elements whose path needs an unsupported (dropped) wrap.
fn skipped(m: &OsimModel, element: &str) -> bool {
    m.muscle_index(element).is_none_or(|i| !m.muscles[i].dropped_wraps.is_empty())
}

/// Coordinates driven by the (unsupported) CoordinateCouplerConstraints.
fn coupled(c: &str) -> bool {
    ["deviation", "flexion", "proximal_distal_r1", "proximal_distal_r3"].contains(&c)
}

fn poses(m: &OsimModel) -> HashMap<String, Vec<f64>> {
    let (h, rows) = common::read_reference_csv("das4_poses.csv").unwrap();
    let mut out = HashMap::new();
    for r in rows {
        let mut q = m.default_q();
        for (i, c) in m.coordinates.iter().enumerate() {
            if let Some(k) = h.iter().position(|x| *x == format!("{}_deg", c.name)) {
                q[i] = r[k].parse::<f64>().unwrap().to_radians();
            } else if let Some(k) = h.iter().position(|x| *x == format!("{}_m", c.name)) {
                q[i] = r[k].parse::<f64>().unwrap();
            } else {
                panic!("pose column for {}", c.name);
            }
        }
        out.insert(r[0].clone(), q);
    }
    out
}

#[test]
fn das4_is_refused_by_default_naming_the_unsupported_elements() {
    let Some(dir) = common::shared_dir() else { return };
    let err = read_osim(dir.join("models/das4_v4.osim"), ImportOptions::default()).unwrap_err();
    let OsimError::Unsupported(list) = &err else { panic!("expected Unsupported, got {err}") };
    let msg = err.to_string();
    assert!(list.iter().any(|u| u.type_name == "WrapTorus"), "{msg}");
    assert_eq!(list.iter().filter(|u| u.type_name == "CoordinateCouplerConstraint").count(), 2, "{msg}");
    assert!(list.iter().all(|u| u.location.line > 0 && u.location.element_path.starts_with("/OpenSimDocument/Model[DAS4]/")), "{msg}");
}

#[test]
fn das4_coordinates_match_opensim() {
    let Some(m) = load() else { return };
    let (h, rows) = common::read_reference_csv("das4_coordinates.csv").unwrap();
    assert_eq!(m.coordinates.len(), rows.len());
    for (c, r) in m.coordinates.iter().zip(&rows) {
        assert_eq!(c.name, r[col(&h, "name")]);
        let f = |n: &str| r[col(&h, n)].parse::<f64>().unwrap();
        assert!((c.range[0] - f("range_min")).abs() < 1e-9 && (c.range[1] - f("range_max")).abs() < 1e-9, "{}", c.name);
        assert!((c.default_value - f("default")).abs() < 1e-9, "{}", c.name);
        assert_eq!(c.clamped, r[col(&h, "clamped")] == "True", "{}", c.name);
        assert_eq!(c.locked, r[col(&h, "locked")] == "True", "{}", c.name);
        let translational = c.motion == armstiff::osim::ir::MotionType::Translational;
        assert_eq!(translational, r[col(&h, "motion_type")] == "translational", "{}", c.name);
    }
}

#[test]
fn das4_markers_match_opensim_at_the_default_pose() {
    let Some(m) = load() else { return };
    let (h, rows) = common::read_reference_csv("das4_markers.csv").unwrap();
    let mut p = Vec::new();
    body_poses(&m, &m.default_q(), &mut p);
    assert_eq!(m.markers.len(), rows.len());
    for r in &rows {
        let mk = m.markers.iter().find(|k| k.name == r[0]).unwrap_or_else(|| panic!("marker {}", r[0]));
        let g = point_in_ground(&mk.frame, mk.location_m, &p);
        for (i, n) in ["ground_x_m_default", "ground_y_m_default", "ground_z_m_default"].iter().enumerate() {
            let v: f64 = r[col(&h, n)].parse().unwrap();
            assert!((g[i] - v).abs() < 1e-6, "marker {} {n}: {} vs {v}", r[0], g[i]);
        }
    }
}

#[test]
fn das4_supported_element_lengths_match_opensim_within_0p1_mm() {
    let Some(m) = load() else { return };
    let qs = poses(&m);
    let (h, rows) = common::read_reference_csv("das4_lengths.csv").unwrap();
    let mut ws = PathWorkspace::new();
    let (mut n, mut worst, mut failures) = (0, 0.0f64, Vec::new());
    for r in &rows {
        let e = &r[col(&h, "element")];
        if skipped(&m, e) {
            continue;
        }
        let q = &qs[&r[0]];
        let l = muscle_length(&m, m.muscle_index(e).unwrap(), q, &mut ws).length_m;
        let d = (l - r[col(&h, "length_m")].parse::<f64>().unwrap()).abs();
        n += 1;
        worst = worst.max(d);
        if d > TOL_M {
            failures.push(format!("{} {e}: {l:.6} vs {}", r[0], r[col(&h, "length_m")]));
        }
    }
    eprintln!("das4: {n} element-pose lengths, worst error {worst:.3e} m");
    assert!(n > 650, "only {n} lengths validated");
    assert!(failures.is_empty(), "{} of {n} off:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn das4_supported_moment_arms_match_opensim_fd_within_0p1_mm() {
    let Some(m) = load() else { return };
    let qs = poses(&m);
    let (h, rows) = common::read_reference_csv("das4_reference.csv").unwrap();
    let mut ws = PathWorkspace::new();
    let (mut n, mut worst, mut failures) = (0, 0.0f64, Vec::new());
    for r in &rows {
        let (pose, e, c) = (&r[0], &r[col(&h, "element")], &r[col(&h, "coordinate")]);
        if r[col(&h, "fd_quality")] != "ok" || skipped(&m, e) || coupled(c) {
            continue;
        }
        let Some(ci) = m.coordinate_index(c) else { continue };
        // −∂L/∂q by central differences with the reference's step (1e-4 rad).
        let mi = m.muscle_index(e).unwrap();
        let mut q = qs[pose].clone();
        q[ci] += 1e-4;
        let lp = muscle_length(&m, mi, &q, &mut ws).length_m;
        q[ci] -= 2e-4;
        let lm = muscle_length(&m, mi, &q, &mut ws).length_m;
        let arm = -(lp - lm) / 2e-4;
        let reference: f64 = r[col(&h, "moment_arm_fd_m")].parse().unwrap();
        let d = (arm - reference).abs();
        n += 1;
        worst = worst.max(d);
        if d > TOL_M {
            failures.push(format!("{pose} {e} {c}: {arm:.6} vs {reference:.6}"));
        }
    }
    eprintln!("das4: {n} moment arms, worst error {worst:.3e} m");
    assert!(n > 2500, "only {n} moment arms validated");
    assert!(failures.is_empty(), "{} of {n} off:\n{}", failures.len(), failures.join("\n"));
}
