//! `ecodrive reproduce`: the reference's benefit table and the distribution
//! over the whole shipped scenario set, in parallel.

use super::run::{sim_options, write_outputs};
use anyhow::Context;
use ecodrive::config::VehicleConfig;
use ecodrive::mpc::noise::NoiseConfig;
use ecodrive::study::run_all;
use ecodrive::study::sweep::{
    reference_noise_configs, run_specs, write_dir, Grid, Manifest, Shard, SweepOptions, Table,
    MANIFEST_FORMAT, REFERENCE_NOISE_SCENARIO,
};
use ecodrive::Car;
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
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
    /// Seeds per configuration of the noise study (vehicle 11084 analog).
    #[arg(long, default_value_t = 20)]
    pub noise_seeds: usize,
    /// Skip the noise study.
    #[arg(long)]
    pub no_noise: bool,
    /// Master seed of the noise study.
    #[arg(long, default_value_t = 0)]
    pub noise_master_seed: u64,
    /// Write into a non-empty output directory that ecodrive did not make
    /// (its files are left alone; ours are written beside them).
    #[arg(long)]
    pub force: bool,
}

/// Run `ecodrive reproduce`.
pub fn run(cfg: &VehicleConfig, args: ReproduceArgs) -> anyhow::Result<ExitCode> {
    let t0 = Instant::now();
    let out = ecodrive::io::OutputDir::prepare(&args.out, args.force)?;
    let car = Car::new(cfg.clone())?;
    let plant = car.plant();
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
    let outcomes = run_all(&car, scenarios, &opts, &|s| {
        bar.set_message(format!("{} R_SOC {:.1} %", s.scenario, s.r_soc_pct));
        bar.inc(1);
    });
    bar.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    let summaries: Vec<_> = outcomes.iter().map(|o| &o.summary).collect();
    super::run::write_file(
        &args.out.join("runs.csv"),
        super::run::csv_bytes(&summaries)?,
    )?;
    for o in outcomes
        .iter()
        .filter(|o| o.scenario.reference_analog.is_some())
    {
        let dir = args.out.join("runs").join(&o.scenario.name);
        write_outputs(&dir, &o.result, &o.summary)?;
        ecodrive::report::run_plots::draw_all(plant, &o.scenario, &o.result, &dir)?;
    }
    ecodrive::report::reproduce::distribution_figure(
        &outcomes,
        &args.out.join("distribution.png"),
    )?;
    let machine = format!("{} threads", rayon::current_num_threads());
    let mut md = ecodrive::report::reproduce::markdown(&outcomes, wall, &machine);
    let mut bad_noise = 0;
    if !args.no_noise && args.noise_seeds > 0 {
        let ideal = outcomes
            .iter()
            .find(|o| o.scenario.name == REFERENCE_NOISE_SCENARIO)
            .map(|o| o.summary.r_soc_pct);
        let (nmd, bad) = noise_study(&car, &args, ideal)?;
        md.push_str(&nmd);
        bad_noise = bad;
    }
    super::run::write_file(&args.out.join("report.md"), &md)?;
    out.finish()?;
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
    Ok(if bad as u64 + bad_noise == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// The noise study: the reference's configurations on the vehicle 11084
/// analog, `noise_seeds` seeds each. Returns the report section and the
/// number of collisions + red crossings.
fn noise_study(
    car: &Car,
    args: &ReproduceArgs,
    ideal_r_soc_pct: Option<f64>,
) -> anyhow::Result<(String, u64)> {
    let t0 = Instant::now();
    let cfg = car.config();
    let sc = ecodrive::scenario::load(REFERENCE_NOISE_SCENARIO)
        .with_context(|| format!("loading scenario `{REFERENCE_NOISE_SCENARIO}`"))?;
    let grid = Grid {
        scenarios: vec![REFERENCE_NOISE_SCENARIO.to_string()],
        noise: reference_noise_configs()
            .into_iter()
            .map(|(c, _)| c)
            .collect::<Vec<NoiseConfig>>(),
        seeds: args.noise_seeds,
        master_seed: args.noise_master_seed,
        ambient_temperature_c: Vec::new(),
    };
    grid.validate()?;
    let specs = grid.shard_checked(ecodrive::study::sweep::Shard::ALL)?;
    let bar = ProgressBar::new(specs.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} noise runs (eta {eta}) {msg}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let opts = SweepOptions {
        sim: sim_options(args.planned_split, false),
        deterministic: true,
    };
    let mut scenarios = BTreeMap::new();
    scenarios.insert(sc.name.clone(), Arc::new(sc.clone()));
    let runs = run_specs(car, &scenarios, &specs, &opts, &|r| {
        bar.set_message(format!(
            "{} R_SOC {:.1} %",
            r.spec.noise.label(),
            r.summary.r_soc_pct
        ));
        bar.inc(1);
    });
    bar.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    let table = Table::from_runs(&runs);
    let threads = rayon::current_num_threads();
    let manifest = Manifest {
        format: MANIFEST_FORMAT.into(),
        grid,
        shard: Shard::ALL,
        deterministic: true,
        columns: table.columns.clone(),
        types: table.types.clone(),
        run_indices: specs.iter().map(|s| s.index).collect(),
        wall_s: wall,
        threads,
    };
    let dir = args.out.join("noise");
    write_dir(&dir, &table, &manifest).with_context(|| format!("writing {}", dir.display()))?;
    ecodrive::report::reproduce::noise_figure(
        &table,
        ideal_r_soc_pct,
        &args.out.join("noise_r_soc.png"),
    )?;
    ecodrive::report::reproduce::prediction_figure(
        &sc,
        cfg.horizon_steps(),
        cfg.controller.dt_s,
        12,
        args.noise_master_seed,
        &args.out.join("noise_predictions.png"),
    )?;
    let md = ecodrive::report::reproduce::noise_markdown(
        &table,
        ideal_r_soc_pct,
        args.noise_seeds,
        wall,
        threads,
    );
    for line in md.lines().filter(|l| l.starts_with('|')) {
        println!("{line}");
    }
    println!("noise study: {} runs in {wall:.1} s", runs.len());
    let s = table.safety_totals();
    Ok((md, s.collisions + s.red_crossings))
}
