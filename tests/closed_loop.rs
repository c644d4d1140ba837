//! The closed-loop MPC on hand-made and shipped scenarios.

use ecodrive::config::VehicleConfig;
use ecodrive::mpc::build::Measured;
use ecodrive::mpc::prediction::Prediction;
use ecodrive::mpc::{Fault, Mpc, MpcOptions, PlanSource};
use ecodrive::scenario::{Scenario, Signal, SignalInterval, SignalState};
use ecodrive::sim::metrics::summarize;
use ecodrive::sim::{run, SimOptions};
use ecodrive::Car;
use ecodrive::Controller;
use std::sync::Arc;

fn setup(cfg: &VehicleConfig) -> Car {
    Car::new(cfg.clone()).unwrap()
}

/// A lead that cruises, brakes to a stop, waits, and pulls away.
fn queue_scenario() -> Scenario {
    let mut t = Vec::new();
    let mut v = Vec::new();
    for k in 0..=90 {
        let tk = k as f64;
        t.push(tk);
        v.push(match k {
            0..=10 => 12.0,
            11..=16 => 12.0 - 2.0 * (tk - 10.0),
            17..=40 => 0.0,
            41..=50 => 1.5 * (tk - 40.0),
            _ => 15.0,
        });
    }
    Scenario::from_speed_trace("queue", &t, &v).unwrap()
}

fn signal(id: &str, stop_line_m: f64, phases: &[(f64, f64, SignalState)]) -> Signal {
    Signal {
        id: id.into(),
        stop_line_m,
        intervals: phases
            .iter()
            .map(|&(start_s, end_s, state)| SignalInterval {
                start_s,
                end_s,
                state,
            })
            .collect(),
    }
}

#[test]
fn queued_lead_pulling_away_is_never_overlapped() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = setup(&cfg);
    let plant = car.plant();
    let sc = queue_scenario();
    let res = run(&car, &sc, &SimOptions::default());
    let s = summarize(&cfg, plant, &sc, &res);
    assert_eq!(s.collisions, 0);
    assert!(
        s.min_gap_m >= cfg.controller.gap_hard_min_m - 1e-6,
        "min gap {}",
        s.min_gap_m
    );
    // The ego really queued behind the lead (came close, stopped).
    assert!(s.min_gap_m < 5.0, "min gap {}", s.min_gap_m);
    assert!(res
        .steps
        .iter()
        .any(|st| st.ego_v_mps < 0.05 && st.t_s > 20.0 && st.t_s < 45.0));
    assert_eq!(s.solver_failures, 0);
    assert!(s.r_soc_pct.is_finite());
}

/// Window choice: a lone signal, no lead to follow (lead far ahead, the
/// car-following and terminal weights off), only comfort and energy.
fn window_case(d_to_line: f64, v0: f64, green_left: f64, red_len: f64) -> (String, Vec<String>) {
    let mut cfg = VehicleConfig::builtin().unwrap();
    cfg.controller.weights.w3 = 0.0;
    cfg.controller.weights.w4 = 0.0;
    cfg.controller.weights.w5 = 0.0;
    let car = setup(&cfg);
    let mut sc = Scenario::from_speed_trace("free", &[0.0, 200.0], &[20.0, 20.0]).unwrap();
    let line = 500.0 + d_to_line;
    let g2 = green_left + red_len;
    sc.signals = vec![signal(
        "S1",
        line,
        &[
            (0.0, green_left, SignalState::Green),
            (green_left, g2, SignalState::Red),
            (g2, 400.0, SignalState::Green),
        ],
    )];
    let n = cfg.horizon_steps();
    let mut pred = Prediction::ideal(&sc, 0.0, n, 0.1);
    for d in &mut pred.rear_m {
        *d += 10_000.0; // the lead is far away
    }
    let x = Measured {
        temp_c: 25.0,
        d_m: 500.0,
        v_mps: v0,
        soc: 0.8,
        t_front_nm: 10.0,
        t_rear_nm: 10.0,
    };
    let mut mpc = Mpc::new(&car, MpcOptions::default());
    let road = sc.road();
    let labels = mpc
        .candidates(0.0, &x, &pred, &road)
        .into_iter()
        .map(|c| c.label)
        .collect();
    let plan = mpc.update(0.0, &x, &pred, &road);
    let rec = mpc.last_record().unwrap().clone();
    assert_eq!(plan.source, PlanSource::Mpc, "{rec:?}");
    (rec.chosen, labels)
}

