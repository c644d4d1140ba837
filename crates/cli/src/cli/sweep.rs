//! `ecodrive sweep`: scenarios × noise configurations × seeds, in parallel,
//! optionally one deterministic shard of the grid; `ecodrive sweep merge`
//! combines shard outputs.

use super::run::sim_options;
use anyhow::{bail, Context};
use ecodrive::config::VehicleConfig;
use ecodrive::mpc::noise::NoiseConfig;
use ecodrive::report::sweep::markdown;
use ecodrive::study::sweep::{
    merge_dirs, read_dir, run_specs, write_dir, Grid, Journal, Manifest, Shard, SweepOptions,
    Table, JOURNAL_NAME, MANIFEST_FORMAT,
};
use ecodrive::Car;
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

/// Arguments of `ecodrive sweep`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SweepArgs {
    /// Preset.
    #[command(flatten)]
    pub preset: super::PresetArg,
    /// `merge`: combine shard outputs.
    #[command(subcommand)]
    pub cmd: Option<SweepCmd>,
    /// Grid file (TOML: scenarios, [[noise]], seeds, master_seed); overrides
    /// the grid flags.
    #[arg(long, value_name = "FILE")]
    pub grid: Option<PathBuf>,
    /// Scenarios (names or paths), comma separated.
    #[arg(long, value_delimiter = ',', default_value = "analog-11084")]
    pub scenarios: Vec<String>,
    /// Acceleration noise σ values, m/s², comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0",
        allow_hyphen_values = true,
        value_parser = super::values::non_negative
    )]
    pub sigma: Vec<f64>,
    /// Acceleration noise μ values, m/s², comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0",
        allow_hyphen_values = true,
        value_parser = super::values::any_finite
    )]
    pub mu: Vec<f64>,
    /// Phase-shift windows P_s, s, comma separated.
    #[arg(long, value_delimiter = ',', default_value = "0", allow_hyphen_values = true, value_parser = super::values::non_negative)]
    pub phase: Vec<f64>,
    /// Ambient temperatures, °C, comma separated (a grid dimension; default:
    /// the preset's `environment.ambient_temperature_c` only).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub ambient_temperature_c: Vec<f64>,
    /// Seeds per (scenario, noise configuration).
    #[arg(long, default_value_t = 4)]
    pub seeds: usize,
    /// Master seed.
    #[arg(long, default_value_t = 0)]
    pub master_seed: u64,
    /// Run only shard I of N (1-based), e.g. `--shard 3/16`.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Output directory (sweep.csv, sweep.parquet, sweep.json, report.md).
    #[arg(long, default_value = "out/sweep")]
    pub out: PathBuf,
    /// Keep the MPC's wall-time budgets (results then depend on machine load).
    #[arg(long)]
    pub timed: bool,
    /// Apply the OCP's planned split instead of re-splitting on the plant maps.
    #[arg(long)]
    pub planned_split: bool,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = super::values::threads)]
    pub threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Write into a non-empty output directory that ecodrive did not make
    /// (its files are left alone; ours are written beside them).
    #[arg(long)]
    pub force: bool,
}

/// Sweep subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum SweepCmd {
    /// Combine shard output directories into the table of the whole grid.
    Merge(MergeArgs),
}

/// Arguments of `ecodrive sweep merge`.
#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// Shard output directories (each with sweep.json and sweep.csv).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output directory of the merged table (not one of the shard
    /// directories).
    #[arg(long, default_value = "out/sweep")]
    pub out: PathBuf,
    /// Write into a non-empty output directory that ecodrive did not make
    /// (its files are left alone; ours are written beside them).
    #[arg(long)]
    pub force: bool,
}

/// The grid from the file or the flags (σ × μ × P_s product).
fn grid_of(args: &SweepArgs) -> anyhow::Result<Grid> {
    if let Some(p) = &args.grid {
        return Grid::from_file(p).with_context(|| format!("reading grid {}", p.display()));
    }
    let mut noise = Vec::new();
    for &s in &args.sigma {
        for &m in &args.mu {
            for &p in &args.phase {
                noise.push(NoiseConfig {
                    sigma_mps2: s,
                    mu_mps2: m,
                    phase_s: p,
                });
            }
        }
    }
    let g = Grid {
        scenarios: args.scenarios.clone(),
        noise,
        seeds: args.seeds,
        master_seed: args.master_seed,
        ambient_temperature_c: args.ambient_temperature_c.clone(),
    };
    g.validate().context("grid from the command-line flags")?;
    Ok(g)
}

