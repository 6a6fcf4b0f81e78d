//! Loads the PTJoint FMUs (the debug cdylib packaged into a temp dir) with
//! the `fmi` 0.8 import crate and co-simulates them against the exact
//! solution of `armstiff::pt`.
use std::path::PathBuf;

use armstiff::fmu_models::ModelKind;
use armstiff::pt::{free_response, PtParams, PtState};
use armstiff::pt_joint::cosim::idx;
use armstiff::pt_joint::{DEFAULT_C_P, DEFAULT_INERTIA, DEFAULT_K_P, DEFAULT_K_S};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmu_build::{package, target_dir, FmiVersion, PackageSpec};

/// The cdylib cargo built with this test: the newest `libarmstiff.so` of the
/// debug/release output and deps folders (`deps/` holds the copy built as this
/// test's dependency; the uplifted one beside it can be older).
fn cdylib() -> PathBuf {
    let mut found: Vec<(std::time::SystemTime, PathBuf)> = Vec::new();
    for profile in ["debug", "release"] {
        for dir in [
            target_dir().join(profile).join("deps"),
            target_dir().join(profile),
        ] {
            let p = dir.join("libarmstiff.so");
            if let Ok(t) = std::fs::metadata(&p).and_then(|m| m.modified()) {
                found.push((t, p));
            }
        }
    }
    found.sort();
    match found.pop() {
        Some((_, p)) => p,
        None => panic!(
            "libarmstiff.so not found under {}: build the armstiff cdylib first",
            target_dir().display()
        ),
    }
}

fn packaged(fmi: FmiVersion, dir: &tempfile::TempDir) -> PathBuf {
    let out = dir.path().join(match fmi {
        FmiVersion::Fmi2 => "PTJoint.fmu",
        FmiVersion::Fmi3 => "PTJoint_fmi3.fmu",
    });
    package(
        &cdylib(),
        &PackageSpec::builtin(ModelKind::PtJoint, fmi, out.clone()),
    )
    .expect("packaging");
    out
}

const X0: f64 = 0.1;
const Z0: f64 = 0.02;
const H: f64 = 1e-3;
const STEPS: usize = 300;

fn exact(t: f64) -> PtState {
    let p = PtParams::new(DEFAULT_INERTIA, DEFAULT_K_P, DEFAULT_K_S, DEFAULT_C_P).unwrap();
    free_response(&p, &PtState::new(X0, 0.0, Z0), t).unwrap()
}

fn assert_close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
        "{what}: FMU {a} vs exact {b}"
    );
}

fn run_fmi2() -> Vec<f64> {
    let dir = tempfile::tempdir().unwrap();
    let import: Fmi2Import =
        fmi::import::from_path(packaged(FmiVersion::Fmi2, &dir)).expect("import FMI 2");
    let mut cs = import
        .instantiate_cs("pt2", false, true)
        .expect("instantiate FMI 2");
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.set_real(&[idx::X0 as u32, idx::Z0 as u32], &[X0, Z0])
        .unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    let mut xs = Vec::new();
    let mut out = [0.0; 3];
    for k in 0..STEPS {
        cs.do_step(k as f64 * H, H, true).unwrap();
        cs.get_real(&[idx::X as u32, idx::V as u32, idx::Z as u32], &mut out)
            .unwrap();
        let e = exact((k + 1) as f64 * H);
        assert_close(out[0], e.x, "x");
        assert_close(out[1], e.v, "v");
        assert_close(out[2], e.z, "z");
        xs.push(out[0]);
    }
    let mut osc = [0];
    cs.get_boolean(&[idx::OSCILLATORY as u32], &mut osc)
        .unwrap();
    assert_eq!(osc[0], 1, "the wrist joint (kappa = 2.65) oscillates");
    assert!((cs.last_successful_time().unwrap() - STEPS as f64 * H).abs() < 1e-12);
    cs.terminate().unwrap();
    xs
}

fn run_fmi3() -> Vec<f64> {
    let dir = tempfile::tempdir().unwrap();
    let import: Fmi3Import =
        fmi::import::from_path(packaged(FmiVersion::Fmi3, &dir)).expect("import FMI 3");
    let mut cs = import
        .instantiate_cs("pt3", false, true, false, false, &[])
        .expect("instantiate FMI 3");
    cs.set_float64(&[idx::X0 as u32, idx::Z0 as u32], &[X0, Z0])
        .unwrap();
    cs.enter_initialization_mode(None, 0.0, None).unwrap();
    cs.exit_initialization_mode().unwrap();
    let mut xs = Vec::new();
    let mut out = [0.0; 3];
    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..STEPS {
        cs.do_step(
            k as f64 * H,
            H,
            true,
            &mut ev,
            &mut term,
            &mut early,
            &mut last,
        )
        .unwrap();
        assert!(!ev && !term && !early);
        assert!((last - (k + 1) as f64 * H).abs() < 1e-12);
        cs.get_float64(&[idx::X as u32, idx::V as u32, idx::Z as u32], &mut out)
            .unwrap();
        let e = exact((k + 1) as f64 * H);
        assert_close(out[0], e.x, "x");
        assert_close(out[1], e.v, "v");
        assert_close(out[2], e.z, "z");
        xs.push(out[0]);
    }
    let mut kappa = [0.0];
    cs.get_float64(&[idx::KAPPA as u32], &mut kappa).unwrap();
    assert!((kappa[0] - DEFAULT_K_S / DEFAULT_K_P).abs() < 1e-12);
    cs.terminate().unwrap();
    xs
}

#[test]
fn fmi2_and_fmi3_ptjoint_follow_the_exact_free_response_identically() {
    let a = run_fmi2();
    let b = run_fmi3();
    assert_eq!(a.len(), STEPS);
    assert!(
        a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()),
        "FMI 2 and FMI 3 results differ"
    );
}