#[test]
fn window_choice_makes_the_current_green_when_that_is_cheaper() {
    // 60 m at 12 m/s with 8 s of green left, then 30 s of red.
    let (chosen, labels) = window_case(60.0, 12.0, 8.0, 30.0);
    assert!(labels.len() >= 2, "{labels:?}");
    assert_eq!(chosen, "S1@0s", "{labels:?}");
}

#[test]
fn window_choice_waits_for_the_next_green_when_that_is_cheaper() {
    // 110 m at 12 m/s with 7 s of green left (needs hard acceleration), then
    // only 3 s of red: arriving at the next green is cheap.
    let (chosen, labels) = window_case(110.0, 12.0, 7.0, 3.0);
    assert!(
        labels.iter().any(|l| l == "S1@0s"),
        "current window not a candidate: {labels:?}"
    );
    assert_eq!(chosen, "S1@10s", "{labels:?}");
}

#[test]
fn fallback_chain_shifted_plan_then_car_following() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = setup(&cfg);
    let plant = car.plant();
    let sc = queue_scenario();
    // One failure: the shifted plan covers it. Then a long run of failures:
    // the plan runs out and the car-following law drives.
    let opts = SimOptions {
        faults: std::iter::once(5)
            .chain(20..45)
            .map(|i| (i, Fault::SolverFailure))
            .collect(),
        ..SimOptions::default()
    };
    let res = run(&car, &sc, &opts);
    let s = summarize(&cfg, plant, &sc, &res);
    assert_eq!(res.updates[5].source, PlanSource::ShiftedPlan);
    assert_eq!(res.updates[20].source, PlanSource::ShiftedPlan);
    // The plan of update 19 covers 15 s: shifted until it runs out, then the law.
    assert_eq!(res.updates[33].source, PlanSource::ShiftedPlan);
    assert_eq!(
        res.updates[40].source,
        PlanSource::CarFollowing,
        "{:?}",
        res.updates[40]
    );
    assert!(
        s.fallbacks_shifted >= 2 && s.fallbacks_car_following >= 10,
        "{s:?}"
    );
    assert_eq!(s.fallbacks, s.fallbacks_shifted + s.fallbacks_car_following);
    assert_eq!(s.collisions, 0);
    assert!(res
        .steps
        .iter()
        .any(|st| st.source == PlanSource::CarFollowing));
    // The run went on to the end.
    assert!(res.steps.last().unwrap().t_s >= sc.duration_s() - 0.2);
}

/// Options whose predictor lies: the controller is told the lead keeps its
/// current speed forever; the real lead of `queue_scenario` stops at
/// t ≈ 16 s.
fn lying_prediction() -> SimOptions {
    SimOptions {
        predictor: Some(Arc::new(|sc: &Scenario, t: f64, _k: usize| {
            let mut p = Prediction::ideal(sc, t, 150, 0.1);
            let (d0, v0) = (p.rear_m[0], p.v_mps[0]);
            for k in 0..p.rear_m.len() {
                p.rear_m[k] = d0 + v0 * 0.1 * k as f64;
                p.v_mps[k] = v0;
            }
            p
        })),
        ..SimOptions::default()
    }
}

