//! `armstiff model --model FILE.osim`: the same output as for JSON model
//! files, computed with the OpenSim-faithful evaluator of the importer (so
//! wrap objects count), OpenSim's coordinate and muscle names.
use armstiff::osim::evaluate::{model_json, parse_pose, summary};
use armstiff::osim::{read_osim, ImportOptions};
use std::path::Path;

pub fn run(path: &Path, pose: &str, json: bool) -> Result<(), String> {
    let (model, report) = read_osim(path, ImportOptions::default()).map_err(|e| e.to_string())?;
    for u in &report.unsupported {
        eprintln!("armstiff: note: {u}");
    }
    let q = parse_pose(&model, pose).map_err(|e| e.to_string())?;
    if json {
        println!("{}", serde_json::to_string_pretty(&model_json(&model, &q)).map_err(|e| e.to_string())?);
    } else {
        print!("{}", summary(&model, &q));
    }
    Ok(())
}
