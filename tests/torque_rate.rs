//! The applied motor torques keep the torque-rate limit the OCP assumed
//! (issue #15): on analog-101 the re-split used to chatter by ±10 N·m and
//! jump by up to 30 N·m per 0.1 s step against a limit of 15.

use ecodrive::config::VehicleConfig;
use ecodrive::sim::allocation::{allocate, RESPLIT_HYSTERESIS_W};
use ecodrive::sim::metrics::summarize;
use ecodrive::sim::{run, SimOptions, SimResult, SplitMode};
use ecodrive::Car;

fn max_step(res: &SimResult) -> (f64, f64) {
    res.steps
        .windows(2)
        .filter(|w| !w[0].safety && !w[1].safety)
        .fold((0.0f64, 0.0f64), |(f, r), w| {
            (
                f.max((w[1].t_front_nm - w[0].t_front_nm).abs()),
                r.max((w[1].t_rear_nm - w[0].t_rear_nm).abs()),
            )
        })
}

fn check(split: SplitMode) {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg.clone()).unwrap();
    let sc = ecodrive::scenario::load("analog-101").unwrap();
    let opts = SimOptions {
        split,
        ..SimOptions::default()
    };
    let res = run(&car, &sc, &opts);
    let limit = cfg.controller.torque_rate_max_nmps * cfg.controller.dt_s;
    let (df, dr) = max_step(&res);
    assert!(
        df <= limit + 1e-9,
        "{split:?}: max |ΔT_front| {df} N·m > {limit}"
    );
    assert!(
        dr <= limit + 1e-9,
        "{split:?}: max |ΔT_rear| {dr} N·m > {limit}"
    );
    let s = summarize(&cfg, car.plant(), &sc, &res);
    assert_eq!(s.torque_step_max_nm, df.max(dr));
    assert_eq!(s.collisions, 0);
    assert!(s.segment_complete);
    // The planned total is delivered: any shortfall is counted, and the
    // applied total torque follows the planned one except at those steps.
    let mut short = 0;
    for st in &res.steps {
        if st.safety || st.guard {
            continue;
        }
        let planned = st.t_front_plan_nm + st.t_rear_plan_nm;
        let applied = st.t_front_nm + st.t_rear_nm;
        if (planned - applied).abs() > 1e-6 {
            short += 1;
        }
    }
    assert!(
        short <= res.rate_limited_steps + res.clamped_steps,
        "{short} steps short, {} counted",
        res.rate_limited_steps
    );
}

#[test]
fn resplit_respects_the_rate_limit_on_analog_101() {
    check(SplitMode::Resplit);
}

#[test]
fn planned_split_respects_the_rate_limit_on_analog_101() {
    check(SplitMode::Planned);
}

#[test]
fn allocation_stays_in_the_box_and_makes_up_braking() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg).unwrap();
    let dt = &car.plant().drivetrain;
    let w = dt.omega(10.0);
    let u = ecodrive::models::PlantInput {
        t_front_nm: -60.0,
        t_rear_nm: -60.0,
        brake_n: 0.0,
    };
    // From 20 + 20 N·m of traction, 15 N·m per step: the motors reach
    // 5 + 5 N·m; the 130 N·m of braking torque missing go to the brake.
    let a = allocate(dt, w, &u, (20.0, 20.0), 15.0, true);
    assert!((a.input.t_front_nm - 5.0).abs() < 1e-12);
    assert!((a.input.t_rear_nm - 5.0).abs() < 1e-12);
    assert!((a.shortfall_nm + 130.0).abs() < 1e-9);
    assert!((a.input.brake_n - 130.0 * dt.ratio_per_m).abs() < 1e-6);
    // Within reach: the total is delivered, each motor within its box.
    let u = ecodrive::models::PlantInput {
        t_front_nm: 30.0,
        t_rear_nm: 30.0,
        brake_n: 0.0,
    };
    let a = allocate(dt, w, &u, (20.0, 25.0), 15.0, true);
    assert!(a.shortfall_nm.abs() < 1e-9);
    assert!((a.input.t_front_nm + a.input.t_rear_nm - 60.0).abs() < 1e-9);
    assert!((a.input.t_front_nm - 20.0).abs() <= 15.0 + 1e-12);
    assert!((a.input.t_rear_nm - 25.0).abs() <= 15.0 + 1e-12);
    // Re-applying the same total from the split just chosen keeps it
    // unless another split saves more than the hysteresis.
    let prev = (a.input.t_front_nm, a.input.t_rear_nm);
    let b = allocate(dt, w, &u, prev, 15.0, true);
    let p = |tf: f64, tr: f64| dt.traction_power_w(w, tf, tr);
    assert!(
        (b.input.t_front_nm - prev.0).abs() < 1e-9
            || p(b.input.t_front_nm, b.input.t_rear_nm) < p(prev.0, prev.1) - RESPLIT_HYSTERESIS_W
    );
}