#[test]
fn safety_layer_brakes_when_the_prediction_lies() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = setup(&cfg);
    let plant = car.plant();
    let sc = queue_scenario();
    let mut opts = lying_prediction();
    let res = run(&car, &sc, &opts);
    let s = summarize(&cfg, plant, &sc, &res);
    assert!(s.safety_interventions >= 1, "{s:?}");
    assert_eq!(s.collisions, 0, "min gap {}", s.min_gap_m);
    // Without the safety layer the same lie ends in a collision.
    opts.safety = false;
    let res = run(&car, &sc, &opts);
    let s = summarize(&cfg, plant, &sc, &res);
    assert!(
        s.collisions >= 1 || s.min_gap_m < cfg.controller.gap_hard_min_m,
        "{s:?}"
    );
}

#[test]
fn metrics_on_a_hand_checkable_case() {
    // A lead cruising at 15 m/s on the flat; the ego starts 40 m behind at
    // the same speed and just follows: the same-segment energies are close,
    // the gap stays near 40 m, nothing is crossed.
    let cfg = VehicleConfig::builtin().unwrap();
    let car = setup(&cfg);
    let plant = car.plant();
    let sc = Scenario::from_speed_trace("cruise", &[0.0, 60.0], &[15.0, 15.0]).unwrap();
    let res = run(&car, &sc, &SimOptions::default());
    let s = summarize(&cfg, plant, &sc, &res);
    assert_eq!((s.collisions, s.red_crossings), (0, 0));
    assert!((s.segment_m - 900.0).abs() < 1.0, "{}", s.segment_m);
    assert!(s.segment_complete);
    // Lead energy by hand: 60 s at the cruise torque, split 1:1, on the maps.
    let f = plant.vehicle.road_load_n(15.0, 0.0);
    let t_half = 0.5 * f / plant.vehicle.params.ratio_per_m;
    let w = plant.drivetrain.omega(15.0);
    let p = plant.drivetrain.front.power_w(w, t_half) + plant.drivetrain.rear.power_w(w, t_half);
    let lead_wh = p * 60.0 / 3600.0;
    assert!(
        (s.lead_wh - lead_wh).abs() < 1e-6 * lead_wh,
        "{} vs {lead_wh}",
        s.lead_wh
    );
    assert!(lead_wh > f * 900.0 / 3600.0, "losses are positive");
    // R_SOC by its definition from the reported SOCs.
    let r = 100.0 * (s.ego_soc_end - s.lead_soc_end) / (0.8 - s.lead_soc_end);
    assert!((r - s.r_soc_pct).abs() < 1e-9);
    // The time series integrates to the reported segment energy.
    let e: f64 = res
        .steps
        .iter()
        .filter(|st| st.ego_d_m >= 0.0 && st.ego_d_m < 900.0)
        .map(|st| st.p_bat_w * 0.1 / 3600.0)
        .sum();
    assert!((e - s.ego_wh).abs() < 1e-9);
    assert!(
        s.min_gap_m > 20.0 && s.min_gap_m <= 40.0 + 1e-6,
        "{}",
        s.min_gap_m
    );
    assert!(s.r_m_instantaneous_pct >= s.r_m_planned_pct - 1e-9);
}

