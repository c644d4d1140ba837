//! The gap guard keeps the hard minimum gap on the measured state under
//! noisy predictions (issue #15): runs of the noise study that went below
//! `controller.gap_hard_min_m` without it stay at or above it with it.

use ecodrive::config::VehicleConfig;
use ecodrive::mpc::noise::{run_seed, NoiseConfig};
use ecodrive::sim::metrics::summarize;
use ecodrive::sim::{run, SimOptions, SimResult};
use ecodrive::study::sweep::{RunSpec, SweepOptions};
use ecodrive::Car;

/// Runs of the noise study (`ecodrive reproduce`, master seed 0, on
/// analog-11084) whose minimum gap was the worst of their configuration
/// before the guard: 0.37–0.41 m.
fn worst_noise_runs() -> Vec<RunSpec> {
    let cases = [
        (0.0, 0.0, 5.0, 19),
        (3.0, 0.0, 0.0, 8),
        (0.2, 0.5, 0.0, 2),
        (0.5, 0.25, 1.0, 10),
    ];
    cases
        .iter()
        .enumerate()
        .map(|(index, &(sigma, mu, phase, seed_index))| {
            let noise = NoiseConfig {
                sigma_mps2: sigma,
                mu_mps2: mu,
                phase_s: phase,
            };
            RunSpec {
                index,
                scenario: "analog-11084".into(),
                noise,
                seed_index,
                seed: run_seed(0, "analog-11084", &noise, seed_index),
                ambient_temperature_c: None,
            }
        })
        .collect()
}

fn run_spec(car: &Car, spec: &RunSpec, guard: bool) -> SimResult {
    let cfg = car.config();
    let sweep = SweepOptions::default();
    let mut opts: SimOptions = sweep.run_options(cfg, spec);
    opts.gap_guard = guard;
    let sc = ecodrive::scenario::load(&spec.scenario).unwrap();
    run(car, &sc, &opts)
}

#[test]
fn the_measured_gap_never_goes_below_the_hard_minimum_under_noise() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg.clone()).unwrap();
    let g_hard = cfg.controller.gap_hard_min_m;
    let mut worst_without = f64::INFINITY;
    for spec in worst_noise_runs() {
        let sc = ecodrive::scenario::load(&spec.scenario).unwrap();
        let with = run_spec(&car, &spec, true);
        let s = summarize(&cfg, car.plant(), &sc, &with);
        let min_gap = with
            .steps
            .iter()
            .map(|st| st.gap_m)
            .fold(f64::INFINITY, f64::min);
        assert!(
            min_gap >= g_hard,
            "{} seed {}: min measured gap {min_gap} m < {g_hard} m",
            spec.noise.label(),
            spec.seed_index
        );
        assert_eq!(s.min_gap_m, min_gap);
        assert_eq!(s.collisions, 0);
        assert_eq!(s.red_crossings, 0);
        assert!(s.r_soc_pct.is_finite());
        assert!(
            with.guard_steps + with.guard_emergency_steps > 0,
            "the guard acted"
        );
        let without = run_spec(&car, &spec, false);
        let m = without
            .steps
            .iter()
            .map(|st| st.gap_m)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(without.guard_steps + without.guard_emergency_steps, 0);
        worst_without = worst_without.min(m);
    }
    // The same runs without the guard go below the hard minimum: the test
    // above can fail.
    assert!(worst_without < g_hard - 0.05, "{worst_without}");
}

#[test]
fn the_guard_changes_nothing_where_it_never_acts() {
    // An ideal-V2X run in which the guard never acts is the same run with
    // the guard off, step for step.
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg).unwrap();
    let spec = RunSpec {
        index: 0,
        scenario: "corridor-lead24".into(),
        noise: NoiseConfig::IDEAL,
        seed_index: 0,
        seed: 0,
        ambient_temperature_c: None,
    };
    let with = run_spec(&car, &spec, true);
    let without = run_spec(&car, &spec, false);
    assert_eq!(with.guard_steps + with.guard_emergency_steps, 0);
    assert_eq!(with.steps.len(), without.steps.len());
    for (a, b) in with.steps.iter().zip(&without.steps) {
        assert_eq!(a, b);
    }
}