/// Run `ecodrive sweep`.
pub fn run(cfg: &VehicleConfig, args: SweepArgs) -> anyhow::Result<ExitCode> {
    if let Some(SweepCmd::Merge(m)) = args.cmd {
        return run_merge(m);
    }
    let grid = grid_of(&args)?;
    grid.validate_for(cfg)
        .context("the grid's ambient temperatures for this preset")?;
    let shard = match &args.shard {
        Some(s) => Shard::parse(s)?,
        None => Shard::ALL,
    };
    let out = ecodrive::io::OutputDir::prepare_keeping(&args.out, args.force, &[JOURNAL_NAME])?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()
        .context("building the thread pool")?;
    let t0 = Instant::now();
    let car = Car::new(cfg.clone())?;
    let mut scenarios = BTreeMap::new();
    for name in &grid.scenarios {
        let sc =
            ecodrive::scenario::load(name).with_context(|| format!("loading scenario `{name}`"))?;
        scenarios.insert(name.clone(), Arc::new(sc));
    }
    let all_specs = grid.shard_checked(shard)?;
    // Runs finished by an earlier, interrupted invocation of the same sweep.
    let key = serde_json::to_string(&(
        &grid,
        shard,
        !args.timed,
        args.planned_split,
        cfg.to_toml(),
        env!("CARGO_PKG_VERSION"),
    ))?;
    let (journal, done) = Journal::open(&args.out, &key)?;
    let done_ix: std::collections::BTreeSet<usize> = done.iter().map(|r| r.0).collect();
    let specs: Vec<_> = all_specs
        .iter()
        .filter(|s| !done_ix.contains(&s.index))
        .cloned()
        .collect();
    if !done_ix.is_empty() {
        eprintln!(
            "resuming: {} of {} runs already finished in {} ({JOURNAL_NAME}); running the other {}",
            done_ix.len(),
            all_specs.len(),
            args.out.display(),
            specs.len()
        );
    }
    let journal_err = std::sync::Mutex::new(None);
    let bar = if args.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(specs.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} runs (eta {eta}) {msg}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let opts = SweepOptions {
        sim: sim_options(args.planned_split, false),
        deterministic: !args.timed,
    };
    let runs = pool.install(|| {
        run_specs(&car, &scenarios, &specs, &opts, &|r| {
            bar.set_message(format!(
                "{} {} #{}: R_SOC {:.1} %",
                r.spec.scenario,
                r.spec.noise.label(),
                r.spec.seed_index,
                r.summary.r_soc_pct
            ));
            bar.inc(1);
            if let Err(e) = journal.record(r) {
                journal_err
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .get_or_insert(e);
            }
        })
    });
    bar.finish_and_clear();
    if let Some(e) = journal_err.into_inner().unwrap_or_else(|e| e.into_inner()) {
        return Err(e).context("recording finished runs");
    }
    let wall = t0.elapsed().as_secs_f64();
    let table = Table::from_journal_and_runs(done, &runs)?;
    let manifest = Manifest {
        format: MANIFEST_FORMAT.into(),
        grid,
        shard,
        deterministic: opts.deterministic,
        columns: table.columns.clone(),
        types: table.types.clone(),
        run_indices: all_specs.iter().map(|s| s.index).collect(),
        wall_s: wall,
        threads: pool.current_num_threads(),
    };
    write_dir(&args.out, &table, &manifest)
        .with_context(|| format!("writing {}", args.out.display()))?;
    journal.remove()?;
    let md = markdown(
        &table,
        &format!(
            "ecodrive sweep, shard {}/{} ({} runs, {wall:.1} s on {} threads)",
            shard.index,
            shard.count,
            table.rows.len(),
            manifest.threads
        ),
    );
    super::run::write_file(&args.out.join("report.md"), &md)?;
    out.finish()?;
    print!("{md}");
    println!(
        "{} runs in {wall:.1} s ({:.1} runs/min); tables in {}",
        runs.len(),
        60.0 * runs.len() as f64 / wall.max(1e-9),
        args.out.display()
    );
    let s = table.safety_totals();
    Ok(if s.collisions + s.red_crossings == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn run_merge(args: MergeArgs) -> anyhow::Result<ExitCode> {
    // The merged table must not replace one of its inputs.
    if let Ok(out) = args.out.canonicalize() {
        for d in &args.dirs {
            if d.canonicalize().is_ok_and(|d| d == out) {
                bail!(
                    "--out {} is the shard directory {}: merging into it would overwrite that shard; choose another --out",
                    args.out.display(),
                    d.display()
                );
            }
        }
    }
    let mut parts = Vec::new();
    for d in &args.dirs {
        let (m, t) = read_dir(d).with_context(|| format!("reading shard {}", d.display()))?;
        parts.push((d.clone(), m, t));
    }
    if parts.is_empty() {
        bail!("no shard directory given");
    }
    let (m, t) = merge_dirs(&parts)?;
    let out = ecodrive::io::OutputDir::prepare(&args.out, args.force)?;
    write_dir(&args.out, &t, &m).with_context(|| format!("writing {}", args.out.display()))?;
    let md = markdown(
        &t,
        &format!("ecodrive sweep, {} shards merged", parts.len()),
    );
    super::run::write_file(&args.out.join("report.md"), &md)?;
    out.finish()?;
    print!("{md}");
    println!(
        "merged {} shards, {} runs, into {}",
        parts.len(),
        t.rows.len(),
        args.out.display()
    );
    Ok(ExitCode::SUCCESS)
}
