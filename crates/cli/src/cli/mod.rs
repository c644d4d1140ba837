//! Command-line interface: argument types and one module per subcommand.

mod baseline;
mod config;
mod cosim;
mod motors;
pub mod ocp;
mod reproduce;
mod run;
pub mod scenario;
mod sweep;
mod thermal;
mod values;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Predictive eco-driving of a connected dual-motor battery electric car.
#[derive(Debug, Parser)]
#[command(name = "ecodrive", version, about, long_about = None)]
pub struct Cli {
    /// Vehicle/controller preset (TOML); default: the built-in preset.
    /// Also accepted after the subcommand (`ecodrive run --vehicle FILE`).
    #[arg(long, value_name = "FILE")]
    pub vehicle: Option<PathBuf>,
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Summarise both motors (envelopes, fits, split ranking) and draw their efficiency maps.
    Motors(motors::MotorsArgs),
    /// Energy of a drive cycle with the 1:1 rule and the instantaneous optimal split.
    Baseline(baseline::BaselineArgs),
    /// Print or check vehicle presets.
    Config(config::ConfigArgs),
    /// Traffic scenarios: list, show, check, plot, import from SUMO.
    Scenario(scenario::ScenarioArgs),
    /// Optimal control problem instances: solve, benchmark.
    Ocp(ocp::OcpArgs),
    /// One closed-loop MPC run on a scenario: time series, summary, figures.
    Run(run::RunArgs),
    /// The reference's benefit table and the distribution over the shipped set.
    Reproduce(reproduce::ReproduceArgs),
    /// Monte Carlo sweep over scenarios × prediction-noise configurations × seeds (shardable); `sweep merge` combines shards.
    Sweep(sweep::SweepArgs),
    /// Battery temperature study: the reference analogs and the EPA cycles at −10, 0, 25, 40 °C ambient.
    Thermal(thermal::ThermalArgs),
    /// Live co-simulation in SUMO: the MPC drives vehicles of a running SUMO simulation over TraCI.
    Cosim(cosim::CosimArgs),
}

/// Run a parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    let top = cli.vehicle;
    if let (Some(p), Command::Scenario(_) | Command::Ocp(_)) = (&top, &cli.command) {
        anyhow::bail!(
            "--vehicle {}: `scenario` and `ocp` do not use a vehicle preset (an OCP instance carries its own vehicle); --vehicle applies to motors, baseline, config, run, reproduce and sweep",
            p.display()
        );
    }
    let cfg = |p: &PresetArg| load_config(p.vehicle.as_deref().or(top.as_deref()));
    match cli.command {
        Command::Motors(a) => motors::run(&cfg(&a.preset)?, a),
        Command::Baseline(a) => baseline::run(&cfg(&a.preset)?, a),
        Command::Config(a) => config::run(&cfg(&a.preset)?, a),
        Command::Scenario(a) => scenario::run(a).map(|()| ExitCode::SUCCESS),
        Command::Ocp(a) => ocp::run(a),
        Command::Run(a) => run::run_cmd(&cfg(&a.preset)?, a),
        Command::Reproduce(a) => reproduce::run(&cfg(&a.preset)?, a),
        Command::Sweep(a) => sweep::run(&cfg(&a.preset)?, a),
        Command::Thermal(a) => thermal::run(&cfg(&a.preset)?, a),
        Command::Cosim(a) => cosim::run_cmd(&cfg(&a.preset)?, a),
    }
}

/// The `--vehicle FILE` option of the commands that use a preset.
#[derive(Debug, Clone, clap::Args)]
pub struct PresetArg {
    /// Vehicle/controller preset (TOML); default: the built-in preset.
    #[arg(long = "vehicle", value_name = "FILE")]
    pub vehicle: Option<PathBuf>,
}

/// The preset from `--vehicle FILE`, or the built-in one.
pub fn load_config(
    path: Option<&std::path::Path>,
) -> anyhow::Result<ecodrive::config::VehicleConfig> {
    Ok(match path {
        Some(p) => ecodrive::config::VehicleConfig::from_file(p)?,
        None => ecodrive::config::VehicleConfig::builtin()?,
    })
}
