//! `cargo run --release -p fmu_build`: builds the release cdylib and writes
//! the project's FMUs to `target/fmu/`.
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use fmu_build::{
    build_release_cdylib, builtin_fmus, package, target_dir, workspace_root,
    write_model_descriptions, PackageSpec,
};

/// Packages the armstiff cdylib into FMI 2.0 and FMI 3.0 co-simulation FMUs.
#[derive(Parser, Debug)]
#[command(name = "fmu_build", version)]
struct Args {
    /// Regenerate the checked-in `modelDescription/*.xml` files and exit.
    #[arg(long)]
    write_model_descriptions: bool,
    /// Package this cdylib instead of building the release one.
    #[arg(long, value_name = "PATH")]
    cdylib: Option<PathBuf>,
    /// Directory the built-in FMUs are written to (default: target/fmu).
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// Only build the FMUs: skip the reaching trial through ArmStiffness.fmu.
    #[arg(long)]
    no_trial: bool,
}

fn run(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    if args.write_model_descriptions {
        for p in write_model_descriptions(&workspace_root().join("modelDescription"))? {
            println!("wrote {}", p.display());
        }
        return Ok(());
    }
    let cdylib = match &args.cdylib {
        Some(p) => p.clone(),
        None => build_release_cdylib()?,
    };
    let out_dir = args
        .out_dir
        .clone()
        .unwrap_or_else(|| target_dir().join("fmu"));
    for (kind, fmi, name) in builtin_fmus() {
        let spec = PackageSpec::builtin(kind, fmi, out_dir.join(name));
        package(&cdylib, &spec)?;
        println!("wrote {}", spec.out.display());
    }
    if !args.no_trial {
        fmu_build::trial_run::main_job(&out_dir)?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu_build: error: {e}");
            ExitCode::FAILURE
        }
    }
}
