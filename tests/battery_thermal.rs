//! Issue #16: battery temperature — cell tables, pack from cells, lumped
//! thermal state, temperature-dependent limits in the controller, ambient
//! temperature as a run and sweep parameter.

use ecodrive::baseline::{evaluate_trace, SplitRule};
use ecodrive::config::VehicleConfig;
use ecodrive::models::Plant;
use ecodrive::mpc::noise::NoiseConfig;
use ecodrive::scenario::Scenario;
use ecodrive::sim::metrics::summarize;
use ecodrive::sim::{run, SimOptions};
use ecodrive::study::sweep::Grid;
use ecodrive::Car;
use std::path::Path;

fn setup(cfg: &VehicleConfig) -> Car {
    Car::new(cfg.clone()).unwrap()
}

fn preset(text: &str) -> VehicleConfig {
    VehicleConfig::from_toml_str(text, Path::new("test.toml")).unwrap()
}

fn at_ambient(t: f64) -> VehicleConfig {
    preset(&format!("[environment]\nambient_temperature_c = {t}\n"))
}

/// A stop-and-go lead: cruise, brake hard to a stop, wait, pull away,
/// twice (regeneration matters).
fn stop_and_go() -> Scenario {
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for k in 0..=120 {
        let tk = k as f64;
        t.push(tk);
        let c = k % 60;
        v.push(match c {
            0..=20 => 14.0,
            21..=27 => 14.0 - 2.0 * (c as f64 - 20.0),
            28..=38 => 0.0,
            _ => (1.5 * (c as f64 - 38.0)).min(14.0),
        });
    }
    Scenario::from_speed_trace("stop-and-go", &t, &v).unwrap()
}

fn udds_mps(dt: f64) -> Vec<f64> {
    ecodrive::cycles::SpeedTrace::load("udds")
        .unwrap()
        .resample(dt)
        .unwrap()
        .speed_mps
}

#[test]
fn energy_balance_closes_with_the_heat_term_over_a_whole_run() {
    // Cold, so that the charge limit and a high resistance are exercised.
    let cfg = at_ambient(-10.0);
    let car = setup(&cfg);
    let plant = car.plant();
    let res = run(&car, &stop_and_go(), &SimOptions::default());
    let dt = cfg.simulation.plant_dt_s;
    let cap = plant.battery.capacity_as();
    let (mut chem, mut term, mut heat, mut chem_soc) = (0.0, 0.0, 0.0, 0.0);
    let mut exchanged = 0.0;
    for w in res.steps.windows(2) {
        let s = &w[0];
        chem += s.u_oc_v * s.i_bat_a * dt;
        term += s.p_bat_w * dt;
        heat += s.heat_w * dt;
        // chemical energy from the SOC change (same U_oc)
        chem_soc += s.u_oc_v * (s.ego_soc - w[1].ego_soc) * cap;
        exchanged += plant.battery.params.thermal.conductance_w_per_k
            * (s.ego_temp_c - plant.ambient_c())
            * dt;
    }
    assert!(heat > 1.0, "heat {heat} J");
    assert!(
        (chem - (term + heat)).abs() < 1e-9 * chem.abs().max(1.0),
        "chemical {chem} J vs terminal {term} + heat {heat}"
    );
    assert!((chem - chem_soc).abs() < 1e-6 * chem.abs().max(1.0));
    // The thermal balance: C·ΔT = heat − heat exchanged with the ambient.
    let c = plant.battery.heat_capacity_j_per_k();
    let first = &res.steps[0];
    let last = &res.steps[res.steps.len() - 1];
    let dtemp = last.ego_temp_c - first.ego_temp_c;
    assert!(
        (c * dtemp - (heat - exchanged)).abs() < 1e-6 * heat,
        "C·ΔT {} vs {}",
        c * dtemp,
        heat - exchanged
    );
}

#[test]
fn pack_resistance_at_25c_matches_the_source_table() {
    let cfg = VehicleConfig::builtin().unwrap();
    let plant = Plant::from_config(&cfg).unwrap();
    // Read the shipped table independently of the loader.
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/cells/LG_M50_ORegan2022.toml"
    ))
    .unwrap();
    let v: toml::Value = toml::from_str(&text).unwrap();
    let temps: Vec<f64> = v["temperature_c"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_float().unwrap())
        .collect();
    let socs: Vec<f64> = v["soc"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_float().unwrap())
        .collect();
    let i25 = temps.iter().position(|&t| t == 25.0).unwrap();
    let row = v["resistance_ohm"].as_array().unwrap()[i25]
        .as_array()
        .unwrap();
    let ocv = v["ocv_v"].as_array().unwrap()[i25].as_array().unwrap();
    let (ns, np) = (
        f64::from(cfg.battery.cells.series),
        f64::from(cfg.battery.cells.parallel),
    );
    for (j, &soc) in socs.iter().enumerate() {
        let r_cell = row[j].as_float().unwrap();
        let r_pack = plant.battery.resistance_ohm(soc, 25.0);
        assert!(
            (r_pack - ns / np * r_cell).abs() < 1e-12,
            "SOC {soc}: pack {r_pack} vs {ns}/{np} × {r_cell}"
        );
        let u = ocv[j].as_float().unwrap();
        assert!((plant.battery.ocv_v(soc, 25.0) - ns * u).abs() < 1e-9);
    }
    // The pack of the issue: about 384 V nominal (SOC 0.8) and 150 A·h.
    let u = plant.battery.ocv_v(0.8, 25.0);
    assert!((u - 384.0).abs() < 5.0, "{u} V");
    let ah = plant.battery.capacity_as() / 3600.0;
    assert!((ah - 150.0).abs() < 3.0, "{ah} A·h");
}

