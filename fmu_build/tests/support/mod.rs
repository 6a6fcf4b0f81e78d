//! Helpers shared by fmu_build's integration tests.
#![allow(dead_code)]
use std::path::PathBuf;

use fmu_build::target_dir;

/// The cdylib cargo built with these tests: the newest `libarmstiff.so` of the
/// debug/release output and deps folders (`deps/` holds the copy built as the
/// tests' dependency; the uplifted one beside it can be older).
pub fn cdylib() -> PathBuf {
    let mut found: Vec<(std::time::SystemTime, PathBuf)> = Vec::new();
    for profile in ["debug", "release"] {
        for dir in [target_dir().join(profile).join("deps"), target_dir().join(profile)] {
            let p = dir.join("libarmstiff.so");
            if let Ok(t) = std::fs::metadata(&p).and_then(|m| m.modified()) {
                found.push((t, p));
            }
        }
    }
    found.sort();
    match found.pop() {
        Some((_, p)) => p,
        None => panic!("libarmstiff.so not found under {}: build the armstiff cdylib first", target_dir().display()),
    }
}

/// `../shared` beside the clone; required under `CI=true`, else the test is skipped.
pub fn shared_dir() -> Option<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared");
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var("CI").map(|v| v == "true").unwrap_or(false) {
        panic!("../shared is missing at {} but CI=true: CI must lay it beside the clone", dir.display());
    }
    eprintln!("skipped: ../shared not found at {}", dir.display());
    None
}
