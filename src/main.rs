//! The `armstiff` command-line tool.
use clap::Parser;
use std::process::ExitCode;

mod cli;

#[derive(Parser)]
#[command(name = "armstiff", version, about = "Muscle forces and joint stiffness of the human arm")]
enum Cli {
    /// Poynting–Thomson analysis of one joint: κ, critical damping, roots (seed 000).
    Pt(cli::pt::PtArgs),
    /// Muscle–tendon stiffness from a muscle table, lumped into one joint (seed 000).
    Lump(cli::lump::LumpArgs),
    /// Run one muscle of a model from rest and print its forces and PT linearisation.
    Muscle(cli::muscle::MuscleArgs),
}

fn main() -> ExitCode {
    let result = match Cli::parse() {
        Cli::Pt(args) => cli::pt::run(&args),
        Cli::Lump(args) => cli::lump::run(&args),
        Cli::Muscle(args) => cli::muscle::run(&args).map_err(Into::into),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("armstiff: error: {e}");
            ExitCode::FAILURE
        }
    }
}
