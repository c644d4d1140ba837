//! Impossible cars are refused, naming the field and the plausible range;
//! partial motor tables take their defaults field by field (issue #15).

mod common;
use common::{ecodrive_in, fails_with, repo, tmp};
use ecodrive::config::VehicleConfig;
use std::path::Path;

fn preset_err(text: &str) -> String {
    VehicleConfig::from_toml_str(text, Path::new("p.toml"))
        .unwrap_err()
        .to_string()
}

#[test]
fn absurd_physical_parameters_name_field_and_range() {
    for (text, field, range) in [
        (
            "[vehicle]\nmass_kg = 1e308\n",
            "vehicle.mass_kg",
            "[100, 60000]",
        ),
        (
            "[vehicle]\nmass_kg = 10.0\n",
            "vehicle.mass_kg",
            "[100, 60000]",
        ),
        (
            "[vehicle]\nfrontal_area_m2 = 400.0\n",
            "vehicle.frontal_area_m2",
            "15]",
        ),
        (
            "[vehicle]\ndrag_coefficient = 30.0\n",
            "vehicle.drag_coefficient",
            "(0, 2]",
        ),
        (
            "[vehicle]\nrolling_resistance = 0.5\n",
            "vehicle.rolling_resistance",
            "0.1]",
        ),
        (
            "[motors.front]\ntorque_scale = 1e9\n",
            "motors.front.torque_scale",
            "20]",
        ),
        (
            "[motors.rear]\nspeed_scale = 0.0\n",
            "motors.rear.speed_scale",
            "[0.05",
        ),
        (
            "[battery]\ncapacity_ah = 1e9\n",
            "battery.capacity_ah",
            "10000]",
        ),
        (
            "[battery]\nresistance_ohm = 1e6\n",
            "battery.resistance_ohm",
            "10]",
        ),
        (
            "[battery]\naux_power_w = 1e9\n",
            "battery.aux_power_w",
            "100000]",
        ),
        (
            "[controller]\nv_max_mps = 1000.0\n",
            "controller.v_max_mps",
            "100]",
        ),
        (
            "[controller]\nupdate_interval_s = 100.0\n",
            "controller.update_interval_s",
            "controller.horizon_s",
        ),
        (
            "[controller.weights]\nw2 = 1e300\n",
            "controller.weights.w2",
            "1e12",
        ),
        (
            "[simulation]\nplant_dt_s = 5.0\n",
            "simulation.plant_dt_s",
            "1 s",
        ),
        (
            "[battery]\nocv_soc = [0.0, 1.0]\nocv_v = [300.0, 1e7]\n",
            "battery.ocv_v[1]",
            "2000 V",
        ),
    ] {
        let e = preset_err(text);
        assert!(
            e.contains("p.toml") && e.contains(field) && e.contains(range),
            "{text}: {e}"
        );
        assert!(e.len() < 400, "message too long: {e}");
    }
}

#[test]
fn partial_motor_tables_take_defaults_field_by_field() {
    let c =
        VehicleConfig::from_toml_str("[motors.rear]\nmap = \"MC_PM49\"\n", Path::new("p")).unwrap();
    assert_eq!(c.motors.rear.torque_scale, 0.6);
    assert_eq!(c.motors.front.torque_scale, 0.75);
    let c = VehicleConfig::from_toml_str("[motors.rear]\ntorque_scale = 0.8\n", Path::new("p"))
        .unwrap();
    assert_eq!(c.motors.rear.map, "MC_PM49");
    assert_eq!(c.motors.rear.torque_scale, 0.8);
    assert_eq!(c.motors.rear.speed_scale, 1.0);
    let c = VehicleConfig::from_toml_str("[motors.front]\nspeed_scale = 1.2\n", Path::new("p"))
        .unwrap();
    assert_eq!(c.motors.front.map, "MC_AC75");
    assert_eq!(c.motors.front.torque_scale, 0.75);
    assert_eq!(c.motors.rear, VehicleConfig::default().motors.rear);
    // The README's example.
    let c = VehicleConfig::from_toml_str(
        "[vehicle]\nmass_kg = 2100.0\n[motors.rear]\nmap = \"MC_PM49\"\ntorque_scale = 0.8\n",
        Path::new("p"),
    )
    .unwrap();
    assert_eq!(c.vehicle.mass_kg, 2100.0);
    assert_eq!(c.motors.rear.torque_scale, 0.8);
    // Unknown fields stay errors, with their name.
    let e = preset_err("[motors.rear]\ntorque_scal = 0.8\n");
    assert!(e.contains("torque_scal"), "{e}");
    // Round trip of the full preset still works.
    let d = VehicleConfig::default();
    assert_eq!(
        VehicleConfig::from_toml_str(&d.to_toml(), Path::new("x")).unwrap(),
        d
    );
}

