//! The `armstiff` command-line tool.
use clap::Parser;

mod cli;

#[derive(Parser)]
#[command(name = "armstiff", version, about = "Muscle forces and joint stiffness of the human arm")]
enum Cli {
    /// Evaluate a model at a pose: coordinates, marker coordinates, muscle lengths and moment arms.
    Model(cli::model::ModelArgs),
}

fn main() {
    let result = match Cli::parse() {
        Cli::Model(args) => cli::model::run(&args),
    };
    if let Err(e) = result {
        eprintln!("armstiff: {e}");
        std::process::exit(1);
    }
}
