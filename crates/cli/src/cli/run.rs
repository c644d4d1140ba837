//! `ecodrive run`: one closed-loop run on a scenario, with its time series,
//! summary and figures.

use anyhow::Context;
use ecodrive::config::VehicleConfig;
use ecodrive::sim::metrics::{summarize, Summary};
use ecodrive::sim::{run, SimOptions, SimResult, SplitMode};
use ecodrive::Car;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `ecodrive run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Preset.
    #[command(flatten)]
    pub preset: super::PresetArg,
    /// Built-in scenario name (see `ecodrive scenario list`) or scenario file.
    #[arg(long, default_value = "analog-11084")]
    pub scenario: String,
    /// Output directory (timeseries.csv, summary.json, figures).
    #[arg(long, default_value = "out/run")]
    pub out: PathBuf,
    /// Apply the OCP's planned split instead of re-splitting the planned
    /// total torque on the plant maps.
    #[arg(long)]
    pub planned_split: bool,
    /// Turn the safety layer off (for studies; counts still reported).
    #[arg(long)]
    pub no_safety: bool,
    /// Write the OCP instance (`ecodrive-ocp/1`) of these update indices to the output directory.
    #[arg(long, value_name = "K", num_args = 1..)]
    pub export_ocp: Vec<usize>,
    /// Skip the figures.
    #[arg(long)]
    pub no_figures: bool,
    /// Write into a non-empty output directory that ecodrive did not make
    /// (its files are left alone; ours are written beside them).
    #[arg(long)]
    pub force: bool,
}

/// Simulation options from the command line.
pub fn sim_options(planned_split: bool, no_safety: bool) -> SimOptions {
    SimOptions {
        split: if planned_split {
            SplitMode::Planned
        } else {
            SplitMode::Resplit
        },
        safety: !no_safety,
        ..SimOptions::default()
    }
}

/// Print the readable summary table.
pub fn print_summary(s: &Summary) {
    println!(
        "scenario {} — {:.1} s trip, {:.0} m segment",
        s.scenario, s.duration_s, s.segment_m
    );
    println!(
        "  energy      ego {:>7.1} Wh/km   lead {:>7.1} Wh/km   saving {:>5.1} %   R_SOC {:>5.1} %",
        s.ego_wh_per_km, s.lead_wh_per_km, s.segment_saving_pct, s.r_soc_pct
    );
    println!(
        "  split       R_m applied {:>5.2} %   planned {:>5.2} %   instantaneous optimum {:>5.2} %",
        s.r_m_pct, s.r_m_planned_pct, s.r_m_instantaneous_pct
    );
    println!("  safety      collisions {}   red crossings {}   yellow {}   min gap {:.2} m   min headway {:.2} s   min TTC {:.2} s", s.collisions, s.red_crossings, s.yellow_crossings, s.min_gap_m, s.min_time_headway_s, s.min_ttc_s);
    println!("  headway     moving time below 1 s {:.1} %   below h_min {:.1} %   gap guard {} steps capped, {} emergency", s.time_headway_below_1s_pct, s.time_headway_below_min_pct, s.guard_steps, s.guard_emergency_steps);
    println!(
        "  comfort     max |a| {:.2} m/s²   jerk RMS {:.2} / max {:.2} m/s³   travel time {:.1} s",
        s.accel_max_abs_mps2, s.jerk_rms_mps3, s.jerk_max_mps3, s.travel_time_s
    );
    println!("  solver      {} updates   solve mean {:.2} ms  median {:.2}  p95 {:.2}  max {:.2} ms   iterations mean {:.1} max {}   candidates {:.2} (+{} pruned)", s.updates, 1e3 * s.solve_time_mean_s, 1e3 * s.solve_time_median_s, 1e3 * s.solve_time_p95_s, 1e3 * s.solve_time_max_s, s.iterations_mean, s.iterations_max, s.candidates_mean, s.candidates_pruned);
    println!("  fallbacks   {} (shifted plan {}, car-following {})   failures {}   safety interventions {} ({} steps)", s.fallbacks, s.fallbacks_shifted, s.fallbacks_car_following, s.solver_failures, s.safety_interventions, s.safety_steps);
    if s.solver_failures > 0 {
        println!("  failures    non-finite {}   iteration limit {}   time limit {}   infeasible {}   numerical {}   injected {}   other {}", s.failed_non_finite, s.failed_max_iterations, s.failed_max_time, s.failed_infeasible, s.failed_numerical, s.failed_injected, s.failed_other);
    }
    println!("  torques     largest step {:.2} N·m   rate-limited steps {}   largest traction shortfall {:.2} N·m", s.torque_step_max_nm, s.rate_limited_steps, s.traction_shortfall_max_nm);
    if !s.segment_complete {
        println!("  note        the ego did not reach the lead's final position within the run: its energy covers a shorter stretch");
    }
    if s.signals_extrapolated > 0 {
        println!(
            "  note        {} signal timeline(s) ended before the run did; extended by repeating their last cycle",
            s.signals_extrapolated
        );
    }
}

/// Serialize `rows` as CSV (header from the first row's fields).
pub fn csv_bytes<T: serde::Serialize>(rows: &[T]) -> anyhow::Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r)?;
    }
    w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))
}

/// Write `bytes` to `path` atomically, naming the file on error.
pub fn write_file(path: &Path, bytes: impl AsRef<[u8]>) -> anyhow::Result<()> {
    ecodrive::io::write_atomic(path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// Write timeseries.csv, summary.json, crossings.csv and updates.csv of a
/// run into `dir` (each atomically).
pub fn write_outputs(dir: &Path, res: &SimResult, s: &Summary) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    write_file(&dir.join("timeseries.csv"), csv_bytes(&res.steps)?)?;
    write_file(&dir.join("summary.json"), serde_json::to_string_pretty(s)?)?;
    write_file(&dir.join("crossings.csv"), csv_bytes(&res.crossings)?)?;
    write_file(&dir.join("updates.csv"), csv_bytes(&res.updates)?)?;
    Ok(())
}

/// Run `ecodrive run`.
pub fn run_cmd(cfg: &VehicleConfig, args: RunArgs) -> anyhow::Result<ExitCode> {
    let out = ecodrive::io::OutputDir::prepare(&args.out, args.force)?;
    let car = Car::new(cfg.clone())?;
    let plant = car.plant();
    let sc = ecodrive::scenario::load(&args.scenario)?;
    let mut opts = sim_options(args.planned_split, args.no_safety);
    opts.export_updates = args.export_ocp.clone();
    let res = run(&car, &sc, &opts);
    let s = summarize(cfg, plant, &sc, &res);
    write_outputs(&args.out, &res, &s)?;
    for (k, label, inst) in &res.exported {
        let safe: String = label
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        let p = args.out.join(format!("ocp_update{k:04}_{safe}.json"));
        write_file(&p, serde_json::to_string(inst)?)?;
        println!("wrote {}", p.display());
    }
    if !args.no_figures {
        ecodrive::report::run_plots::draw_all(plant, &sc, &res, &args.out)?;
    }
    out.finish()?;
    print_summary(&s);
    println!("wrote {}", args.out.display());
    let missing: Vec<usize> = args
        .export_ocp
        .iter()
        .copied()
        .filter(|k| !res.exported.iter().any(|(e, _, _)| e == k))
        .collect();
    if !missing.is_empty() {
        anyhow::bail!(
            "--export-ocp {}: the run had {} MPC updates (indices 0..={}), so nothing was exported for {}; the other outputs are written",
            missing.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(" "),
            res.updates.len(),
            res.updates.len().saturating_sub(1),
            if missing.len() == 1 { "it" } else { "them" }
        );
    }
    let ok = s.collisions == 0 && s.red_crossings == 0;
    Ok(if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