#[test]
fn config_fails_when_a_motor_map_is_missing_and_names_the_field() {
    let d = tmp();
    std::fs::write(d.path().join("p.toml"), "[motors.front]\nmap = \"NOPE\"\n").unwrap();
    let e = fails_with(
        d.path(),
        &["config", "--vehicle", "p.toml"],
        2,
        &["p.toml", "motors.front.map", "NOPE"],
    );
    assert!(!e.contains("/NOPE"), "names the resolved path: {e}");
}

#[test]
fn a_map_ending_below_the_top_speed_is_refused_with_the_fix() {
    let d = tmp();
    std::fs::write(
        d.path().join("p.toml"),
        "[motors.rear]\nspeed_scale = 0.47\n",
    )
    .unwrap();
    fails_with(
        d.path(),
        &["config", "--vehicle", "p.toml"],
        2,
        &[
            "motors.rear.map",
            "458.2 rad/s",
            "raise motors.rear.speed_scale to ≥ 0.515",
            "controller.v_max_mps",
        ],
    );
    // The same car with a lower top speed is fine.
    std::fs::write(
        d.path().join("q.toml"),
        "[motors.rear]\nspeed_scale = 0.47\n[controller]\nv_max_mps = 18.0\n",
    )
    .unwrap();
    let o = ecodrive_in(d.path(), &["config", "--vehicle", "q.toml"]);
    assert!(o.status.success(), "{}", common::stderr(&o));
}

#[test]
fn implausible_map_values_are_refused() {
    let d = tmp();
    let text = std::fs::read_to_string(repo("data/motors/MC_PM49.json")).unwrap();
    let base: serde_json::Value = serde_json::from_str(&text).unwrap();
    type Edit = fn(&mut serde_json::Value);
    let cases: [(&str, Edit, &str); 4] = [
        (
            "eff.json",
            |v| v["efficiency"][3][3] = serde_json::json!(1e-300),
            "efficiency[3][3]`: 1e-300",
        ),
        (
            "env.json",
            |v| v["max_torque_nm"][3] = serde_json::json!(1e300),
            "max_torque_nm[3]`: 1e300",
        ),
        (
            "zero.json",
            |v| {
                let n = v["max_torque_nm"].as_array().unwrap().len();
                v["max_torque_nm"] = serde_json::json!(vec![0.0; n]);
            },
            "max_torque_nm`: all zero",
        ),
        (
            "axis.json",
            |v| {
                let n = v["speed_rad_s"].as_array().unwrap().len();
                v["speed_rad_s"][n - 1] = serde_json::json!(1e12);
            },
            "speed_rad_s[",
        ),
    ];
    for (name, edit, needle) in cases {
        let mut v = base.clone();
        edit(&mut v);
        std::fs::write(d.path().join(name), v.to_string()).unwrap();
        std::fs::write(
            d.path().join("p.toml"),
            format!("[motors.rear]\nmap = \"{name}\"\n"),
        )
        .unwrap();
        fails_with(
            d.path(),
            &["config", "--vehicle", "p.toml"],
            2,
            &["motors.rear.map", name, needle],
        );
    }
}
