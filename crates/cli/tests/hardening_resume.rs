//! A sweep killed with SIGKILL in the middle and started again with the
//! same command resumes: finished runs are not redone, and the final table
//! is exactly the uninterrupted one (timing columns aside, which differ
//! between any two runs) (issue #15, "sweeps that survive a kill").

mod common;
use common::{ecodrive_in, stderr, tmp};
use ecodrive::study::sweep::{read_dir, JOURNAL_NAME};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const ARGS: &[&str] = &[
    "sweep",
    "--scenarios",
    "analog-11084",
    "--sigma",
    "0.5,1.0",
    "--seeds",
    "4",
    "--threads",
    "2",
    "--quiet",
];

fn finished_runs(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join(JOURNAL_NAME))
        .map(|t| t.lines().count().saturating_sub(1))
        .unwrap_or(0)
}

fn sweep_then_kill(cwd: &Path, out: &str, after_runs: usize) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ecodrive"))
        .args(ARGS)
        .args(["--out", out])
        .current_dir(cwd)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while finished_runs(&cwd.join(out)) < after_runs {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before it could be killed"
        );
        assert!(t0.elapsed() < Duration::from_secs(300), "sweep too slow");
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
}

#[test]
fn killed_sweep_resumes_to_the_uninterrupted_table() {
    let d = tmp();
    let p = d.path();
    // Uninterrupted reference.
    let mut a = ARGS.to_vec();
    a.extend(["--out", "ref"]);
    let o = ecodrive_in(p, &a);
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, reference) = read_dir(&p.join("ref")).unwrap();
    assert_eq!(reference.rows.len(), 8);

    // Killed twice (after 2, then after 5 finished runs), resumed each time.
    sweep_then_kill(p, "k", 2);
    assert!(!p.join("k/sweep.csv").exists(), "no table before the end");
    let before = finished_runs(&p.join("k"));
    assert!((2..8).contains(&before), "{before}");
    sweep_then_kill(p, "k", 5);
    let mut a = ARGS.to_vec();
    a.extend(["--out", "k"]);
    let o = ecodrive_in(p, &a);
    let e = stderr(&o);
    assert!(o.status.success(), "{e}");
    let resumed: usize = e
        .split("resuming: ")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no resume message in {e}"));
    assert!(resumed >= 5, "{e}");
    assert!(
        !p.join("k").join(JOURNAL_NAME).exists(),
        "journal left behind"
    );
    let (m, resumed_table) = read_dir(&p.join("k")).unwrap();
    assert_eq!(m.run_indices, (0..8).collect::<Vec<_>>());
    assert_eq!(resumed_table.without_timing(), reference.without_timing());
    // A rerun of a finished sweep starts over (no journal) and gives the
    // same table again.
    let o = ecodrive_in(p, &a);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("resuming"));
}

#[test]
fn a_journal_of_another_sweep_is_not_used() {
    let d = tmp();
    let p = d.path();
    sweep_then_kill(p, "k", 1);
    // Same folder, different grid (other seeds): starts from scratch.
    let o = ecodrive_in(
        p,
        &[
            "sweep",
            "--scenarios",
            "analog-11084",
            "--sigma",
            "0.5",
            "--seeds",
            "1",
            "--out",
            "k",
            "--quiet",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("resuming"), "{}", stderr(&o));
    let (_, t) = read_dir(&p.join("k")).unwrap();
    assert_eq!(t.rows.len(), 1);
}
