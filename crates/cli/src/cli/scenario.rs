//! `ecodrive scenario …`: list, show, check, plot and import traffic
//! scenarios.

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use ecodrive::scenario::{self, sumo, AuditLimits, Scenario};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `ecodrive scenario`.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    #[command(subcommand)]
    pub command: ScenarioCommand,
}

/// Subcommands of `ecodrive scenario`.
#[derive(Debug, Subcommand)]
pub enum ScenarioCommand {
    /// List the built-in scenarios (duration, distance, signals, stops).
    List {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Show a scenario's metadata, signals and trajectory summary.
    Show {
        /// Built-in name or scenario file (.json / .json.gz).
        scenario: String,
        /// Also print the first N lead samples.
        #[arg(long, default_value_t = 0)]
        samples: usize,
        /// Write the scenario to this file (.json, or .json.gz to compress).
        #[arg(long)]
        export: Option<PathBuf>,
    },
    /// Validate a scenario and run the realism audit (exit code 1 on failure).
    Check {
        /// Built-in name or scenario file.
        scenario: String,
        /// Count crossings on yellow as red.
        #[arg(long)]
        yellow_is_red: bool,
        /// Largest acceleration allowed, m/s².
        #[arg(long, default_value_t = AuditLimits::default().max_accel_mps2, value_parser = super::values::positive, allow_hyphen_values = true)]
        max_accel: f64,
        /// Largest deceleration allowed (positive), m/s².
        #[arg(long, default_value_t = AuditLimits::default().max_decel_mps2, value_parser = super::values::positive, allow_hyphen_values = true)]
        max_decel: f64,
        /// Jerk amplitude that makes a reversal count as chatter, m/s³.
        #[arg(long, default_value_t = AuditLimits::default().chatter_jerk_mps3, value_parser = super::values::positive, allow_hyphen_values = true)]
        chatter_jerk: f64,
        /// Most chatter reversals allowed in any 1 s window.
        #[arg(long, default_value_t = AuditLimits::default().max_reversals_per_s)]
        max_reversals: usize,
        /// Print the audit report as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Draw the time–space diagram with signal states and the speed profile.
    Plot {
        /// Built-in name or scenario file.
        scenario: String,
        /// Output PNG.
        #[arg(long)]
        out: PathBuf,
    },
    /// Import one vehicle of a SUMO run as a scenario file.
    ImportSumo {
        /// SUMO network (.net.xml[.gz]).
        #[arg(long)]
        net: PathBuf,
        /// FCD output (.xml[.gz]) with id, lane, pos, speed.
        #[arg(long)]
        fcd: PathBuf,
        /// Traffic-light log (SaveTLSSwitchStates / SaveTLSStates output).
        #[arg(long)]
        tls: PathBuf,
        /// SUMO vehicle id.
        #[arg(long = "vehicle", visible_aliases = ["vehicle-id", "id"], value_name = "ID")]
        vehicle_id: String,
        /// Output scenario file (.json or .json.gz); default: stdout.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Scenario name (default sumo-<vehicle>).
        #[arg(long)]
        name: Option<String>,
        /// Vehicle length, m.
        #[arg(long, default_value_t = 5.0, value_parser = super::values::vehicle_length, allow_hyphen_values = true)]
        length: f64,
        /// Signal timeline kept past the trip end, s.
        #[arg(long, default_value_t = 60.0, value_parser = super::values::non_negative, allow_hyphen_values = true)]
        lookahead: f64,
        /// Generator command to record in the metadata.
        #[arg(long)]
        generator: Option<String>,
        /// SUMO version to record (default: from the FCD header).
        #[arg(long)]
        sumo_version: Option<String>,
        /// Seed to record (default: from the FCD header).
        #[arg(long)]
        seed: Option<u64>,
    },
}

fn load(name: &str) -> Result<Scenario> {
    scenario::load(name).with_context(|| format!("cannot load scenario `{name}`"))
}

/// Run `ecodrive scenario …`.
pub fn run(args: ScenarioArgs) -> Result<()> {
    match run_inner(args) {
        // `ecodrive scenario list | head` closes the pipe early: not an error.
        Err(e)
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            Ok(())
        }
        r => r,
    }
}

fn run_inner(args: ScenarioArgs) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match args.command {
        ScenarioCommand::List { json } => {
            let mut rows = Vec::new();
            for name in scenario::builtin_names() {
                match scenario::load(name) {
                    Ok(sc) => rows.push(Ok(sc)),
                    Err(e) => rows.push(Err((name, e))),
                }
            }
            if json {
                let v: Vec<_> = rows
                    .iter()
                    .map(|r| match r {
                        Ok(sc) => serde_json::json!({
                            "name": sc.name, "duration_s": sc.duration_s(),
                            "distance_m": sc.distance_m(), "signals": sc.signals.len(),
                            "stops": sc.stops(), "reference_analog": sc.reference_analog,
                            "source": sc.metadata.source,
                        }),
                        Err((n, e)) => serde_json::json!({"name": n, "error": e.to_string()}),
                    })
                    .collect();
                writeln!(out, "{}", serde_json::to_string_pretty(&v)?)?;
                return Ok(());
            }
            writeln!(
                out,
                "{:<22} {:>10} {:>11} {:>8} {:>6} {:>9}  description",
                "name", "duration_s", "distance_m", "signals", "stops", "mean_m/s"
            )?;
            for r in &rows {
                match r {
                    Ok(sc) => writeln!(
                        out,
                        "{:<22} {:>10.1} {:>11.1} {:>8} {:>6} {:>9.2}  {}",
                        sc.name,
                        sc.duration_s(),
                        sc.distance_m(),
                        sc.signals.len(),
                        sc.stops(),
                        sc.distance_m() / sc.duration_s().max(1e-9),
                        sc.description
                    )?,
                    Err((n, e)) => writeln!(out, "{n:<22} unavailable: {e}")?,
                }
            }
            Ok(())
        }
        ScenarioCommand::Show {
            scenario: name,
            samples,
            export,
        } => {
            let sc = load(&name)?;
            if let Some(path) = export {
                sc.write(&path)
                    .with_context(|| format!("cannot export to {}", path.display()))?;
                eprintln!("wrote {}", path.display());
                return Ok(());
            }
            show(&mut out, &sc, samples)?;
            Ok(())
        }
        ScenarioCommand::Check {
            scenario: name,
            yellow_is_red,
            max_accel,
            max_decel,
            chatter_jerk,
            max_reversals,
            json,
        } => {
            let sc = load(&name)?;
            let limits = AuditLimits {
                yellow_is_red,
                max_accel_mps2: max_accel,
                max_decel_mps2: max_decel,
                chatter_jerk_mps3: chatter_jerk,
                max_reversals_per_s: max_reversals,
                ..AuditLimits::default()
            };
            let rep = scenario::audit(&sc, &limits);
            if json {
                writeln!(out, "{}", serde_json::to_string_pretty(&rep)?)?;
            } else {
                writeln!(
                    out,
                    "scenario {}: valid ({} samples, dt {} s)",
                    sc.name,
                    sc.lead.len(),
                    sc.dt_s()
                )?;
                writeln!(
                    out,
                    "trip {:.1} s, {:.1} m, {} signals, {} stops, mean {:.2} m/s, top {:.2} m/s",
                    rep.duration_s,
                    rep.distance_m,
                    rep.signals,
                    rep.stops,
                    rep.mean_speed_mps,
                    rep.max_speed_mps
                )?;
                writeln!(out, "realism audit:")?;
                for c in &rep.checks {
                    writeln!(
                        out,
                        "  [{}] {:<13} {}",
                        if c.passed { "pass" } else { "FAIL" },
                        c.name,
                        c.detail
                    )?;
                }
                if !rep.crossings.is_empty() {
                    writeln!(out, "signal crossings:")?;
                    for c in &rep.crossings {
                        match (c.time_s, c.state) {
                            (Some(t), Some(st)) => writeln!(
                                out,
                                "  {:<10} stop line {:>8.1} m  crossed at {:>6.1} s  {:>5.2} m/s  on {}{}",
                                c.signal,
                                c.stop_line_m,
                                t,
                                c.speed_mps.unwrap_or(0.0),
                                st.as_str(),
                                if c.stopped_before { " (after a stop)" } else { "" }
                            )?,
                            _ => writeln!(out, "  {:<10} stop line {:>8.1} m  not reached", c.signal, c.stop_line_m)?,
                        }
                    }
                }
                writeln!(out, "result: {}", if rep.passed { "PASS" } else { "FAIL" })?;
            }
            out.flush()?;
            if !rep.passed {
                // Exit code 1 = audit failed, whatever main() does with
                // errors (load and validation errors are returned as errors).
                eprintln!(
                    "error: scenario {} fails the realism audit: {}",
                    sc.name,
                    rep.failures.join("; ")
                );
                std::process::exit(1);
            }
            Ok(())
        }
        ScenarioCommand::Plot {
            scenario: name,
            out: png,
        } => {
            ecodrive::io::check_output_file(&png)?;
            let sc = load(&name)?;
            scenario::plot::plot(&sc, &png).with_context(|| format!("cannot plot {name}"))?;
            eprintln!("wrote {}", png.display());
            Ok(())
        }
        ScenarioCommand::ImportSumo {
            net,
            fcd,
            tls,
            vehicle_id: vehicle,
            out: dest,
            name,
            length,
            lookahead,
            generator,
            sumo_version,
            seed,
        } => {
            let opts = sumo::ImportOptions {
                name,
                lead_length_m: length,
                lookahead_s: lookahead,
                generator,
                sumo_version,
                seed,
            };
            if let Some(p) = &dest {
                ecodrive::io::check_output_file(p)?;
            }
            let t = std::time::Instant::now();
            let sc = sumo::import(&net, &fcd, &tls, &vehicle, &opts)
                .with_context(|| format!("cannot import vehicle `{vehicle}` from SUMO"))?;
            match dest {
                Some(p) => {
                    sc.write(&p)
                        .with_context(|| format!("cannot write {}", p.display()))?;
                    eprintln!(
                        "imported `{vehicle}` in {:.2} s: {:.1} s, {:.1} m, {} signals, {} stops -> {}",
                        t.elapsed().as_secs_f64(),
                        sc.duration_s(),
                        sc.distance_m(),
                        sc.signals.len(),
                        sc.stops(),
                        p.display()
                    );
                }
                None => write!(out, "{}", sc.to_json_string())?,
            }
            Ok(())
        }
    }
}

