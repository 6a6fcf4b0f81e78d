//! Helpers shared by the integration tests.
#![allow(dead_code)]
use std::path::PathBuf;

/// `../shared` beside the clone (reference data, OpenSim models, seeds).
///
/// Under `CI=true` a missing folder is a failure, because CI always lays it
/// out; elsewhere the calling test is skipped with a message.
pub fn shared_dir() -> Option<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared");
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var("CI").map(|v| v == "true").unwrap_or(false) {
        panic!("../shared is missing at {} but CI=true: CI must lay it beside the clone", dir.display());
    }
    eprintln!("skipped: ../shared not found at {} (reference data for this test)", dir.display());
    None
}

/// Reads a CSV file of `../shared/reference` into header names and rows of strings.
pub fn read_reference_csv(name: &str) -> Option<(Vec<String>, Vec<Vec<String>>)> {
    let path = shared_dir()?.join("reference").join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header = split_csv_line(lines.next().expect("empty reference CSV"));
    let rows = lines.map(split_csv_line).collect();
    Some((header, rows))
}

/// Splits one CSV line, honouring double-quoted fields.
pub fn split_csv_line(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}
