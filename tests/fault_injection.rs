//! Fault injection (issue #15): a solver that returns NaN, stops on its
//! iteration limit or on its time budget in the middle of a run. The run
//! completes through the fallback chain, and every fallback is counted by
//! kind in the summary.

use ecodrive::config::VehicleConfig;
use ecodrive::mpc::{Fault, PlanSource};
use ecodrive::ocp::{solve_instance, OcpInstance, SolveOptions};
use ecodrive::sim::metrics::{summarize, Summary};
use ecodrive::sim::{run, SimOptions};
use ecodrive::solver::Status;
use ecodrive::Car;

/// Updates 10–13 (a run the shifted plan covers) and 60 fail with `fault`.
fn faulted_run(fault: Fault) -> Summary {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg.clone()).unwrap();
    let sc = ecodrive::scenario::load("analog-101").unwrap();
    let faults: Vec<_> = (10..14).chain([60]).map(|i| (i, fault)).collect();
    let opts = SimOptions {
        faults,
        ..SimOptions::default()
    };
    let res = run(&car, &sc, &opts);
    // No update was skipped in this run: record i is update i.
    assert_eq!(res.updates_skipped_safety, 0);
    for i in (10..14).chain([60]) {
        assert_ne!(res.updates[i].source, PlanSource::Mpc, "update {i}");
    }
    assert_eq!(res.updates[14].source, PlanSource::Mpc);
    assert!(res
        .steps
        .iter()
        .all(|s| s.ego_v_mps.is_finite() && s.t_front_nm.is_finite() && s.t_rear_nm.is_finite()));
    let s = summarize(&cfg, car.plant(), &sc, &res);
    assert!(s.segment_complete, "the run completes");
    assert_eq!(s.collisions, 0);
    assert!(s.r_soc_pct.is_finite());
    assert_eq!(s.solver_failures, 5, "{s:?}");
    assert_eq!(s.fallbacks, 5);
    assert_eq!(s.fallbacks, s.fallbacks_shifted + s.fallbacks_car_following);
    s
}

#[test]
fn a_solver_returning_nan_falls_back_and_is_counted() {
    let s = faulted_run(Fault::NonFinite);
    assert_eq!(s.failed_non_finite, 5);
    assert_eq!(
        s.failed_non_finite + s.failed_other + s.failed_infeasible,
        5
    );
}

#[test]
fn an_iteration_limit_falls_back_and_is_counted() {
    let s = faulted_run(Fault::IterationLimit);
    assert_eq!(s.failed_max_iterations, 5);
}

#[test]
fn a_time_limit_falls_back_and_is_counted() {
    let s = faulted_run(Fault::TimeLimit);
    assert_eq!(s.failed_max_time, 5);
}

#[test]
fn an_injected_failure_falls_back_and_is_counted() {
    let s = faulted_run(Fault::SolverFailure);
    assert_eq!(s.failed_injected, 5);
}

#[test]
fn a_time_budget_too_small_for_one_iteration_is_a_time_limit() {
    // `ocp solve --max-time 1e-9` used to report `infeasible` (exit 3)
    // instead of the time limit (exit 5).
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/ocp_instances/cruise_12.json"
    ))
    .unwrap();
    let inst = OcpInstance::from_json(&text).unwrap();
    let opts = SolveOptions {
        max_time_s: 1e-9,
        ..SolveOptions::default()
    };
    let res = solve_instance(&inst, &opts, None);
    assert_eq!(res.status, Status::MaxTime);
    // With time to spare the same instance solves.
    let res = solve_instance(&inst, &SolveOptions::default(), None);
    assert!(res.status.is_success(), "{:?}", res.status);
}
