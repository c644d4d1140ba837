//! The `ecodrive scenario` subcommand end to end (the built binary).

use std::path::Path;
use std::process::Command;

fn ecodrive(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ecodrive"))
        .args(args)
        .env("RUST_BACKTRACE", "0")
        .output()
        .expect("run ecodrive")
}

fn text(o: &[u8]) -> String {
    String::from_utf8_lossy(o).into_owned()
}

#[test]
fn list_shows_the_shipped_set() {
    let o = ecodrive(&["scenario", "list"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    for n in [
        "analog-101",
        "analog-9799",
        "analog-10196",
        "analog-11084",
        "udds",
        "us06",
    ] {
        assert!(s.contains(n), "{n} missing in\n{s}");
    }
    assert!(s.lines().count() >= 28, "{s}");
}

#[test]
fn show_and_check_a_builtin() {
    let o = ecodrive(&["scenario", "show", "analog-10196"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(
        s.contains("analog of reference vehicle 10196") && s.contains("stop line"),
        "{s}"
    );

    let o = ecodrive(&["scenario", "check", "analog-10196"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("result: PASS"));
}

#[test]
fn check_exits_1_when_the_audit_fails() {
    // US06 accelerates at 3.76 m/s², above the 3 m/s² limit
    let o = ecodrive(&["scenario", "check", "us06"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stdout).contains("[FAIL] acceleration"),
        "{}",
        text(&o.stdout)
    );
    assert!(text(&o.stderr).contains("fails the realism audit"));
    // with a looser limit it passes
    let o = ecodrive(&["scenario", "check", "us06", "--max-accel", "4"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stdout));
}

#[test]
fn check_reports_invalid_files_with_row_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.json");
    let o = ecodrive(&[
        "scenario",
        "show",
        "analog-101",
        "--export",
        good.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let body = std::fs::read_to_string(&good).unwrap();
    // break row 3: time goes back
    let bad_body = body.replacen("\n      [0.3, ", "\n      [0.1, ", 1);
    assert_ne!(bad_body, body);
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, bad_body).unwrap();
    let o = ecodrive(&["scenario", "check", bad.to_str().unwrap()]);
    assert!(!o.status.success());
    let e = text(&o.stderr);
    assert!(
        e.contains("bad.json") && e.contains("lead.samples[3]") && e.contains("`t_s`"),
        "{e}"
    );
}

#[test]
fn import_sumo_then_check_and_plot() {
    let fx = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("tests/fixtures/sumo");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("lead00.json.gz");
    let o = ecodrive(&[
        "scenario",
        "import-sumo",
        "--net",
        fx.join("mini.net.xml").to_str().unwrap(),
        "--fcd",
        fx.join("mini.fcd.xml.gz").to_str().unwrap(),
        "--tls",
        fx.join("mini.tls.xml").to_str().unwrap(),
        "--vehicle-id",
        "lead00",
        "--length",
        "4.8",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("2 signals"), "{}", text(&o.stderr));
    let o = ecodrive(&["scenario", "check", out.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
    let png = dir.path().join("p.png");
    let o = ecodrive(&[
        "scenario",
        "plot",
        out.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);

    // unknown vehicle: clear message, non-zero exit
    let o = ecodrive(&[
        "scenario",
        "import-sumo",
        "--net",
        fx.join("mini.net.xml").to_str().unwrap(),
        "--fcd",
        fx.join("mini.fcd.xml.gz").to_str().unwrap(),
        "--tls",
        fx.join("mini.tls.xml").to_str().unwrap(),
        "--id",
        "ghost",
    ]);
    assert!(!o.status.success());
    let e = text(&o.stderr);
    assert!(e.contains("ghost") && e.contains("not found"), "{e}");
}