/// SPEC §11.1: when the measured state already violates the hard no-overlap
/// row (stopped 0.44 m behind a queued lead, `g_hard` = 0.5 m), the raw
/// instance is infeasible; the builder's least-violating repair keeps the
/// car where it is until the lead leaves, and the repaired instance solves.
#[test]
fn hard_gap_repair_gives_the_least_violating_plan() {
    use ecodrive::mpc::build::{braking_envelope, repair_hard_gap, HARD_GAP_BRAKING_SHARE};
    use ecodrive::ocp::solve::{solve_instance, SolveOptions};
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/ocp_instances/queued_stopped.json"
    ))
    .unwrap();
    let mut inst: ecodrive::ocp::OcpInstance = serde_json::from_str(&text).unwrap();
    let g = inst.car_following.gap_hard_min.unwrap();
    let n = inst.horizon.n;
    // ego 0.44 m behind the stopped lead's rear; the lead leaves after 8 s
    inst.initial.d = inst.lead.d[0] - 0.44;
    for k in 0..=n {
        let t = k as f64 * inst.horizon.dt;
        let (v, s) = if t > 8.0 {
            let tt = t - 8.0;
            (1.5 * tt, 0.75 * tt * tt)
        } else {
            (0.0, 0.0)
        };
        inst.lead.v[k] = v;
        inst.lead.d[k] = 2.0 + s;
    }
    let raw = solve_instance(&inst, &SolveOptions::default(), None);
    assert_eq!(
        raw.status.as_str(),
        "infeasible",
        "the raw row cannot be met"
    );
    let env = braking_envelope(
        inst.initial.d,
        inst.initial.v,
        -HARD_GAP_BRAKING_SHARE * inst.limits.a_min,
        inst.horizon.dt,
        n,
    );
    let mut fixed = inst.clone();
    assert!(repair_hard_gap(&mut fixed, &env));
    assert!(fixed.car_following.gap_hard_min.is_none());
    let r = solve_instance(&fixed, &SolveOptions::default(), None);
    assert!(r.status.is_success(), "repaired: {:?}", r.status);
    assert!(r.max_violation < 1e-6);
    // never closer than now while the lead waits; the original row holds
    // wherever the car can meet it
    let mut moved_after_lead = false;
    for k in 1..=n {
        let d = r.traj.x[k][0];
        let row = inst.lead.d[k] - g;
        assert!(
            d <= row.max(inst.initial.d + 2e-3) + 1e-6,
            "k {k}: {d} beyond {row}"
        );
        if inst.lead.v[k] == 0.0 {
            assert!(d <= inst.initial.d + 2e-3, "k {k}: crept to {d}");
        }
        moved_after_lead |= d > inst.initial.d + 0.1;
    }
    assert!(moved_after_lead, "follows once the lead leaves");
    // a feasible instance is left alone
    let mut far = inst.clone();
    far.initial.d = inst.lead.d[0] - 10.0;
    let env = braking_envelope(far.initial.d, 0.0, 2.7, far.horizon.dt, n);
    assert!(!repair_hard_gap(&mut far, &env));
    assert_eq!(far.car_following.gap_hard_min, Some(g));
}

#[test]
fn skipping_updates_while_the_safety_layer_brakes_gives_the_same_run() {
    // The lying prediction of the test above: the safety layer brakes and
    // holds the brake behind the stopped lead for several updates. The gap
    // guard is off: with it, the car slows early enough that the layer's
    // episode is too short to span an update, and this test is about the
    // skipping.
    let cfg = VehicleConfig::builtin().unwrap();
    let car = setup(&cfg);
    let plant = car.plant();
    let sc = queue_scenario();
    let mut opts = lying_prediction();
    opts.gap_guard = false;
    let skipped = run(&car, &sc, &opts);
    opts.solve_during_safety = true;
    let solved = run(&car, &sc, &opts);
    assert!(skipped.updates_skipped_safety > 0, "no update was skipped");
    assert_eq!(solved.updates_skipped_safety, 0);
    assert_eq!(
        skipped.updates.len() + skipped.updates_skipped_safety,
        solved.updates.len()
    );
    assert_eq!(skipped.steps.len(), solved.steps.len());
    for (a, b) in skipped.steps.iter().zip(&solved.steps) {
        // everything the plant did is identical; only the planned torques
        // of the braking steps (never applied) may differ
        let applied = |s: &ecodrive::sim::StepRecord| {
            [
                s.t_s,
                s.ego_d_m,
                s.ego_v_mps,
                s.ego_soc,
                s.t_front_nm,
                s.t_rear_nm,
                s.brake_n,
                s.p_bat_w,
                s.gap_m,
            ]
        };
        assert_eq!(applied(a), applied(b), "t = {}", a.t_s);
        assert_eq!(a.safety, b.safety);
        if !a.safety {
            assert_eq!(a.t_front_plan_nm, b.t_front_plan_nm, "t = {}", a.t_s);
            assert_eq!(a.source, b.source, "t = {}", a.t_s);
        }
    }
    let (s1, s2) = (
        summarize(&cfg, plant, &sc, &skipped),
        summarize(&cfg, plant, &sc, &solved),
    );
    assert_eq!(s1.r_soc_pct, s2.r_soc_pct);
    assert_eq!(s1.safety_steps, s2.safety_steps);
    // the skipped updates are not counted (a braking-time update can fall back)
    assert!(s1.fallbacks <= s2.fallbacks);
}