#[test]
fn baseline_udds_energy_rises_monotonically_from_25c_down_to_minus_10c() {
    let dt = 0.1;
    let v = udds_mps(dt);
    let mut last = f64::NEG_INFINITY;
    let mut regen_last = f64::INFINITY;
    for t in [25.0, 20.0, 15.0, 10.0, 5.0, 0.0, -5.0, -10.0] {
        let plant = Plant::from_config(&at_ambient(t)).unwrap();
        let (e, _) = evaluate_trace(&plant, &v, dt, None, 0.8, SplitRule::Rule);
        // The energy taken from the cells' store (terminal energy + Joule
        // heat): what the SOC measures.
        assert!(
            e.chemical_wh_per_km > last,
            "UDDS at {t} °C: {} Wh/km, not above {last} at the warmer ambient",
            e.chemical_wh_per_km
        );
        assert!(e.chemical_wh_per_km > e.wh_per_km);
        assert!(e.kwh_regen <= regen_last + 1e-12);
        last = e.chemical_wh_per_km;
        regen_last = e.kwh_regen;
    }
}

#[test]
fn temperature_stays_physical_over_a_long_hot_trip() {
    // Five US06 cycles back to back (about 50 min, 64 km) at 45 °C.
    let dt = 0.1;
    let one = udds_mps(dt);
    let us06 = ecodrive::cycles::SpeedTrace::load("us06")
        .unwrap()
        .resample(dt)
        .unwrap()
        .speed_mps;
    let mut v = Vec::new();
    for _ in 0..5 {
        v.extend_from_slice(&us06);
    }
    v.extend_from_slice(&one);
    for (text, cooled) in [
        ("[environment]\nambient_temperature_c = 45.0\n", false),
        (
            "[environment]\nambient_temperature_c = 45.0\n[battery.thermal]\ncooler_power_w = 3000.0\ncooler_on_above_c = 30.0\n",
            true,
        ),
    ] {
        let cfg = preset(text);
        let plant = Plant::from_config(&cfg).unwrap();
        let (e, steps) = evaluate_trace(&plant, &v, dt, None, 0.9, SplitRule::Rule);
        let c = plant.battery.heat_capacity_j_per_k();
        let heat_j = e.kwh_heat * 3.6e6;
        let bound = 45.0 + heat_j / c;
        for s in &steps {
            assert!(s.temp_c.is_finite());
            assert!(
                s.temp_c <= bound + 1e-9,
                "{} °C above the adiabatic bound {bound}",
                s.temp_c
            );
            if !cooled {
                // Heat only flows in: never below the ambient.
                assert!(s.temp_c >= 45.0 - 1e-9, "{} °C", s.temp_c);
            } else {
                // The cooler holds the pack near its threshold, never below
                // what the cooler alone could reach.
                assert!(s.temp_c > 30.0 - 3000.0 * dt / c - 1e-9, "{}", s.temp_c);
            }
        }
        if cooled {
            assert!(e.temp_end_c < 45.0, "cooled pack at {} °C", e.temp_end_c);
        } else {
            assert!(e.temp_max_c > 45.0 && e.temp_max_c < 80.0, "{}", e.temp_max_c);
        }
    }
}

#[test]
fn a_preset_without_the_new_fields_reproduces_the_stated_defaults_exactly() {
    let plain = VehicleConfig::builtin().unwrap();
    let stated = preset(
        "[environment]\nambient_temperature_c = 25.0\n\
         [environment.cabin]\nenabled = false\n\
         [battery]\nmodel = \"cells\"\ninitial_temperature_c = 25.0\n\
         [battery.cells]\ncell = \"LG_M50_ORegan2022\"\nseries = 96\nparallel = 30\n\
         [battery.thermal]\nconductance_w_per_k = 30.0\nheater_power_w = 0.0\ncooler_power_w = 0.0\n",
    );
    let sc = stop_and_go();
    let (c1, c2) = (setup(&plain), setup(&stated));
    let r1 = run(&c1, &sc, &SimOptions::default());
    let r2 = run(&c2, &sc, &SimOptions::default());
    assert_eq!(r1.steps.len(), r2.steps.len());
    for (a, b) in r1.steps.iter().zip(&r2.steps) {
        assert_eq!(a, b);
    }
    let m1 = summarize(&plain, c1.plant(), &sc, &r1);
    let m2 = summarize(&stated, c2.plant(), &sc, &r2);
    assert_eq!(m1.r_soc_pct, m2.r_soc_pct);
    assert_eq!(m1.ego_wh_per_km, m2.ego_wh_per_km);
    assert_eq!(m1.pack_temp_start_c, 25.0);
    // At 25 °C the pack warms only by its own Joule heat.
    assert!(m1.pack_temp_rise_k > 0.0 && m1.pack_temp_rise_k < 1.0);
}

