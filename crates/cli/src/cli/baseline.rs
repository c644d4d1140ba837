//! `ecodrive baseline`: energy of a drive cycle with the 1:1 rule and with
//! the instantaneous optimal split.

use ecodrive::baseline::baseline_report;
use ecodrive::config::VehicleConfig;
use ecodrive::cycles::SpeedTrace;
use ecodrive::models::Plant;
use std::process::ExitCode;

/// Arguments of `ecodrive baseline`.
#[derive(Debug, clap::Args)]
pub struct BaselineArgs {
    /// Preset.
    #[command(flatten)]
    pub preset: super::PresetArg,
    /// `udds`, `hwfet`, `us06`, or a CSV file with columns `time_s,speed_mps`.
    #[arg(long, default_value = "udds")]
    pub cycle: String,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Run `ecodrive baseline`.
pub fn run(cfg: &VehicleConfig, args: BaselineArgs) -> anyhow::Result<ExitCode> {
    let plant = Plant::from_config(cfg)?;
    let trace = SpeedTrace::load(&args.cycle)?.resample(cfg.simulation.plant_dt_s)?;
    let r = baseline_report(
        &plant,
        &trace.name,
        &trace.speed_mps,
        trace.dt_s(),
        cfg.simulation.soc0,
    );
    if args.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "{}: {:.2} km in {:.0} s (mean {:.1} km/h), car `{}`, SOC from {:.2}, step {} s",
        r.cycle,
        r.distance_km,
        r.duration_s,
        3.6 * 1000.0 * r.distance_km / r.duration_s,
        cfg.name,
        cfg.simulation.soc0,
        trace.dt_s()
    );
    println!();
    println!(
        "{:<22} {:>9} {:>9} {:>10} {:>10} {:>10} {:>8}",
        "split", "kWh", "Wh/km", "final SOC", "drawn kWh", "regen kWh", "regen %"
    );
    for (name, e) in [
        ("1:1 rule", &r.rule),
        ("instantaneous optimal", &r.optimal_split),
    ] {
        println!(
            "{:<22} {:>9.3} {:>9.1} {:>10.4} {:>10.3} {:>10.3} {:>7.1}%",
            name,
            e.kwh,
            e.wh_per_km,
            e.final_soc,
            e.kwh_drawn,
            e.kwh_regen,
            100.0 * e.regen_share
        );
    }
    println!();
    println!(
        "optimal split saves {:.2} % of the rule's net battery energy",
        r.optimal_split_saving_pct
    );
    println!(
        "regen % = battery energy returned / wheel braking energy ({:.3} kWh)",
        r.rule.kwh_braking
    );
    if r.rule.unmet_steps > 0 {
        println!("warning: {} steps demanded more force than the motors or brake can give (unmet force reported, not simulated)", r.rule.unmet_steps);
    }
    Ok(ExitCode::SUCCESS)
}