fn show(out: &mut impl Write, sc: &Scenario, samples: usize) -> Result<()> {
    writeln!(out, "name:          {}", sc.name)?;
    writeln!(out, "description:   {}", sc.description)?;
    if let Some(r) = &sc.reference_analog {
        writeln!(
            out,
            "reference:     analog of reference vehicle {r} (docs/SPEC.md §10)"
        )?;
    }
    let m = &sc.metadata;
    writeln!(out, "source:        {}", m.source)?;
    if let Some(v) = &m.vehicle_id {
        writeln!(out, "vehicle id:    {v}")?;
    }
    if let Some(v) = &m.sumo_version {
        writeln!(out, "SUMO version:  {v}")?;
    }
    if let Some(v) = m.seed {
        writeln!(out, "seed:          {v}")?;
    }
    if let Some(v) = m.time_offset_s {
        writeln!(out, "t = 0 at:      {v} s of the source")?;
    }
    if let Some(v) = &m.generator {
        writeln!(out, "generator:     {v}")?;
    }
    if let Some(v) = &m.notes {
        writeln!(out, "notes:         {v}")?;
    }
    let (vmax, amin, amax) = sc
        .lead
        .iter()
        .fold((0.0_f64, 0.0_f64, 0.0_f64), |(v, lo, hi), s| {
            (v.max(s.v), lo.min(s.a), hi.max(s.a))
        });
    writeln!(
        out,
        "lead:          {} samples at {} s, {:.1} s, {:.1} m ({:.1} → {:.1} m), length {} m",
        sc.lead.len(),
        sc.dt_s(),
        sc.duration_s(),
        sc.distance_m(),
        sc.lead.first().map_or(0.0, |s| s.d),
        sc.lead.last().map_or(0.0, |s| s.d),
        sc.lead_length_m
    )?;
    writeln!(
        out,
        "               top speed {vmax:.2} m/s, a in [{amin:.2}, {amax:.2}] m/s², {} stops",
        sc.stops()
    )?;
    let sl: Vec<String> = sc
        .speed_limit
        .pieces
        .iter()
        .map(|p| format!("{:.0} m: {:.2}", p.from_m, p.value))
        .collect();
    writeln!(
        out,
        "speed limit:   {} pieces (m/s) {}",
        sl.len(),
        abbreviate(&sl, 6)
    )?;
    let (gmin, gmax) = sc
        .grade
        .pieces
        .iter()
        .fold((0.0_f64, 0.0_f64), |(lo, hi), p| {
            (lo.min(p.value), hi.max(p.value))
        });
    writeln!(
        out,
        "grade:         {} pieces, {:.2} % to {:.2} %",
        sc.grade.pieces.len(),
        100.0 * gmin.tan(),
        100.0 * gmax.tan()
    )?;
    writeln!(out, "signals:       {}", sc.signals.len())?;
    for s in &sc.signals {
        let (g, y, r) = s.intervals.iter().fold((0.0, 0.0, 0.0), |(g, y, r), iv| {
            let l = iv.end_s - iv.start_s;
            match iv.state {
                scenario::SignalState::Green => (g + l, y, r),
                scenario::SignalState::Yellow => (g, y + l, r),
                scenario::SignalState::Red => (g, y, r + l),
            }
        });
        let tot: f64 = g + y + r;
        writeln!(
            out,
            "  {:<10} stop line {:>8.1} m  {} intervals over [{:.1}, {:.1}] s, green {:.0} % yellow {:.0} % red {:.0} %",
            s.id,
            s.stop_line_m,
            s.intervals.len(),
            s.coverage().map_or(0.0, |c| c.0),
            s.coverage().map_or(0.0, |c| c.1),
            100.0 * g / tot,
            100.0 * y / tot,
            100.0 * r / tot
        )?;
    }
    if samples > 0 {
        writeln!(
            out,
            "{:>8} {:>10} {:>8} {:>8}",
            "t_s", "d_m", "v_mps", "a_mps2"
        )?;
        for s in sc.lead.iter().take(samples) {
            writeln!(out, "{:>8.2} {:>10.3} {:>8.3} {:>8.3}", s.t, s.d, s.v, s.a)?;
        }
    }
    Ok(())
}

fn abbreviate(items: &[String], n: usize) -> String {
    if items.len() <= n {
        items.join(", ")
    } else {
        format!(
            "{}, … , {}",
            items[..n - 1].join(", "),
            items[items.len() - 1]
        )
    }
}
