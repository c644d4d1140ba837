//! `ecodrive ocp solve` exits with a documented code per solver outcome
//! (README "Exit codes"): 0 optimal/acceptable, 3 infeasible, 4 iteration
//! limit, 5 time limit, 6 numerical failure; the solution is written in
//! every case.

mod common;
use common::{ecodrive_in, repo, stderr, tmp};

fn solve(instance: &str, extra: &[&str]) -> (Option<i32>, String, bool) {
    let d = tmp();
    let inst = repo(&format!("data/ocp_instances/{instance}"));
    let mut args = vec!["ocp", "solve", inst.as_str(), "--out", "sol.json"];
    args.extend_from_slice(extra);
    let o = ecodrive_in(d.path(), &args);
    let written = d.path().join("sol.json").exists();
    (o.status.code(), stderr(&o), written)
}

#[test]
fn optimal_exits_zero() {
    let (code, e, written) = solve("cruise_12.json", &[]);
    assert_eq!(code, Some(0), "{e}");
    assert!(
        e.contains("status optimal") || e.contains("status acceptable"),
        "{e}"
    );
    assert!(written);
}

#[test]
fn infeasible_exits_three() {
    let (code, e, written) = solve("infeasible_red_too_close.json", &[]);
    assert_eq!(code, Some(3), "{e}");
    assert!(e.contains("status infeasible"), "{e}");
    assert!(written);
}

#[test]
fn every_status_maps_to_its_documented_code() {
    // Small budgets end solves in the time limit (or in whatever status the
    // solver reports when its budget runs out): whatever the status printed,
    // the exit code is the documented one for it.
    let mut seen = Vec::new();
    for t in ["1e-6", "1e-5", "1e-4", "3e-4", "1e-3", "10"] {
        let (code, e, written) = solve("cruise_12.json", &["--max-time", t]);
        let status = e
            .split("status ")
            .nth(1)
            .and_then(|r| r.split_whitespace().next())
            .unwrap_or_else(|| panic!("no status in {e}"))
            .to_string();
        let expected = match status.as_str() {
            "optimal" | "acceptable" => 0,
            "infeasible" => 3,
            "max_iterations" => 4,
            "max_time" => 5,
            "numerical_failure" => 6,
            other => panic!("unknown status {other}"),
        };
        assert_eq!(code, Some(expected), "--max-time {t}: {e}");
        assert!(written);
        seen.push(status);
    }
    assert!(seen.iter().any(|s| s != "optimal"), "{seen:?}");
}

#[test]
fn vehicle_flag_on_commands_without_a_preset_is_an_error() {
    let d = tmp();
    common::fails_with(
        d.path(),
        &["--vehicle", "x.toml", "scenario", "list"],
        2,
        &[
            "--vehicle x.toml",
            "`scenario` and `ocp` do not use a vehicle preset",
        ],
    );
}
