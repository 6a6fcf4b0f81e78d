//! `armstiff trial [--out FILE.csv]`: writes the default reaching trial as a
//! marker CSV (header `time,y[1],…,y[15]`, then one line per frame; time in s,
//! positions in m, angles in rad), to FILE or to stdout.
use armstiff::model::default::default_model;
use armstiff::trial::{generate_trial, TrialSpec};
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

/// Arguments of `armstiff trial`.
#[derive(clap::Args, Debug)]
pub struct TrialArgs {
    /// Output CSV file (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// Generates the trial and writes it; errors name what failed.
pub fn run(args: &TrialArgs) -> Result<(), String> {
    let trial = generate_trial(&default_model(), &TrialSpec::default()).map_err(|e| e.to_string())?;
    match &args.out {
        Some(path) => {
            let file = File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
            let mut w = BufWriter::new(file);
            trial
                .write_csv(&mut w)
                .and_then(|_| w.flush())
                .map_err(|e| format!("writing {}: {e}", path.display()))
        }
        None => {
            let stdout = io::stdout();
            let mut w = BufWriter::new(stdout.lock());
            trial.write_csv(&mut w).and_then(|_| w.flush()).map_err(|e| format!("writing to stdout: {e}"))
        }
    }
}
