//! The preset's standstill gap and minimum moving time gap (issue #15):
//! `controller.d_min_m` (alias `standstill_gap_m`) and `controller.h_min_s`
//! (alias `min_time_gap_s`), checked against plausible ranges and each other.

use ecodrive::config::VehicleConfig;
use std::path::Path;

fn parse(text: &str) -> Result<VehicleConfig, String> {
    VehicleConfig::from_toml_str(text, Path::new("p.toml")).map_err(|e| e.to_string())
}

#[test]
fn the_gaps_take_their_descriptive_names_too() {
    let cfg = parse("[controller]\nstandstill_gap_m = 2.0\nmin_time_gap_s = 0.8\n").unwrap();
    assert_eq!(cfg.controller.d_min_m, 2.0);
    assert_eq!(cfg.controller.h_min_s, 0.8);
    let same = parse("[controller]\nd_min_m = 2.0\nh_min_s = 0.8\n").unwrap();
    assert_eq!(cfg, same);
}

#[test]
fn implausible_gaps_are_refused_by_name() {
    for (text, field) in [
        ("[controller]\nd_min_m = 0.2\n", "controller.d_min_m"),
        ("[controller]\nd_min_m = 50.0\n", "controller.d_min_m"),
        ("[controller]\nh_min_s = 6.0\n", "controller.h_min_s"),
        ("[controller]\nh_min_s = -0.1\n", "controller.h_min_s"),
        ("[controller]\nstandstill_gap_m = 0.2\n", "standstill_gap_m"),
        ("[controller]\nmin_time_gap_s = 6.0\n", "min_time_gap_s"),
        ("[controller]\nh_min_s = 3.0\n", "controller.h_head_s"),
        (
            "[controller]\ngap_hard_min_m = 20.0\n",
            "controller.gap_hard_min_m",
        ),
    ] {
        let err = parse(text).unwrap_err();
        assert!(
            err.contains(field) && err.contains("p.toml"),
            "{text}: {err}"
        );
    }
}
