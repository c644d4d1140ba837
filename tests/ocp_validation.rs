//! Rejection of bad instances with clear errors, and honest statuses.

use ecodrive::ocp::instance::OcpReadError;
use ecodrive::ocp::{solve_instance, OcpInstance, SolveOptions};
use ecodrive::solver::Status;
use std::path::Path;

fn text(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data/ocp_instances")
        .join(name);
    std::fs::read_to_string(p).unwrap()
}

fn base() -> OcpInstance {
    OcpInstance::from_json(&text("cruise_12.json")).unwrap()
}

fn err_of(inst: &OcpInstance) -> String {
    inst.validate().expect_err("should be rejected").to_string()
}

#[test]
fn ocp_rejects_wrong_lengths() {
    let mut i = base();
    i.lead.d.pop();
    let e = err_of(&i);
    assert!(
        e.contains("lead.d") && e.contains("151") && e.contains("150"),
        "{e}"
    );
    let mut i = base();
    i.grade.push(0.0);
    assert!(err_of(&i).contains("grade"));
    let mut i = base();
    i.limits.v_max.truncate(10);
    assert!(err_of(&i).contains("limits.v_max"));
    let mut i = base();
    i.position_upper = Some(vec![None; 3]);
    assert!(err_of(&i).contains("position_upper"));
}

#[test]
fn ocp_rejects_nan_and_contradictions() {
    let mut i = base();
    i.lead.v[17] = f64::NAN;
    let e = err_of(&i);
    assert!(e.contains("lead.v") && e.contains("17"), "{e}");
    let mut i = base();
    i.limits.a_min = 4.0;
    assert!(err_of(&i).contains("a_min"));
    let mut i = base();
    i.motors.rear.envelope.t_max[2] = -5.0;
    let e = err_of(&i);
    assert!(
        e.contains("motors.rear.envelope.t_max") && e.contains("index 2"),
        "{e}"
    );
    let mut i = base();
    i.motors.front.envelope.t_min[0] = 3.0;
    assert!(err_of(&i).contains("t_min"));
    let mut i = base();
    i.battery.p_min = 1e6;
    assert!(err_of(&i).contains("p_min"));
    let mut i = base();
    i.format = "ecodrive-ocp/9".into();
    assert!(err_of(&i).contains("format"));
    let mut i = base();
    i.motors.front.poly.terms[0][0] = 1.5;
    assert!(err_of(&i).contains("exponent"));
}

#[test]
fn ocp_rejects_bad_json_with_message() {
    let t = text("cruise_12.json").replacen("\"horizon\"", "\"horizonx\"", 1);
    match OcpInstance::from_json(&t) {
        Err(e @ OcpReadError::Json { .. }) => assert!(e.to_string().contains("horizon")),
        other => panic!("expected a JSON error, got {other:?}"),
    }
    // NaN is not JSON
    let t = text("cruise_12.json").replacen("\"mass\": 1780.0", "\"mass\": NaN", 1);
    assert!(OcpInstance::from_json(&t).is_err());
}

#[test]
fn ocp_infeasible_instance_returns_status_not_panic() {
    let i = OcpInstance::from_json(&text("infeasible_red_too_close.json")).unwrap();
    let r = solve_instance(&i, &SolveOptions::default(), None);
    assert_eq!(r.status, Status::Infeasible);
    assert!(r.max_violation > 1.0);
    assert_eq!(r.traj.x.len(), i.n() + 1);
    assert!(r.traj.x.iter().flatten().all(|v| v.is_finite()));
    // initial torques that contradict the first stage's envelope + rate
    let mut i = base();
    i.initial.t_front = 400.0;
    let r = solve_instance(&i, &SolveOptions::default(), None);
    assert!(
        !r.status.is_success() || r.max_violation <= 1e-6,
        "{:?} {}",
        r.status,
        r.max_violation
    );
}

#[test]
fn ocp_solution_document_round_trip() {
    let i = base();
    let r = solve_instance(&i, &SolveOptions::default(), None);
    let doc = r.to_solution();
    assert_eq!(doc.format, "ecodrive-ocp-solution/1");
    assert_eq!(doc.status, "optimal");
    assert_eq!(doc.x.len(), 151);
    assert_eq!(doc.u.len(), 150);
    assert_eq!(doc.s.len(), 150);
    let t = serde_json::to_string(&doc).unwrap();
    let back: ecodrive::ocp::OcpSolution = serde_json::from_str(&t).unwrap();
    assert_eq!(back.status, doc.status);
    assert_eq!(back.x.len(), doc.x.len());
    for (a, b) in back.u.iter().flatten().zip(doc.u.iter().flatten()) {
        assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()));
    }
    // the evaluator agrees with the document
    let ev = i.evaluate(&ecodrive::ocp::Trajectory {
        x: doc.x,
        u: doc.u,
        s: doc.s,
    });
    assert!((ev.objective - doc.objective).abs() < 1e-9 * doc.objective.abs());
    assert!(ev.max_violation <= 1e-6);
}
