//! `armstiff trial [--out FILE.csv] [--with-excitations]`: writes the default
//! reaching trial as a marker CSV (header `time,y[1],…,y[15]`, then one line
//! per frame; time in s, positions in m, angles in rad), to FILE or to stdout.
//! With `--with-excitations` the columns `u[1]`…`u[nm]` (dimensionless, 0..1)
//! of `estimator::pipeline::default_trial_excitations` follow, so the file is
//! a complete input file of the ArmStiffness FMU.
use armstiff::estimator::pipeline::default_trial_excitations;
use armstiff::model::default::default_model;
use armstiff::trial::{generate_trial, Trial, TrialSpec};
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

/// Arguments of `armstiff trial`.
#[derive(clap::Args, Debug)]
pub struct TrialArgs {
    /// Output CSV file (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Append the default trial's synthetic excitations `u[1]`…`u[nm]` (0..1).
    #[arg(long)]
    pub with_excitations: bool,
}

/// Marker columns as `Trial::write_csv`, then the excitation columns.
fn write_with_excitations(trial: &Trial, u: &[Vec<f64>], out: &mut impl Write) -> io::Result<()> {
    write!(out, "{}", Trial::csv_header())?;
    let nm = u.first().map_or(0, Vec::len);
    for i in 1..=nm {
        write!(out, ",u[{i}]")?;
    }
    writeln!(out)?;
    for ((t, y), uk) in trial.time.iter().zip(&trial.y).zip(u) {
        write!(out, "{t}")?;
        for v in y.iter().chain(uk) {
            write!(out, ",{v:e}")?;
        }
        writeln!(out)?;
    }
    Ok(())
}

/// Generates the trial and writes it; errors name what failed.
pub fn run(args: &TrialArgs) -> Result<(), String> {
    let model = default_model();
    let trial = generate_trial(&model, &TrialSpec::default()).map_err(|e| e.to_string())?;
    let u = if args.with_excitations { Some(default_trial_excitations(&model, &trial)) } else { None };
    let write = |w: &mut dyn Write| -> io::Result<()> {
        let mut w = BufWriter::new(w);
        match &u {
            Some(u) => write_with_excitations(&trial, u, &mut w)?,
            None => trial.write_csv(&mut w)?,
        }
        w.flush()
    };
    match &args.out {
        Some(path) => {
            let mut file = File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
            write(&mut file).map_err(|e| format!("writing {}: {e}", path.display()))
        }
        None => {
            let stdout = io::stdout();
            let mut lock = stdout.lock();
            write(&mut lock).map_err(|e| format!("writing to stdout: {e}"))
        }
    }
}
