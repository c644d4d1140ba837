//! `ecodrive config`: print the effective preset.

use ecodrive::config::VehicleConfig;
use std::process::ExitCode;

/// Arguments of `ecodrive config`.
#[derive(Debug, clap::Args)]
pub struct ConfigArgs {
    /// Preset.
    #[command(flatten)]
    pub preset: super::PresetArg,
    /// Print the built-in defaults (ignores --vehicle).
    #[arg(long)]
    pub print_defaults: bool,
}

/// Print the preset (the defaults, or the `--vehicle` file with defaults filled in) as TOML.
pub fn run(cfg: &VehicleConfig, args: ConfigArgs) -> anyhow::Result<ExitCode> {
    let shown = if args.print_defaults {
        VehicleConfig::default()
    } else {
        // The preset is checked as a car: its motor maps exist, are valid
        // and cover the car's speed range.
        ecodrive::models::Plant::from_config(cfg)?;
        cfg.clone()
    };
    print!("{}", shown.to_toml());
    Ok(ExitCode::SUCCESS)
}
