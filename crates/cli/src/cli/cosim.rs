//! `ecodrive cosim`: live co-simulation in SUMO (docs/COSIM.md).

use anyhow::{bail, Context};
use ecodrive::config::VehicleConfig;
use ecodrive::cosim::metrics::{summarize, Summary, VehicleMetrics};
use ecodrive::cosim::plots::{penetration_figure, time_space, PenetrationRow};
use ecodrive::cosim::replay::{replay_all, Replay, ReplayRecording};
use ecodrive::cosim::{
    find_sumo, run, run_with_baseline_then, CosimOptions, CosimResult, PredictorKind, SumoInputs,
};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The lead predictor as named on the command line: one value per
/// [`PredictorKind`] of the library, same names, same descriptions (the
/// library does not depend on clap).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Predictor {
    /// SUMO simulates one horizon ahead from a saved state (the controlled
    /// cars following their current plans), the lead is recorded, the
    /// state restored: the ideal prediction inside a live run.
    Oracle,
    /// The lead keeps its current speed.
    ConstantSpeed,
    /// The lead keeps its current acceleration (never reversing).
    ConstantAccel,
    /// The lead follows a car-following law (IDM) behind its own leader
    /// (at that leader's current speed) and stops for signals that will
    /// not be green when it gets there.
    Model,
}

impl Predictor {
    /// The library's predictor of this name.
    pub fn kind(self) -> PredictorKind {
        match self {
            Self::Oracle => PredictorKind::Oracle,
            Self::ConstantSpeed => PredictorKind::ConstantSpeed,
            Self::ConstantAccel => PredictorKind::ConstantAccel,
            Self::Model => PredictorKind::Model,
        }
    }
}

/// Arguments of `ecodrive cosim`.
#[derive(Debug, clap::Args)]
pub struct CosimArgs {
    /// Preset.
    #[command(flatten)]
    pub preset: super::PresetArg,
    /// SUMO configuration (`.sumocfg`); or give --net and --routes.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["net", "routes"])]
    pub sumo_cfg: Option<PathBuf>,
    /// SUMO network (`.net.xml`).
    #[arg(long, value_name = "FILE")]
    pub net: Option<PathBuf>,
    /// SUMO route files.
    #[arg(long, value_name = "FILE", value_delimiter = ',')]
    pub routes: Vec<PathBuf>,
    /// SUMO additional files.
    #[arg(long, value_name = "FILE", value_delimiter = ',')]
    pub additional: Vec<PathBuf>,
    /// Vehicles controlled by id.
    #[arg(long, value_name = "ID", value_delimiter = ',')]
    pub ego: Vec<String>,
    /// Share(s) of the matching vehicles controlled; several values run the
    /// penetration study.
    #[arg(long, value_name = "P", value_delimiter = ',')]
    pub penetration: Vec<f64>,
    /// Vehicle type id or vehicle class the penetration draws from.
    #[arg(long, value_name = "TYPE", default_value = "passenger")]
    pub controlled_type: String,
    /// Lead predictor.
    #[arg(long, value_enum, default_value = "constant-accel")]
    pub predictor: Predictor,
    /// SUMO seed (and the seed of the controlled-vehicle draw).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Seeds of the penetration study: seed, seed+1, …
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// End of the simulation, s.
    #[arg(long, default_value_t = 3600.0)]
    pub until: f64,
    /// The `sumo` binary (default: $SUMO_HOME/bin/sumo, then PATH).
    #[arg(long, value_name = "FILE")]
    pub sumo_binary: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "out/cosim")]
    pub out: PathBuf,
    /// Skip the figures.
    #[arg(long)]
    pub no_figures: bool,
    /// Controlled cars keep speed mode 0 everywhere: no yield zones at
    /// signalised junctions, so SUMO never holds them (and they do not
    /// yield on a permissive green: docs/COSIM.md, "Safety at junctions").
    #[arg(long)]
    pub no_yield_zones: bool,
    /// For comparison only: controlled cars do not drop back for a
    /// strategic lane change that SUMO's lane-change model finds blocked
    /// (theirs, or one they block), and two of them side by side that need
    /// each other's lanes can block each other for good (docs/COSIM.md,
    /// "Lane changes").
    #[arg(long)]
    pub no_lane_change_room: bool,
    /// Every lead is predicted by --predictor, also a controlled one
    /// (default: a controlled car behind another controlled car predicts
    /// it by that car's current plan, shared over V2V).
    #[arg(long)]
    pub no_shared_plans: bool,
    /// Skip the replays (default: each car named by --ego also drives the
    /// reference's protocol behind its own baseline trip, recorded in the
    /// baseline run: `replay` in summary.json and report.md; penetration
    /// studies never replay).
    #[arg(long)]
    pub no_replay: bool,
}

