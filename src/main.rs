//! The `ecodrive` command-line tool.

mod cli;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "ecodrive",
    version,
    about = "Predictive eco-driving of dual-motor electric cars"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Optimal control problem instances: solve, benchmark.
    Ocp(cli::ocp::OcpArgs),
}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Ocp(a) => cli::ocp::run(a),
    }
}
