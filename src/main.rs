//! The `ecodrive` command-line tool.

mod cli;

use clap::{Parser, Subcommand};

/// Predictive eco-driving of a connected dual-motor battery electric car.
#[derive(Parser)]
#[command(name = "ecodrive", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Traffic scenarios: list, show, check, plot, import from SUMO.
    Scenario(cli::scenario::ScenarioArgs),
}

fn main() -> anyhow::Result<()> {
    match Cli::parse().command {
        Command::Scenario(args) => cli::scenario::run(args),
    }
}