fn inputs(a: &CosimArgs) -> anyhow::Result<SumoInputs> {
    if let Some(c) = &a.sumo_cfg {
        return Ok(SumoInputs::Config(c.clone()));
    }
    match &a.net {
        Some(net) if !a.routes.is_empty() => Ok(SumoInputs::Files {
            net: net.clone(),
            routes: a.routes.clone(),
            additional: a.additional.clone(),
        }),
        Some(_) => bail!("--net needs --routes FILE[,FILE…]"),
        None => bail!("give --sumo-cfg FILE, or --net FILE and --routes FILE[,FILE…]"),
    }
}

fn progress_bar(label: &str, begin: f64, until: f64) -> indicatif::ProgressBar {
    let pb = indicatif::ProgressBar::new(((until - begin).max(1.0)) as u64);
    pb.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg:>28} [{bar:30}] {pos}/{len} s simulated, {elapsed}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    pb.set_message(label.to_string());
    pb
}

fn one_run(car: &ecodrive::Car, opts: &CosimOptions, label: &str) -> anyhow::Result<CosimResult> {
    let pb = progress_bar(label, 0.0, opts.until_s.min(1e6));
    let res = run(car, opts, &|t| pb.set_position(t.max(0.0) as u64));
    pb.finish_and_clear();
    Ok(res?)
}

fn write_csv<T: serde::Serialize>(
    path: &Path,
    rows: impl IntoIterator<Item = T>,
) -> anyhow::Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    for r in rows {
        w.serialize(r)?;
    }
    w.flush()?;
    Ok(())
}

#[derive(serde::Serialize)]
struct VehicleRow<'a> {
    id: &'a str,
    vtype: &'a str,
    controlled: bool,
    depart_s: f64,
    arrive_s: f64,
    travel_time_s: f64,
    distance_m: f64,
    wh: f64,
    wh_per_km: f64,
    soc_end: f64,
    stops: usize,
    followed_controlled: bool,
    collisions: usize,
    teleports: usize,
    emergency_brakes: usize,
    baseline_travel_time_s: f64,
    baseline_wh_per_km: f64,
    baseline_stops: Option<usize>,
}

