//! Outputs are checked before computing, never mix two runs' files, are
//! written atomically, and `sweep merge` never overwrites an input
//! (issue #15, "outputs").

mod common;
use common::{ecodrive_in, fails_with, stderr, tmp};
use std::path::Path;
use std::time::Instant;

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn out_pointing_at_a_file_fails_before_computing() {
    let d = tmp();
    std::fs::write(d.path().join("f"), "x").unwrap();
    let t = Instant::now();
    fails_with(
        d.path(),
        &["run", "--scenario", "analog-11084", "--out", "f"],
        2,
        &["output f", "not a directory"],
    );
    // A whole run takes seconds; the check comes first.
    assert!(t.elapsed().as_secs_f64() < 1.5, "{:?}", t.elapsed());
    for args in [
        vec!["reproduce", "--out", "f"],
        vec!["sweep", "--out", "f", "--seeds", "1"],
        vec!["motors", "--out", "f"],
    ] {
        fails_with(d.path(), &args, 2, &["output f", "not a directory"]);
    }
    assert_eq!(std::fs::read_to_string(d.path().join("f")).unwrap(), "x");
}

#[test]
fn missing_directory_of_an_output_file_is_named() {
    let d = tmp();
    fails_with(
        d.path(),
        &["scenario", "plot", "udds", "--out", "missing/x.png"],
        2,
        &["missing/x.png", "the directory missing does not exist"],
    );
    let inst = common::repo("data/ocp_instances/cruise_12.json");
    fails_with(
        d.path(),
        &["ocp", "solve", &inst, "--out", "nope/sol.json"],
        2,
        &["nope/sol.json", "does not exist"],
    );
}

#[test]
fn rerun_into_the_same_folder_removes_the_previous_runs_files() {
    let d = tmp();
    let run = |extra: &[&str]| {
        let mut a = vec!["run", "--scenario", "analog-11084", "--out", "o"];
        a.extend_from_slice(extra);
        let o = ecodrive_in(d.path(), &a);
        assert!(o.status.success(), "{}", stderr(&o));
    };
    run(&["--export-ocp", "2"]);
    let first = names(&d.path().join("o"));
    assert!(
        first.iter().any(|n| n.starts_with("ocp_update0002")),
        "{first:?}"
    );
    assert!(first.iter().any(|n| n == "states.png"), "{first:?}");
    run(&["--no-figures"]);
    let second = names(&d.path().join("o"));
    assert!(
        !second
            .iter()
            .any(|n| n.starts_with("ocp_update") || n.ends_with(".png")),
        "old files kept: {second:?}"
    );
    assert!(second.iter().any(|n| n == "timeseries.csv"));
    assert!(!second.iter().any(|n| n.contains(".partial")), "{second:?}");
}

#[test]
fn a_foreign_non_empty_folder_is_refused_unless_forced() {
    let d = tmp();
    std::fs::create_dir(d.path().join("mine")).unwrap();
    std::fs::write(d.path().join("mine/notes.txt"), "keep me").unwrap();
    let args = [
        "run",
        "--scenario",
        "analog-11084",
        "--out",
        "mine",
        "--no-figures",
    ];
    fails_with(d.path(), &args, 2, &["notes.txt", "--force"]);
    let mut forced = args.to_vec();
    forced.push("--force");
    let o = ecodrive_in(d.path(), &forced);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(d.path().join("mine/notes.txt")).unwrap(),
        "keep me"
    );
    // A rerun with --force removes our files again but keeps the user's.
    let o = ecodrive_in(d.path(), &forced);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(d.path().join("mine/notes.txt").exists());
    assert!(d.path().join("mine/timeseries.csv").exists());
}

#[test]
fn sweep_merge_refuses_to_overwrite_an_input_shard() {
    let d = tmp();
    for i in 1..=2 {
        let o = ecodrive_in(
            d.path(),
            &[
                "sweep",
                "--scenarios",
                "udds",
                "--sigma",
                "0.5",
                "--seeds",
                "2",
                "--shard",
                &format!("{i}/2"),
                "--out",
                &format!("s{i}"),
                "--quiet",
            ],
        );
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let before = std::fs::read(d.path().join("s1/sweep.csv")).unwrap();
    fails_with(
        d.path(),
        &["sweep", "merge", "s1", "s2", "--out", "./s1"],
        2,
        &["--out ./s1", "shard directory s1", "overwrite"],
    );
    assert_eq!(
        std::fs::read(d.path().join("s1/sweep.csv")).unwrap(),
        before
    );
    let o = ecodrive_in(d.path(), &["sweep", "merge", "s1", "s2", "--out", "m"]);
    assert!(o.status.success(), "{}", stderr(&o));
}
