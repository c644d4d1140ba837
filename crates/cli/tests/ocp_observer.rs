//! Observers of an OCP solve: the recorded phases and iterates agree with
//! the result, observing changes nothing, and `ecodrive ocp solve --trace`
//! prints one table row per iterate.

use ecodrive::ocp::observer::{OcpRecorder, PhaseKind};
use ecodrive::ocp::{
    solve_instance, solve_instance_observed, OcpInstance, OcpWorkspace, SolveOptions,
};
use std::path::PathBuf;
use std::process::Command;

fn instance_path(name: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .join("data/ocp_instances")
        .join(name)
}

fn instance(name: &str) -> OcpInstance {
    let text = std::fs::read_to_string(instance_path(name)).expect("read instance");
    OcpInstance::from_json(&text).expect("parse instance")
}

/// Instances whose solves take different paths: two phases only, a cold
/// dual retry or refinements, an infeasible one.
const INSTANCES: [&str; 4] = [
    "cruise_12.json",
    "red_then_green.json",
    "lead_stop_and_go.json",
    "infeasible_red_too_close.json",
];

#[test]
fn observed_solve_is_identical_and_records_every_phase() {
    for name in INSTANCES {
        let inst = instance(name);
        let opts = SolveOptions::default();
        let plain = solve_instance(&inst, &opts, None);
        let mut rec = OcpRecorder::default();
        let observed =
            solve_instance_observed(&mut OcpWorkspace::default(), &inst, &opts, None, &mut rec);
        assert_eq!(plain.status, observed.status, "{name}");
        assert_eq!(plain.iterations, observed.iterations, "{name}");
        assert_eq!(plain.phases, observed.phases, "{name}");
        assert_eq!(
            plain.objective.to_bits(),
            observed.objective.to_bits(),
            "{name}"
        );
        assert_eq!(plain.traj, observed.traj, "{name}");
        // phases in order, the first one relaxed (a cold solve)
        assert_eq!(rec.phases.len(), plain.phases, "{name}");
        assert!(rec
            .phases
            .iter()
            .enumerate()
            .all(|(i, p)| p.phase.index == i));
        assert_eq!(rec.phases[0].phase.kind, PhaseKind::Relaxed, "{name}");
        let total: usize = rec.phases.iter().map(|p| p.iterations).sum();
        assert_eq!(total, plain.iterations, "{name}");
        // every phase's iterates: numbered 0..=iterations, μ non-increasing
        for p in &rec.phases {
            let its: Vec<_> = rec
                .iterations
                .iter()
                .filter(|(ph, _)| *ph == p.phase)
                .map(|(_, r)| r)
                .collect();
            assert_eq!(
                its.len(),
                p.iterations + 1,
                "{name} phase {}",
                p.phase.index
            );
            assert!(its.iter().enumerate().all(|(i, r)| r.iter == i));
            assert!(its.windows(2).all(|w| w[1].mu <= w[0].mu));
        }
        // refinement phases follow a round of flip candidates
        let refinements = rec
            .phases
            .iter()
            .filter(|p| p.phase.kind == PhaseKind::Refinement)
            .count();
        if refinements > 0 {
            assert!(rec.flips.iter().any(|(_, c)| !c.is_empty()), "{name}");
        }
    }
}

#[test]
fn cli_trace_prints_a_row_per_iterate() {
    let path = instance_path("cruise_12.json");
    let out = Command::new(env!("CARGO_BIN_EXE_ecodrive"))
        .args(["ocp", "solve", path.to_str().expect("path"), "--trace"])
        .output()
        .expect("run ecodrive");
    assert!(out.status.success());
    // stdout is still exactly the solution document
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("solution JSON");
    let iterations = doc["iterations"].as_u64().expect("iterations") as usize;
    let err = String::from_utf8_lossy(&out.stderr);
    let headers = err.lines().filter(|l| l.starts_with("iter ")).count();
    let ends = err
        .lines()
        .filter(|l| l.starts_with("phase ") && l.contains(" after "))
        .count();
    assert!(headers >= 1 && headers == ends, "{err}");
    // rows start with the iteration number
    let rows = err
        .lines()
        .filter(|l| {
            l.split_whitespace()
                .next()
                .is_some_and(|t| t.parse::<usize>().is_ok())
        })
        .count();
    assert_eq!(rows, iterations + headers, "{err}");
    assert!(err.contains("lg(mu)") && err.contains("alpha_pr"));
}