fn report_md(s: &Summary, args: &CosimArgs) -> String {
    let mut r = String::new();
    let _ = writeln!(r, "# ecodrive co-simulation in SUMO\n");
    let _ = writeln!(
        r,
        "{} · seed {} · predictor `{}` · {:.0} s simulated · {} vehicles, {} controlled\n",
        s.sumo_version, s.seed, s.predictor, s.simulated_s, s.fleet.vehicles, s.fleet.controlled
    );
    let _ = writeln!(
        r,
        "Command: `ecodrive cosim {}`\n",
        std::env::args().skip(2).collect::<Vec<_>>().join(" ")
    );
    let _ = args;
    let _ = writeln!(
        r,
        "## Controlled cars (against the same vehicle driven by SUMO, same seed)\n"
    );
    let _ = writeln!(r, "| id | R_SOC % | replay R_SOC % | replay saving % | Wh/km | baseline Wh/km | travel s | baseline s | stops | base stops | collisions | red | junction holds | lane-change room steps | safety | fallbacks | leader changes | lead RMSE m | predict ms | update ms |");
    let _ = writeln!(
        r,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for c in &s.controlled {
        let (replay, saving) = c.replay.as_ref().map_or(("–".into(), "–".into()), |p| {
            (
                format!("{:.1}", p.r_soc_pct),
                format!("{:.1}", p.saving_pct),
            )
        });
        let _ = writeln!(
            r,
            "| {} | {:.1} | {} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {:.2} | {:.1} |",
            c.id, c.r_soc_pct, replay, saving, c.wh_per_km, c.baseline_wh_per_km, c.travel_time_s, c.baseline_travel_time_s,
            c.stops, c.baseline_stops, c.collisions, c.red_crossings, c.junction_holds,
            c.lane_change_room_steps, c.safety_interventions, c.fallbacks,
            c.leader_changes, c.prediction_rmse_m, c.prediction_cost_ms, c.update_mean_ms
        );
    }
    if s.controlled.iter().any(|c| c.replay.is_some()) {
        let _ = writeln!(
            r,
            "\nReplay: the reference's protocol on this run's baseline. The closed loop follows the car's own SUMO-driven trip, with the ideal prediction of that trip and of the signals it met, and is measured against the trip's energy: R_SOC at the trip's end as the reference measures it, and the saving over the same stretch of road, the like-for-like figure beside this run's R_SOC (`replay/ID.json`: `ecodrive run --scenario OUT/replay/ID.json` reruns it)."
        );
    }
    let f = &s.fleet;
    let _ = writeln!(r, "\n## Fleet\n");
    let _ = writeln!(r, "| | this run | baseline |\n|---|---|---|");
    let _ = writeln!(
        r,
        "| Wh/km, all vehicles | {:.1} | {:.1} |",
        f.wh_per_km, f.baseline_wh_per_km
    );
    let _ = writeln!(
        r,
        "| Wh/km, controlled cars | {:.1} | {:.1} |",
        f.controlled_wh_per_km, f.controlled_baseline_wh_per_km
    );
    let _ = writeln!(
        r,
        "| Wh/km, SUMO-driven vehicles | {:.1} | {:.1} |",
        f.uncontrolled_wh_per_km, f.uncontrolled_baseline_wh_per_km
    );
    let _ = writeln!(
        r,
        "| mean travel time (arrived in both), s | {:.1} | {:.1} |",
        f.travel_time_mean_s, f.baseline_travel_time_mean_s
    );
    let _ = writeln!(
        r,
        "| stops per vehicle | {:.2} | {:.2} |",
        f.stops_mean, f.baseline_stops_mean
    );
    let _ = writeln!(
        r,
        "| arrived (throughput) | {} | {} |",
        f.arrived, f.baseline_arrived
    );
    let _ = writeln!(
        r,
        "| collisions (SUMO) | {} | {} |",
        f.collisions, f.baseline_collisions
    );
    let _ = writeln!(
        r,
        "| teleports (SUMO) | {} | {} |",
        f.teleports, f.baseline_teleports
    );
    let _ = writeln!(
        r,
        "| emergency braking (SUMO) | {} | {} |",
        f.emergency_brakes, f.baseline_emergency_brakes
    );
    let fo = &s.followers;
    let _ = writeln!(
        r,
        "\n## Vehicles that followed a controlled car ({})\n",
        fo.vehicles
    );
    let _ = writeln!(r, "| | this run | baseline |\n|---|---|---|");
    let _ = writeln!(
        r,
        "| Wh/km | {:.1} | {:.1} |",
        fo.wh_per_km, fo.baseline_wh_per_km
    );
    let _ = writeln!(
        r,
        "| mean travel time, s | {:.1} | {:.1} |",
        fo.travel_time_mean_s, fo.baseline_travel_time_mean_s
    );
    let _ = writeln!(
        r,
        "| stops per vehicle | {:.2} | {:.2} |",
        fo.stops_mean, fo.baseline_stops_mean
    );
    let sp = &s.signal_prediction;
    let _ = writeln!(
        r,
        "\n## Signal predictions (first signal ahead, next change)\n"
    );
    let _ = writeln!(r, "fixed-time: {} predictions, mean |error| {:.2} s; actuated: {} predictions, mean |error| {:.2} s, bias {:.2} s (negative: the switch came later than predicted).\n", sp.fixed_n, sp.fixed_mae_s, sp.actuated_n, sp.actuated_mae_s, sp.actuated_bias_s);
    let t = &s.timing;
    let _ = writeln!(r, "## Timing\n\nwall {:.1} s · TraCI {:.1} s ({:.3} ms per step, {} round trips) · MPC {:.1} s · oracle look-aheads {:.1} s · {} steps\n", t.wall_s, t.traci_s, t.traci_per_step_ms, t.round_trips, t.mpc_s, t.oracle_s, t.steps);
    let _ = writeln!(r, "Energy: {}.", s.energy_note);
    r
}

/// The replays of the cars `rec` recorded in a finished baseline run
/// (none if the baseline failed).
fn replays(
    car: &ecodrive::Car,
    rec: &ReplayRecording,
    inputs: &SumoInputs,
    seed: u64,
    base: &Result<CosimResult, ecodrive::cosim::CosimError>,
) -> Vec<(String, Result<Replay, ecodrive::cosim::CosimError>)> {
    match (base, inputs.net_file()) {
        (Ok(_), Ok(net)) => replay_all(car, rec, &net, seed),
        _ => Vec::new(),
    }
}

/// Write each replay's scenario to `OUT/replay/ID.json` and put its
/// summary into `s`; a car whose trip could not be imported is said on
/// stderr and keeps no replay.
fn attach_replays(
    replays: Vec<(String, Result<Replay, ecodrive::cosim::CosimError>)>,
    out: &Path,
    s: &mut Summary,
) -> anyhow::Result<()> {
    let dir = out.join("replay");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    for (id, r) in replays {
        match r {
            Ok(r) => {
                let file = dir.join(format!("{}.json", file_stem(&id)));
                ecodrive::scenario::format::write_path(&r.scenario, &file)?;
                if let Some(c) = s.controlled.iter_mut().find(|c| c.id == id) {
                    c.replay = Some(r.summary);
                }
            }
            Err(e) => eprintln!("warning: no replay of `{id}`: {e}"),
        }
    }
    Ok(())
}

/// `id` as a file name: characters other than ASCII letters, digits, `.`,
/// `_` and `-` become `_`.
fn file_stem(id: &str) -> String {
    id.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Run `ecodrive cosim`.
pub fn run_cmd(cfg: &VehicleConfig, args: CosimArgs) -> anyhow::Result<ExitCode> {
    let sumo = find_sumo(args.sumo_binary.as_deref())?;
    let inputs = inputs(&args)?;
    for &p in &args.penetration {
        if !(0.0..=1.0).contains(&p) {
            bail!("--penetration: expected shares in [0, 1], found {p}");
        }
    }
    if args.ego.is_empty() && args.penetration.iter().all(|&p| p == 0.0) {
        bail!("nothing to control: give --ego ID[,ID…] and/or --penetration P with P > 0");
    }
    if args.seeds == 0 {
        bail!("--seeds: expected at least 1");
    }
    if args.until.is_nan() || args.until <= 0.0 {
        bail!(
            "--until: expected a positive end time, found {}",
            args.until
        );
    }
    let car = ecodrive::Car::new(cfg.clone())?;
    let plant = car.plant().clone();
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut base_opts = CosimOptions::new(sumo, inputs, args.out.clone());
    base_opts.until_s = args.until;
    base_opts.ego = args.ego.clone();
    base_opts.controlled_type = Some(args.controlled_type.clone());
    base_opts.predictor = args.predictor.kind();
    base_opts.right_of_way = !args.no_yield_zones;
    base_opts.lane_change_room = !args.no_lane_change_room;
    base_opts.shared_plans = !args.no_shared_plans;
    let study = args.penetration.len() > 1 || args.seeds > 1;
    if !study {
        let p = args.penetration.first().copied().unwrap_or(0.0);
        let mut o = base_opts.clone();
        o.seed = args.seed;
        o.penetration = p;
        let mut b = o.clone();
        b.control = false;
        if !args.no_replay && !args.ego.is_empty() {
            b.replay = Some(ReplayRecording::new(&args.out, &args.ego));
        }
        // the two runs are independent: side by side, each with its SUMO
        let bars = indicatif::MultiProgress::new();
        let pb_base = bars.add(progress_bar(
            "baseline (SUMO drives)",
            0.0,
            b.until_s.min(1e6),
        ));
        let pb_run = bars.add(progress_bar("co-simulation", 0.0, o.until_s.min(1e6)));
        // the replays run as soon as the baseline has ended, beside the
        // co-simulation's last steps
        let (base, res, replayed) = run_with_baseline_then(
            &car,
            &o,
            &b,
            &|control, t| {
                let pb = if control { &pb_run } else { &pb_base };
                pb.set_position(t.max(0.0) as u64);
            },
            |base| match &b.replay {
                Some(rec) => {
                    pb_base.set_message("baseline done: replaying");
                    replays(&car, rec, &b.inputs, args.seed, base)
                }
                None => Vec::new(),
            },
        );
        pb_base.finish_and_clear();
        pb_run.finish_and_clear();
        let (base, res) = (base?, res?);
        let (mut s, vm, bm) = summarize(
            cfg,
            &plant,
            &res,
            &base,
            args.predictor.kind().as_str(),
            args.seed,
            p,
        );
        attach_replays(replayed.unwrap_or_default(), &args.out, &mut s)?;
        write_single(&args, &res, &s, &vm, &bm)?;
        print_summary(&s);
        let ok = s
            .controlled
            .iter()
            .all(|c| c.collisions == 0 && c.red_crossings == 0);
        return Ok(if ok {
            ExitCode::SUCCESS
        } else {
            ExitCode::from(1)
        });
    }
    // the penetration study
    let mut pens = args.penetration.clone();
    if pens.is_empty() {
        pens.push(0.0);
    }
    let mut per_seed: Vec<(f64, u64, Summary)> = Vec::new();
    for s in 0..args.seeds {
        let seed = args.seed + s;
        let mut b = base_opts.clone();
        b.seed = seed;
        b.control = false;
        b.penetration = 0.0;
        let base = one_run(&car, &b, &format!("seed {seed}: baseline"))?;
        for &p in &pens {
            let mut o = base_opts.clone();
            o.seed = seed;
            o.penetration = p;
            if p == 0.0 && args.ego.is_empty() {
                let (sm, _, _) = summarize(
                    cfg,
                    &plant,
                    &base,
                    &base,
                    args.predictor.kind().as_str(),
                    seed,
                    p,
                );
                per_seed.push((p, seed, sm));
                continue;
            }
            let res = one_run(&car, &o, &format!("seed {seed}: {:.0} %", 100.0 * p))?;
            let (sm, _, _) = summarize(
                cfg,
                &plant,
                &res,
                &base,
                args.predictor.kind().as_str(),
                seed,
                p,
            );
            eprintln!(
                "seed {seed} penetration {:>5.1} %: {} controlled, fleet {:.1} Wh/km (baseline {:.1}), collisions {}, red crossings {}",
                100.0 * p,
                sm.fleet.controlled,
                sm.fleet.wh_per_km,
                sm.fleet.baseline_wh_per_km,
                sm.fleet.collisions,
                sm.controlled.iter().map(|c| c.red_crossings).sum::<usize>()
            );
            per_seed.push((p, seed, sm));
        }
    }
    let rows: Vec<PenetrationRow> = pens
        .iter()
        .map(|&p| {
            let sel: Vec<&Summary> = per_seed.iter().filter(|r| r.0 == p).map(|r| &r.2).collect();
            let m = |f: fn(&Summary) -> f64| {
                let v: Vec<f64> = sel.iter().map(|s| f(s)).filter(|x| x.is_finite()).collect();
                if v.is_empty() {
                    f64::NAN
                } else {
                    v.iter().sum::<f64>() / v.len() as f64
                }
            };
            PenetrationRow {
                penetration: p,
                seeds: sel.len(),
                controlled: m(|s| s.fleet.controlled as f64),
                fleet_wh_per_km: m(|s| s.fleet.wh_per_km),
                fleet_baseline_wh_per_km: m(|s| s.fleet.baseline_wh_per_km),
                controlled_wh_per_km: m(|s| s.fleet.controlled_wh_per_km),
                uncontrolled_wh_per_km: m(|s| s.fleet.uncontrolled_wh_per_km),
                travel_time_mean_s: m(|s| s.fleet.travel_time_mean_s),
                baseline_travel_time_mean_s: m(|s| s.fleet.baseline_travel_time_mean_s),
                stops_mean: m(|s| s.fleet.stops_mean),
                arrived: m(|s| s.fleet.arrived as f64),
                collisions: sel.iter().map(|s| s.fleet.collisions).sum(),
                red_crossings: sel
                    .iter()
                    .flat_map(|s| s.controlled.iter())
                    .map(|c| c.red_crossings)
                    .sum(),
                teleports: sel.iter().map(|s| s.fleet.teleports).sum(),
            }
        })
        .collect();
    write_csv(&args.out.join("penetration.csv"), &rows)?;
    let sj = args.out.join("penetration.json");
    let runs: Vec<&Summary> = per_seed.iter().map(|r| &r.2).collect();
    std::fs::write(
        &sj,
        serde_json::to_string_pretty(&serde_json::json!({"rows": rows, "runs": runs}))?,
    )
    .with_context(|| format!("writing {}", sj.display()))?;
    let mut md = String::from("# Penetration study\n\n");
    let _ = writeln!(
        md,
        "Predictor `{}`, seeds {}…{}, controlled type `{}`.\n",
        args.predictor.kind().as_str(),
        args.seed,
        args.seed + args.seeds - 1,
        args.controlled_type
    );
    let _ = writeln!(
        md,
        "Energy: each vehicle over the stretch it drove in both runs; in parentheses the same vehicles and stretches with SUMO driving everybody (the baseline run).\n"
    );
    let _ = writeln!(md, "| penetration | controlled | fleet Wh/km | controlled Wh/km | SUMO-driven Wh/km | travel time s | stops/veh | arrived | collisions | red crossings | teleports |");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|");
    // A mean over the seeds: a whole number (one seed) without decimals;
    // none at all ("–": no controlled or no SUMO-driven car) as a dash.
    let mean = |x: f64, decimals: usize| {
        if !x.is_finite() {
            "–".to_string()
        } else if (x - x.round()).abs() < 1e-9 && decimals <= 1 {
            format!("{x:.0}")
        } else {
            format!("{x:.decimals$}")
        }
    };
    let value = |x: f64, decimals: usize| {
        if x.is_finite() {
            format!("{x:.decimals$}")
        } else {
            "–".to_string()
        }
    };
    for r in &rows {
        let fleet = format!(
            "{} ({})",
            value(r.fleet_wh_per_km, 1),
            value(r.fleet_baseline_wh_per_km, 1)
        );
        let travel = format!(
            "{} ({})",
            value(r.travel_time_mean_s, 1),
            value(r.baseline_travel_time_mean_s, 1)
        );
        let _ = writeln!(
            md,
            "| {:.0} % | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            100.0 * r.penetration,
            mean(r.controlled, 1),
            fleet,
            value(r.controlled_wh_per_km, 1),
            value(r.uncontrolled_wh_per_km, 1),
            travel,
            value(r.stops_mean, 2),
            mean(r.arrived, 1),
            r.collisions,
            r.red_crossings,
            r.teleports
        );
    }
    std::fs::write(args.out.join("report.md"), &md)?;
    print!("{md}");
    if !args.no_figures {
        penetration_figure(&rows, &args.out.join("energy_vs_penetration.png"))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn write_single(
    args: &CosimArgs,
    res: &CosimResult,
    s: &Summary,
    vm: &[VehicleMetrics],
    bm: &[VehicleMetrics],
) -> anyhow::Result<()> {
    let dir = &args.out;
    let sj = dir.join("summary.json");
    std::fs::write(&sj, serde_json::to_string_pretty(s)?)
        .with_context(|| format!("writing {}", sj.display()))?;
    let rows: Vec<VehicleRow<'_>> = vm
        .iter()
        .map(|m| {
            let b = bm.iter().find(|b| b.id == m.id);
            VehicleRow {
                id: &m.id,
                vtype: &m.vtype,
                controlled: m.controlled,
                depart_s: m.depart_s,
                arrive_s: m.arrive_s,
                travel_time_s: m.travel_time_s,
                distance_m: m.distance_m,
                wh: m.wh,
                wh_per_km: m.wh_per_km,
                soc_end: m.soc_end,
                stops: m.stops,
                followed_controlled: m.followed_controlled,
                collisions: m.collisions,
                teleports: m.teleports,
                emergency_brakes: m.emergency_brakes,
                baseline_travel_time_s: b.map_or(f64::NAN, |b| b.travel_time_s),
                baseline_wh_per_km: b.map_or(f64::NAN, |b| b.wh_per_km),
                baseline_stops: b.map(|b| b.stops),
            }
        })
        .collect();
    write_csv(&dir.join("vehicles.csv"), &rows)?;
    #[derive(serde::Serialize)]
    struct Row<'a> {
        id: &'a str,
        t_s: f64,
        d_m: f64,
        v_mps: f64,
        soc: f64,
        p_bat_w: f64,
        gap_m: f64,
        lead_v_mps: f64,
        safety: bool,
        source: ecodrive::mpc::PlanSource,
        sumo_yield: bool,
    }
    write_csv(
        &dir.join("controlled_steps.csv"),
        res.controlled.values().flat_map(|c| {
            c.steps.iter().map(move |s| Row {
                id: &c.id,
                t_s: s.t_s,
                d_m: s.d_m,
                v_mps: s.v_mps,
                soc: s.soc,
                p_bat_w: s.p_bat_w,
                gap_m: s.gap_m,
                lead_v_mps: s.lead_v_mps,
                safety: s.safety,
                source: s.source,
                sumo_yield: s.sumo_yield,
            })
        }),
    )?;
    #[derive(serde::Serialize)]
    struct URow<'a> {
        id: &'a str,
        t_s: f64,
        status: &'a str,
        solve_time_s: f64,
        iterations: usize,
        candidates: usize,
        chosen: &'a str,
        source: ecodrive::mpc::PlanSource,
    }
    write_csv(
        &dir.join("updates.csv"),
        res.controlled.values().flat_map(|c| {
            c.updates.iter().map(move |u| URow {
                id: &c.id,
                t_s: u.t_s,
                status: &u.status,
                solve_time_s: u.solve_time_s,
                iterations: u.iterations,
                candidates: u.candidates,
                chosen: &u.chosen,
                source: u.source,
            })
        }),
    )?;
    write_csv(
        &dir.join("signal_predictions.csv"),
        res.controlled.values().flat_map(|c| {
            c.signal_predictions.iter().map(move |p| {
                (
                    c.id.as_str(),
                    p.t_s,
                    p.tls.as_str(),
                    p.link,
                    p.fixed_time,
                    p.predicted_s,
                    p.actual_s.unwrap_or(f64::NAN),
                )
            })
        }),
    )?;
    std::fs::write(dir.join("report.md"), report_md(s, args))?;
    if !args.no_figures {
        if let Some(reference) = res.controlled.keys().next() {
            time_space(
                res,
                reference,
                &format!("Time–space diagram along the route of {reference} (controlled cars highlighted)"),
                &dir.join("timespace.png"),
            )?;
        }
    }
    Ok(())
}

fn print_summary(s: &Summary) {
    for c in &s.controlled {
        let replay = c.replay.as_ref().map_or(String::new(), |p| {
            format!(
                " (replay R_SOC {:.1} %, saving {:.1} %)",
                p.r_soc_pct, p.saving_pct
            )
        });
        println!(
            "{:<12} R_SOC {:>6.1} %{replay}   {:>6.1} Wh/km (SUMO's driver {:>6.1})   travel {:>6.1} s (SUMO {:>6.1})   collisions {}  red {}  holds {}  safety {}  fallbacks {}  leader changes {}  lead RMSE {:.2} m",
            c.id, c.r_soc_pct, c.wh_per_km, c.baseline_wh_per_km, c.travel_time_s, c.baseline_travel_time_s,
            c.collisions, c.red_crossings, c.junction_holds, c.safety_interventions, c.fallbacks, c.leader_changes, c.prediction_rmse_m
        );
    }
    let f = &s.fleet;
    println!(
        "fleet        {:.1} Wh/km (baseline {:.1})   travel time {:.1} s (baseline {:.1})   arrived {} ({})   collisions {}  teleports {}  emergency braking {}",
        f.wh_per_km, f.baseline_wh_per_km, f.travel_time_mean_s, f.baseline_travel_time_mean_s, f.arrived, f.baseline_arrived,
        f.collisions, f.teleports, f.emergency_brakes
    );
    println!(
        "timing       wall {:.1} s, TraCI {:.3} ms/step, MPC {:.1} s, oracle {:.1} s",
        s.timing.wall_s, s.timing.traci_per_step_ms, s.timing.mpc_s, s.timing.oracle_s
    );
}

#[cfg(test)]
mod tests {
    use super::{Predictor, PredictorKind};
    use clap::ValueEnum;

    /// Every command-line predictor names the library's predictor of the
    /// same name, and every library predictor has one (the match below is
    /// exhaustive: a new kind does not compile until it is offered here).
    #[test]
    fn command_line_predictors_are_the_library_kinds() {
        let back = |k: PredictorKind| match k {
            PredictorKind::Oracle => Predictor::Oracle,
            PredictorKind::ConstantSpeed => Predictor::ConstantSpeed,
            PredictorKind::ConstantAccel => Predictor::ConstantAccel,
            PredictorKind::Model => Predictor::Model,
        };
        for &p in Predictor::value_variants() {
            let name = p.to_possible_value().unwrap().get_name().to_string();
            assert_eq!(name, p.kind().as_str());
            assert_eq!(back(p.kind()), p);
            assert_eq!(Predictor::from_str(&name, false).unwrap(), p);
        }
    }
}
