//! The `armstiff` command-line tool.
use clap::Parser;

mod cli;

#[derive(Parser)]
#[command(name = "armstiff", version, about = "Muscle forces and joint stiffness of the human arm")]
enum Cli {
    /// Write the default reaching trial as a marker CSV (time, y[1]…y[15]).
    Trial(cli::trial::TrialArgs),
    /// Evaluate a model at a pose: coordinates, marker coordinates, muscle lengths and moment arms.
    Model(cli::model::ModelArgs),
    /// Convert an OpenSim .osim model into the project's JSON model format.
    ImportOsim(cli::import_osim::ImportOsimArgs),
}

fn main() {
    let result = match Cli::parse() {
        Cli::Trial(args) => cli::trial::run(&args),
        Cli::Model(args) => cli::model::run(&args),
        Cli::ImportOsim(args) => cli::import_osim::run(&args),
    };
    if let Err(e) = result {
        eprintln!("armstiff: {e}");
        std::process::exit(1);
    }
}