#[test]
fn cold_lowers_the_controllers_charge_bound_and_the_regenerated_share() {
    let sc = stop_and_go();
    let mut regen = Vec::new();
    for t in [25.0, -10.0] {
        // The car built at 25 °C moved to the ambient, as sweeps do.
        let car = setup(&VehicleConfig::builtin().unwrap())
            .at_ambient_temperature(t)
            .unwrap();
        assert_eq!(car.plant().ambient_c(), t);
        let plant = car.plant();
        let res = run(&car, &sc, &SimOptions::default());
        let s = summarize(car.config(), plant, &sc, &res);
        assert_eq!(s.collisions, 0);
        // No step charges faster than the limit at its SOC and temperature.
        for st in &res.steps {
            let lo = plant.battery.charge_limit_w(st.ego_soc, st.ego_temp_c);
            assert!(st.p_bat_w >= lo - 1e-6, "{} W below {lo} W", st.p_bat_w);
        }
        regen.push(s.ego_regen_pct);
    }
    assert!(regen[1] < regen[0], "regen share {regen:?}");
}

#[test]
fn new_fields_are_validated_with_the_field_named() {
    for (text, field) in [
        (
            "[environment]\nambient_temperature_c = 80.0\n",
            "environment.ambient_temperature_c",
        ),
        (
            "[environment]\nambient_temperature_c = -30.0\n",
            "environment.ambient_temperature_c",
        ),
        (
            "[battery]\ninitial_temperature_c = nan\n",
            "battery.initial_temperature_c",
        ),
        ("[battery.cells]\nseries = 0\n", "battery.cells.series"),
        (
            "[battery.cells]\ncell = \"nope.toml\"\n",
            "battery.cells.cell",
        ),
        (
            "[battery]\nresistance_ohm = 0.3\n",
            "battery.resistance_ohm",
        ),
        (
            "[battery.thermal]\nconductance_w_per_k = -1.0\n",
            "battery.thermal.conductance_w_per_k",
        ),
        (
            "[environment.cabin]\nheating_cop = 0.0\n",
            "environment.cabin.heating_cop",
        ),
    ] {
        let e = VehicleConfig::from_toml_str(text, Path::new("p.toml"))
            .unwrap_err()
            .to_string();
        assert!(e.contains(field) && e.contains("p.toml"), "{text}: {e}");
    }
    // The fixed pack of SPEC §9 is still available, without temperature.
    let cfg = preset("[battery]\nmodel = \"rint\"\nresistance_ohm = 0.3\n");
    let p = Plant::from_config(&cfg).unwrap();
    assert_eq!(p.battery.resistance_ohm(0.5, -10.0), 0.3);
}

#[test]
fn ambient_temperature_is_a_grid_dimension() {
    let g = Grid {
        scenarios: vec!["a".into(), "b".into()],
        noise: vec![
            NoiseConfig::IDEAL,
            NoiseConfig {
                sigma_mps2: 1.0,
                mu_mps2: 0.0,
                phase_s: 0.0,
            },
        ],
        seeds: 3,
        master_seed: 7,
        ambient_temperature_c: vec![-10.0, 25.0],
    };
    g.validate().unwrap();
    let runs = g.runs();
    assert_eq!(runs.len(), g.len());
    assert_eq!(runs.len(), 2 * 2 * (1 + 3));
    // Same noise draws at every temperature (paired comparison).
    let seeds = |t: f64| -> Vec<u64> {
        runs.iter()
            .filter(|r| r.ambient_temperature_c == Some(t))
            .map(|r| r.seed)
            .collect()
    };
    assert_eq!(seeds(-10.0), seeds(25.0));
    let mut bad = g.clone();
    bad.ambient_temperature_c = vec![25.0, 25.0];
    assert!(bad.validate().unwrap_err().to_string().contains("ambient"));
    // Outside the cell table's range for this preset.
    let mut cold = g.clone();
    cold.ambient_temperature_c = vec![-35.0];
    let e = cold
        .validate_for(&VehicleConfig::builtin().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("ambient_temperature_c[0]"), "{e}");
    // A grid without the dimension keeps its old runs.
    let mut plain = g;
    plain.ambient_temperature_c.clear();
    assert_eq!(plain.len(), 2 * (1 + 3));
    assert!(plain
        .runs()
        .iter()
        .all(|r| r.ambient_temperature_c.is_none()));
}
