//! `ecodrive motors`: both motors' envelopes, peak power, surrogate fit
//! errors, the split ranking, the reference's two claims checked on the
//! maps, and one efficiency-map figure per motor.

use ecodrive::config::VehicleConfig;
use ecodrive::maps::MotorMap;
use ecodrive::models::Plant;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `ecodrive motors`.
#[derive(Debug, clap::Args)]
pub struct MotorsArgs {
    /// Preset.
    #[command(flatten)]
    pub preset: super::PresetArg,
    /// Directory for the figures (created if missing).
    #[arg(long, default_value = "out/motors")]
    pub out: PathBuf,
    /// Write the controller's surrogates as the `motors` block of an
    /// `ecodrive-ocp/1` instance to this JSON file.
    #[arg(long, value_name = "FILE")]
    pub export_ocp_motors: Option<PathBuf>,
    /// Print the summary as JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write into a non-empty output directory that ecodrive did not make
    /// (its files are left alone; ours are written beside them).
    #[arg(long)]
    pub force: bool,
}

/// Mean efficiency of a motor over `n` torques spread over (0.1…0.9)·`t_top`
/// at speed `w` (motoring if `t_top > 0`, regenerating if < 0).
fn mean_efficiency(m: &MotorMap, w: f64, t_top: f64, n: usize) -> f64 {
    (0..n)
        .map(|k| {
            let t = t_top * (0.1 + 0.8 * k as f64 / (n - 1) as f64);
            m.efficiency_at(w, t).unwrap_or(0.0)
        })
        .sum::<f64>()
        / n as f64
}

