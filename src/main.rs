//! The `armstiff` command-line tool.
use clap::Parser;
use std::process::ExitCode;

mod cli;

#[derive(Parser)]
#[command(name = "armstiff", version, about = "Muscle forces and joint stiffness of the human arm")]
enum Cli {
    /// Poynting–Thomson analysis of one joint: κ, critical damping, roots (Piovesan, Pierobon & Mussa-Ivaldi 2012).
    Pt(cli::pt::PtArgs),
    /// Muscle–tendon stiffness from a muscle table, lumped into one joint (Piovesan, Pierobon & Mussa-Ivaldi 2012).
    Lump(cli::lump::LumpArgs),
    /// Run one muscle of a model from rest and print its forces and PT linearisation.
    Muscle(cli::muscle::MuscleArgs),
    /// Evaluate a model at a pose: coordinates, marker coordinates, muscle lengths and moment arms.
    Model(cli::model::ModelArgs),
    /// Maximal isometric joint moments: sweeps over each coordinate (CSV, SVG), or a strength calibration of φ₀.
    Strength(cli::strength::StrengthArgs),
    /// Write the default reaching trial as a marker CSV (time, y[1]…y[15]).
    Trial(cli::trial::TrialArgs),
    /// Run the joint-stiffness estimator offline over a trial and write a CSV (Piovesan & Bortoletto 2020).
    Estimate(cli::estimate::EstimateArgs),
    /// Turn a recorded trial (C3D or TRC) and its marker map into the model's input CSV (time, y[1]…y[15]).
    Prepare(cli::prepare::PrepareArgs),
    /// Muscle excitations (0..1) from a recording's EMG channels: band-pass, rectify, low-pass, normalise.
    Emg(cli::emg::EmgArgs),
    /// A subject model scaled per segment (clavicle, humerus, forearm, hand) from a recording's markers.
    Scale(cli::scale::ScaleArgs),
    /// Convert an OpenSim .osim model into the project's JSON model format.
    ImportOsim(cli::import_osim::ImportOsimArgs),
    /// Write a model (the default arm, a JSON model or an .osim file) as an OpenSim 4.x model.
    ExportOsim(cli::export_osim::ExportOsimArgs),
}

fn main() -> ExitCode {
    let result: Result<(), Box<dyn std::error::Error>> = match Cli::parse() {
        Cli::Pt(args) => cli::pt::run(&args),
        Cli::Lump(args) => cli::lump::run(&args),
        Cli::Muscle(args) => cli::muscle::run(&args).map_err(Into::into),
        Cli::Model(args) => cli::model::run(&args).map_err(Into::into),
        Cli::Strength(args) => cli::strength::run(&args).map_err(Into::into),
        Cli::Trial(args) => cli::trial::run(&args).map_err(Into::into),
        Cli::Estimate(args) => cli::estimate::run(&args).map_err(Into::into),
        Cli::Prepare(args) => cli::prepare::run(&args).map_err(Into::into),
        Cli::Emg(args) => cli::emg::run(&args).map_err(Into::into),
        Cli::Scale(args) => cli::scale::run(&args).map_err(Into::into),
        Cli::ImportOsim(args) => cli::import_osim::run(&args).map_err(Into::into),
        Cli::ExportOsim(args) => cli::export_osim::run(&args).map_err(Into::into),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("armstiff: error: {e}");
            ExitCode::FAILURE
        }
    }
}
