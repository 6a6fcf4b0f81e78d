//! `armstiff trial --with-excitations`: the marker CSV plus the default
//! trial's excitation columns, a complete ArmStiffness input file.
use std::process::Command;

fn run(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_armstiff")).args(args).output().expect("runs armstiff");
    assert!(out.status.success(), "armstiff {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).expect("UTF-8 CSV")
}

#[test]
fn with_excitations_appends_u_columns_in_0_1_to_the_same_markers() {
    let plain = run(&["trial"]);
    let full = run(&["trial", "--with-excitations"]);
    let nm = armstiff::model::default::default_model().muscles.len();
    let header: Vec<&str> = full.lines().next().unwrap().split(',').collect();
    assert_eq!(header.len(), 1 + 15 + nm);
    assert_eq!(header[16], "u[1]");
    assert_eq!(header[15 + nm], format!("u[{nm}]"));
    let (mut rows, mut moving) = (0, false);
    for (p, f) in plain.lines().skip(1).zip(full.lines().skip(1)) {
        let pv: Vec<&str> = p.split(',').collect();
        let fv: Vec<&str> = f.split(',').collect();
        assert_eq!(&fv[..16], &pv[..], "time and markers unchanged");
        let u: Vec<f64> = fv[16..].iter().map(|v| v.parse().unwrap()).collect();
        assert_eq!(u.len(), nm);
        assert!(u.iter().all(|v| (0.0..=1.0).contains(v)), "u in 0..1: {u:?}");
        moving |= u.iter().any(|&v| v > 0.06);
        rows += 1;
    }
    assert_eq!(rows, 3000);
    assert_eq!(full.lines().count(), 3001);
    assert!(moving, "the reach has bursts above the tonic level");
}