/// When the ego, held at signal `id`'s stop line, first crosses it in a run
/// of `sc` (s), and when that light last turned passable before (s).
fn crossing_after_wait(sc: &Scenario, id: &str) -> (f64, f64) {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = setup(&cfg);
    let plant = car.plant();
    let res = run(&car, sc, &SimOptions::default());
    let s = summarize(&cfg, plant, sc, &res);
    assert_eq!((s.collisions, s.red_crossings), (0, 0));
    let sig = sc.signals.iter().find(|g| g.id == id).expect("signal");
    let line = sig.stop_line_m;
    let crossed = res
        .steps
        .iter()
        .find(|st| st.ego_d_m > line)
        .map(|st| st.t_s)
        .expect("the ego never crossed");
    // the wait: the first step standing within 2 m of the line, at least
    // 20 s before the crossing
    let waited_from = res
        .steps
        .iter()
        .find(|st| st.t_s < crossed - 20.0 && st.ego_v_mps < 0.05 && line - st.ego_d_m < 2.0)
        .map(|st| st.t_s)
        .expect("the ego did not wait at the line");
    // the first green that opens after the wait began: a car that sat
    // through it and left on a later one fails the callers' check
    let green = sig
        .intervals
        .iter()
        .filter(|iv| iv.state == SignalState::Green && iv.start_s >= waited_from)
        .map(|iv| iv.start_s)
        .fold(f64::INFINITY, f64::min);
    assert!(
        green.is_finite(),
        "no green at {id} after t = {waited_from} s"
    );
    (crossed, green)
}

#[test]
fn a_car_held_at_a_red_line_far_behind_its_lead_leaves_on_green() {
    // corridor-lead24: the ego waits at J8:11 while its lead gets 0.7 km
    // ahead (a far-band objective of ~1e8). The crossing candidate,
    // warm-started from the wait it contradicts, must still converge when
    // the green opens: the car leaves on the green, not at its end. The
    // test guards the behaviour, not one mechanism (docs/CONTROLLER.md).
    let sc = ecodrive::scenario::load("corridor-lead24").unwrap();
    let (crossed, green) = crossing_after_wait(&sc, "J8:11");
    assert!(
        crossed < green + 3.0,
        "crossed at {crossed:.1} s, green at {green} s"
    );
}

#[test]
fn a_car_held_at_a_red_line_a_kilometre_behind_its_lead_leaves_on_green() {
    // The lead cruises through; the ego stops at a line that is red for a
    // minute while the lead gets a kilometre ahead. The crossing solves
    // must converge from a standstill at the hold line with a far-band
    // objective of ~1e8 (the OCP's objective scaling, the hold row's room
    // and the phase push to the barrier centre make them; docs/SOLVER.md).
    let mut sc = Scenario::from_speed_trace("far", &[0.0, 150.0], &[15.0, 15.0]).unwrap();
    sc.signals = vec![signal(
        "S1",
        300.0,
        &[
            (0.0, 15.0, SignalState::Green),
            (15.0, 75.0, SignalState::Red),
            (75.0, 400.0, SignalState::Green),
        ],
    )];
    let (crossed, green) = crossing_after_wait(&sc, "S1");
    assert!(
        crossed < green + 3.0,
        "crossed at {crossed:.1} s, green at {green} s"
    );
}
