//! The `armstiff` command-line tool.
use clap::Parser;

mod cli;

#[derive(Parser)]
#[command(name = "armstiff", version, about = "Muscle forces and joint stiffness of the human arm")]
enum Cli {
    /// Run one muscle of a model from rest and print its forces and PT linearisation.
    Muscle(cli::muscle::MuscleArgs),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli {
        Cli::Muscle(args) => cli::muscle::run(&args),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