/// Run `ecodrive motors`.
pub fn run(cfg: &VehicleConfig, args: MotorsArgs) -> anyhow::Result<ExitCode> {
    if let Some(p) = &args.export_ocp_motors {
        ecodrive::io::check_output_file(p)?;
    }
    let out = ecodrive::io::OutputDir::prepare(&args.out, args.force)?;
    let plant = Plant::from_config(cfg)?;
    let d = &plant.drivetrain;
    let v_max = cfg.controller.v_max_mps;
    let w_reach = d.ratio_per_m * v_max;
    let sur = d.fit_surrogates(&cfg.surrogate, v_max);
    let ranking = d.split_ranking(&sur.front, &sur.rear, w_reach, 40, 40);

    if let Some(p) = &args.export_ocp_motors {
        let env = |m: &MotorMap| serde_json::json!({"omega": m.envelope.omega, "t_max": m.envelope.t_max, "t_min": m.envelope.t_min});
        let doc = serde_json::json!({
            "front": {"poly": sur.front, "envelope": env(&d.front)},
            "rear": {"poly": sur.rear, "envelope": env(&d.rear)},
        });
        super::run::write_file(p, serde_json::to_string_pretty(&doc)?)?;
    }

    // The reference's two claims, evaluated on these maps.
    let low_speeds: Vec<f64> = vec![0.0, 50.0, 100.0, 150.0];
    let torque_rows: Vec<(f64, f64, f64)> = low_speeds
        .iter()
        .map(|&w| (w, d.front.envelope.max_at(w), d.rear.envelope.max_at(w)))
        .collect();
    let im_more_torque = torque_rows.iter().all(|r| r.1 > r.2);
    let eff_rows: Vec<(f64, f64, f64, f64, f64)> = (0..9)
        .map(|k| {
            let w = 100.0 + 50.0 * k as f64;
            let tm = d.front.envelope.max_at(w).min(d.rear.envelope.max_at(w));
            let tr = d.front.envelope.min_at(w).max(d.rear.envelope.min_at(w));
            (
                w,
                mean_efficiency(&d.front, w, tm, 17),
                mean_efficiency(&d.rear, w, tm, 17),
                mean_efficiency(&d.front, w, tr, 17),
                mean_efficiency(&d.rear, w, tr, 17),
            )
        })
        .collect();
    let pm_more_efficient = eff_rows.iter().all(|r| r.2 > r.1 && r.4 > r.3);

    if args.json {
        let motor = |m: &MotorMap, fit: &ecodrive::maps::FitReport| {
            serde_json::json!({
                "name": m.name, "kind": m.kind, "description": m.description,
                "torque_scale": m.torque_scale, "speed_scale": m.speed_scale,
                "t_max_nm": m.envelope.max_at(0.0), "t_regen_max_nm": -m.envelope.min_at(0.0),
                "peak_power_w": m.peak_power_w(), "peak_regen_power_w": m.peak_regen_power_w(),
                "speed_max_radps": m.speed_max(),
                "fit": fit, "fit_rms_pct": 100.0 * fit.rms_w / m.peak_power_w(),
                "fit_max_pct": 100.0 * fit.max_w / m.peak_power_w(),
            })
        };
        let doc = serde_json::json!({
            "degree": cfg.surrogate.degree,
            "front": motor(&d.front, &sur.front_fit),
            "rear": motor(&d.rear, &sur.rear_fit),
            "split_ranking": ranking,
            "claims": {"im_more_torque_at_low_speed": im_more_torque,
                       "pmsm_more_efficient_100_to_500": pm_more_efficient},
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        println!(
            "Motors of preset `{}` (surrogate: degree {}, fitted for ω ≤ {:.0} rad/s)",
            cfg.name, cfg.surrogate.degree, sur.front_fit.omega_fit_max
        );
        println!();
        println!(
            "{:<6} {:<10} {:>6} {:>9} {:>9} {:>10} {:>10} {:>9} {:>15} {:>15}",
            "axle",
            "map",
            "scale",
            "T_max",
            "T_regen",
            "P_peak",
            "P_regen",
            "ω_grid",
            "fit RMS",
            "fit max"
        );
        for (axle, m, fit) in [
            ("front", &d.front, &sur.front_fit),
            ("rear", &d.rear, &sur.rear_fit),
        ] {
            let pk = m.peak_power_w();
            println!(
                "{:<6} {:<10} {:>6.2} {:>7.1}Nm {:>7.1}Nm {:>8.1}kW {:>8.1}kW {:>5.0}r/s {:>6.0} W {:>5.2}% {:>6.0} W {:>5.2}%",
                axle, m.name, m.torque_scale, m.envelope.max_at(0.0), -m.envelope.min_at(0.0), pk / 1e3,
                m.peak_regen_power_w() / 1e3, m.speed_max(), fit.rms_w, 100.0 * fit.rms_w / pk, fit.max_w, 100.0 * fit.max_w / pk
            );
        }
        println!("  (fit errors: electric power, surrogate − map, over {} samples inside the envelope; % of the motor's peak power)", sur.front_fit.samples);
        println!();
        println!("Split ranking on the plant maps ({} points of speed × total torque, ω ≤ n·v_max = {:.0} rad/s):", ranking.points, w_reach);
        println!("  map loss of the surrogate's best split − map's best: mean {:.1} W ({:.3} %), max {:.0} W", ranking.mean_excess_w, ranking.mean_excess_pct, ranking.max_excess_w);
        println!("  gain of the map's best split over 1:1: mean {:.1} W; share the surrogate's split captures: {:.1} %", ranking.mean_rule_gain_w, 100.0 * ranking.captured_gain);
        println!();
        println!(
            "Claim 1: the induction motor (front) gives more torque at low speed — {}",
            if im_more_torque {
                "holds"
            } else {
                "does NOT hold"
            }
        );
        for (w, f, r) in &torque_rows {
            println!("  ω = {w:>5.0} rad/s: T_max front {f:>6.1} N·m, rear {r:>6.1} N·m");
        }
        println!(
            "Claim 2: the PMSM (rear) is more efficient between 100 and 500 rad/s — {}",
            if pm_more_efficient {
                "holds"
            } else {
                "does NOT hold everywhere"
            }
        );
        println!("  (mean efficiency over 10…90 % of the common envelope at each speed)");
        println!(
            "  {:>7}  {:>10} {:>10}  {:>10} {:>10}",
            "ω rad/s", "IM motor", "PM motor", "IM regen", "PM regen"
        );
        for (w, fm, rm, fr, rr) in &eff_rows {
            println!("  {w:>7.0}  {fm:>10.3} {rm:>10.3}  {fr:>10.3} {rr:>10.3}");
        }
    }

    for (axle, m) in [("front", &d.front), ("rear", &d.rear)] {
        let path = args.out.join(format!("efficiency_{axle}_{}.png", m.name));
        let title = format!(
            "{axle} motor: {} × {} torque — efficiency",
            m.name, m.torque_scale
        );
        ecodrive::report::motor_maps::draw_efficiency_map(m, &title, w_reach, &[], &path)?;
        if !args.json {
            println!("wrote {}", path.display());
        }
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
