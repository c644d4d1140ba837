//! The powertrain foundation, end to end (library and CLI).

use ecodrive::baseline::{baseline_report, evaluate_trace, SplitRule};
use ecodrive::config::VehicleConfig;
use ecodrive::cycles::SpeedTrace;
use ecodrive::models::Plant;
use std::process::Command;

fn plant() -> (VehicleConfig, Plant) {
    let cfg = VehicleConfig::builtin().unwrap();
    let p = Plant::from_config(&cfg).unwrap();
    (cfg, p)
}

#[test]
fn surrogate_rms_within_one_percent_of_rated_power() {
    let (cfg, p) = plant();
    let s = p
        .drivetrain
        .fit_surrogates(&cfg.surrogate, cfg.controller.v_max_mps);
    for (m, fit) in [
        (&p.drivetrain.front, s.front_fit),
        (&p.drivetrain.rear, s.rear_fit),
    ] {
        let rated = m.peak_power_w();
        assert!(
            fit.rms_w <= 0.01 * rated,
            "{}: RMS {} W vs rated {} W",
            m.name,
            fit.rms_w,
            rated
        );
        assert!(fit.max_w > fit.rms_w && fit.max_w.is_finite());
        // Independent check on a denser sampling than the fit's.
        let dense = s
            .front
            .evaluate_against(&p.drivetrain.front, fit.omega_fit_max, 97, 89);
        assert!(dense.rms_w <= 0.01 * p.drivetrain.front.peak_power_w());
    }
}

#[test]
fn optimal_split_never_uses_more_energy_than_rule_on_cycles() {
    let (cfg, p) = plant();
    for name in ["udds", "hwfet", "us06"] {
        let t = SpeedTrace::load(name).unwrap().resample(0.1).unwrap();
        let (rule, rs) = evaluate_trace(
            &p,
            &t.speed_mps,
            0.1,
            None,
            cfg.simulation.soc0,
            SplitRule::Rule,
        );
        let (opt, os) = evaluate_trace(
            &p,
            &t.speed_mps,
            0.1,
            None,
            cfg.simulation.soc0,
            SplitRule::OptimalSplit,
        );
        assert!(opt.kwh <= rule.kwh, "{name}: {} > {}", opt.kwh, rule.kwh);
        for (a, b) in rs.iter().zip(&os) {
            assert!(b.p_bat_w <= a.p_bat_w + 1e-9, "{name} at t={}", a.t_s);
        }
        assert!(opt.final_soc >= rule.final_soc);
    }
}

#[test]
fn udds_energy_is_plausible_and_consistent() {
    let (_, p) = plant();
    let t = SpeedTrace::load("udds").unwrap().resample(0.1).unwrap();
    let r = baseline_report(&p, "udds", &t.speed_mps, 0.1, 0.8);
    // A 1.78 t BEV on UDDS draws 100-160 Wh/km at the battery terminals.
    assert!(
        (100.0..160.0).contains(&r.rule.wh_per_km),
        "{}",
        r.rule.wh_per_km
    );
    // Net energy = drawn − regenerated.
    assert!((r.rule.kwh - (r.rule.kwh_drawn - r.rule.kwh_regen)).abs() < 1e-9);
    // Regeneration cannot return more than the wheels' braking energy.
    assert!(r.rule.regen_share > 0.3 && r.rule.regen_share < 1.0);
    // SOC drop × capacity × OCV ≈ net energy + I²R losses (a few % more).
    let e_soc_kwh = (0.8 - r.rule.final_soc) * 150.0 * 380.0 / 1000.0;
    assert!(
        e_soc_kwh > r.rule.kwh && e_soc_kwh < 1.1 * r.rule.kwh,
        "{e_soc_kwh} vs {}",
        r.rule.kwh
    );
    assert!(r.optimal_split_saving_pct > 0.0 && r.optimal_split_saving_pct < 5.0);
}

fn ecodrive() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ecodrive"))
}

#[test]
fn cli_baseline_json_has_the_documented_keys() {
    let out = ecodrive()
        .args(["baseline", "--cycle", "hwfet", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["cycle"], "hwfet");
    assert!(v["distance_km"].as_f64().unwrap() > 16.0);
    for split in ["rule", "optimal_split"] {
        for key in ["kwh", "wh_per_km", "final_soc", "regen_share"] {
            assert!(v[split][key].is_number(), "{split}.{key}");
        }
    }
}

#[test]
fn cli_motors_writes_both_figures_and_checks_the_claims() {
    let dir = tempfile::tempdir().unwrap();
    let out = ecodrive()
        .args(["motors", "--json", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["claims"]["im_more_torque_at_low_speed"], true);
    assert_eq!(v["claims"]["pmsm_more_efficient_100_to_500"], true);
    assert!(v["front"]["fit_rms_pct"].as_f64().unwrap() < 1.0);
    for f in [
        "efficiency_front_MC_AC75.png",
        "efficiency_rear_MC_PM49.png",
    ] {
        let meta = std::fs::metadata(dir.path().join(f)).unwrap();
        assert!(meta.len() > 10_000, "{f} is {} bytes", meta.len());
    }
}

#[test]
fn cli_reports_bad_vehicle_file_and_bad_cycle_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("car.toml");
    std::fs::write(&bad, "[battery]\ncapacity_ah = -5.0\n").unwrap();
    let out = ecodrive()
        .arg("--vehicle")
        .arg(&bad)
        .args(["baseline"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("car.toml") && err.contains("battery.capacity_ah"),
        "{err}"
    );

    let trace = dir.path().join("trace.csv");
    std::fs::write(&trace, "time_s,speed_mps\n0,0\n1,3\n2,-1\n").unwrap();
    let out = ecodrive()
        .args(["baseline", "--cycle"])
        .arg(&trace)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("trace.csv") && err.contains("speed_mps") && err.contains("line 4"),
        "{err}"
    );

    let map = dir.path().join("map.json");
    std::fs::write(&map, "{\"format\": \"motor-map/1\"").unwrap();
    let car = dir.path().join("car2.toml");
    std::fs::write(
        &car,
        format!("[motors.rear]\nmap = \"{}\"\n", map.display()),
    )
    .unwrap();
    let out = ecodrive()
        .arg("--vehicle")
        .arg(&car)
        .args(["motors"])
        .current_dir(dir.path()) // the default output folder out/motors lands there
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("map.json"), "{err}");
}

#[test]
fn config_print_defaults_parses_back_to_the_builtin_preset() {
    let out = ecodrive()
        .args(["config", "--print-defaults"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let cfg = VehicleConfig::from_toml_str(&text, std::path::Path::new("printed")).unwrap();
    assert_eq!(cfg, VehicleConfig::builtin().unwrap());
}
