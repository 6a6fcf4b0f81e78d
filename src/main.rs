//! The `armstiff` command-line tool.
use clap::Parser;

#[derive(Parser)]
#[command(name = "armstiff", version, about = "Muscle forces and joint stiffness of the human arm")]
enum Cli {}

fn main() {
    let cli = Cli::parse();
    match cli {}
}
