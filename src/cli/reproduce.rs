//! `ecodrive reproduce`: the reference's benefit table and the distribution
//! over the whole shipped scenario set, in parallel.

use super::run::{sim_options, write_outputs};
use anyhow::Context;
use ecodrive::config::VehicleConfig;
use ecodrive::models::Plant;
use ecodrive::study::run_all;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Arguments of `ecodrive reproduce`.
#[derive(Debug, clap::Args)]
pub struct ReproduceArgs {
    /// Preset.
    #[command(flatten)]
    pub preset: super::PresetArg,
    /// Output directory (report.md, runs.csv, figures, runs/).
    #[arg(long, default_value = "out/reproduce")]
    pub out: PathBuf,
    /// Only the four reference-analog vehicles.
    #[arg(long)]
    pub analogs_only: bool,
    /// Apply the OCP's planned split instead of re-splitting on the plant maps.
    #[arg(long)]
    pub planned_split: bool,
}

/// Run `ecodrive reproduce`.
pub fn run(cfg: &VehicleConfig, args: ReproduceArgs) -> anyhow::Result<ExitCode> {
    let t0 = Instant::now();
    let plant = Plant::from_config(cfg)?;
    let sur = plant
        .drivetrain
        .fit_surrogates(&cfg.surrogate, cfg.controller.v_max_mps);
    let cycles = ecodrive::scenario::cycle_names();
    let mut scenarios = Vec::new();
    for name in ecodrive::scenario::builtin_names() {
        if cycles.contains(&name) {
            continue;
        }
        let sc = ecodrive::scenario::load(name)?;
        if args.analogs_only && sc.reference_analog.is_none() {
            continue;
        }
        scenarios.push(sc);
    }
    let bar = ProgressBar::new(scenarios.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} runs {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let opts = sim_options(args.planned_split, false);
    let outcomes = run_all(cfg, &plant, &sur, scenarios, &opts, &|s| {
        bar.set_message(format!("{} R_SOC {:.1} %", s.scenario, s.r_soc_pct));
        bar.inc(1);
    });
    bar.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut w = csv::Writer::from_path(args.out.join("runs.csv"))?;
    for o in &outcomes {
        w.serialize(&o.summary)?;
    }
    w.flush()?;
    for o in outcomes
        .iter()
        .filter(|o| o.scenario.reference_analog.is_some())
    {
        let dir = args.out.join("runs").join(&o.scenario.name);
        write_outputs(&dir, &o.result, &o.summary)?;
        ecodrive::report::run_plots::draw_all(&plant, &o.scenario, &o.result, &dir)?;
    }
    ecodrive::report::reproduce::distribution_figure(
        &outcomes,
        &args.out.join("distribution.png"),
    )?;
    let machine = format!("{} threads", rayon::current_num_threads());
    let md = ecodrive::report::reproduce::markdown(&outcomes, wall, &machine);
    std::fs::write(args.out.join("report.md"), &md)?;
    // The benefit table to the terminal.
    for line in md.lines().skip(4).take_while(|l| !l.starts_with("R_m is")) {
        println!("{line}");
    }
    let bad: usize = outcomes
        .iter()
        .map(|o| o.summary.collisions + o.summary.red_crossings)
        .sum();
    println!(
        "{} runs in {wall:.1} s; report: {}",
        outcomes.len(),
        args.out.join("report.md").display()
    );
    Ok(if bad == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
