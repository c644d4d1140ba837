//! Inputs that used to be accepted silently are errors naming the file, the
//! element/field and what was expected (issue #15, "silent acceptance").

mod common;
use common::{fails_with, repo, tmp};
use ecodrive::scenario::sumo;
use std::io::Read;
use std::path::{Path, PathBuf};

fn fx(name: &str) -> PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .join("tests/fixtures/sumo")
        .join(name)
}

fn read(p: &Path) -> String {
    let mut s = String::new();
    if p.extension().is_some_and(|e| e == "gz") {
        flate2::read::MultiGzDecoder::new(std::fs::File::open(p).unwrap())
            .read_to_string(&mut s)
            .unwrap();
    } else {
        s = std::fs::read_to_string(p).unwrap();
    }
    s
}

fn import(net: &Path, fcd: &Path, tls: &Path) -> String {
    let o = sumo::ImportOptions {
        lead_length_m: 4.8,
        ..Default::default()
    };
    sumo::import(net, fcd, tls, "lead00", &o)
        .unwrap_err()
        .to_string()
}

#[test]
fn tls_state_without_id_is_an_error() {
    let d = tmp();
    let t = read(&fx("mini.tls.xml")).replacen(" id=\"J1\"", "", 1);
    let tls = d.path().join("t.xml");
    std::fs::write(&tls, t).unwrap();
    let e = import(&fx("mini.net.xml"), &fx("mini.fcd.xml.gz"), &tls);
    assert!(
        e.contains("t.xml") && e.contains("<tlsState> #1") && e.contains("id"),
        "{e}"
    );
}

#[test]
fn negative_fcd_speed_is_an_error_and_rounding_is_zero() {
    let d = tmp();
    let f = read(&fx("mini.fcd.xml.gz"));
    let bad = f.replacen(
        "<vehicle id=\"lead00\" speed=\"19.7060\"",
        "<vehicle id=\"lead00\" speed=\"-3.5\"",
        1,
    );
    assert_ne!(bad, f);
    let fcd = d.path().join("f.xml");
    std::fs::write(&fcd, bad).unwrap();
    let e = import(&fx("mini.net.xml"), &fcd, &fx("mini.tls.xml"));
    assert!(
        e.contains("f.xml") && e.contains("lead00") && e.contains("speed") && e.contains("-3.5"),
        "{e}"
    );
    // −0.0001 m/s is SUMO's rounding of a standstill: accepted as 0.
    let ok = f.replacen(
        "<vehicle id=\"lead00\" speed=\"19.7060\"",
        "<vehicle id=\"lead00\" speed=\"-0.0001\"",
        1,
    );
    std::fs::write(&fcd, ok).unwrap();
    let o = sumo::ImportOptions {
        lead_length_m: 4.8,
        ..Default::default()
    };
    let sc = sumo::import(&fx("mini.net.xml"), &fcd, &fx("mini.tls.xml"), "lead00", &o).unwrap();
    assert!(sc.lead.iter().all(|s| s.v >= 0.0));
}

#[test]
fn unparsable_lane_shape_is_an_error() {
    let d = tmp();
    let n = read(&fx("mini.net.xml"));
    for (shape, needle) in [
        ("964.00,408.00,1.16 abc,408.00", "point 1 `abc,408.00`"),
        ("964.00,408.00,1.16", "at least 2 points"),
    ] {
        let bad = n.replacen(
            "shape=\"964.00,408.00,1.16 956.00,408.00,1.14\"",
            &format!("shape=\"{shape}\""),
            1,
        );
        assert_ne!(bad, n);
        let net = d.path().join("n.net.xml");
        std::fs::write(&net, bad).unwrap();
        let e = import(&net, &fx("mini.fcd.xml.gz"), &fx("mini.tls.xml"));
        assert!(
            e.contains("n.net.xml") && e.contains("shape") && e.contains(needle),
            "{e}"
        );
    }
}

#[test]
fn float_flags_are_validated() {
    let d = tmp();
    let p = d.path();
    for (args, needle) in [
        (
            vec![
                "scenario",
                "import-sumo",
                "--net",
                "n",
                "--fcd",
                "f",
                "--tls",
                "t",
                "--vehicle",
                "v",
                "--lookahead",
                "NaN",
            ],
            "--lookahead",
        ),
        (
            vec![
                "scenario",
                "import-sumo",
                "--net",
                "n",
                "--fcd",
                "f",
                "--tls",
                "t",
                "--vehicle",
                "v",
                "--length",
                "1e9",
            ],
            "--length",
        ),
        (
            vec!["scenario", "check", "udds", "--max-accel", "NaN"],
            "--max-accel",
        ),
        (
            vec!["scenario", "check", "udds", "--max-decel", "-1"],
            "--max-decel",
        ),
        (vec!["sweep", "--sigma", "inf"], "--sigma"),
        (vec!["sweep", "--phase", "-3"], "--phase"),
        (vec!["sweep", "--mu", "NaN"], "--mu"),
        (vec!["sweep", "--threads", "0"], "--threads"),
        (vec!["sweep", "--threads", "100000"], "--threads"),
    ] {
        fails_with(p, &args, 2, &[needle]);
    }
}

#[test]
fn ocp_solve_max_time_must_be_positive() {
    let d = tmp();
    let inst = repo("data/ocp_instances/cruise_12.json");
    for t in ["0", "-1", "NaN"] {
        fails_with(
            d.path(),
            &["ocp", "solve", &inst, "--max-time", t],
            2,
            &["--max-time", "expected a finite number"],
        );
    }
}

#[test]
fn unknown_fields_in_ocp_json_are_refused_with_their_path() {
    let text = std::fs::read_to_string(repo("data/ocp_instances/cruise_12.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["vehicle"]["masss"] = serde_json::json!(1.0);
    let e = ecodrive::ocp::OcpInstance::from_json(&v.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("masss") && e.contains("vehicle"), "{e}");
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["limits"]["v_max"][3] = serde_json::json!("fast");
    let e = ecodrive::ocp::OcpInstance::from_json(&v.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("limits.v_max[3]"), "{e}");
}

#[test]
fn export_ocp_beyond_the_runs_updates_is_an_error_naming_it() {
    let d = tmp();
    fails_with(
        d.path(),
        &[
            "run",
            "--scenario",
            "analog-11084",
            "--out",
            "o",
            "--no-figures",
            "--export-ocp",
            "3",
            "99999",
        ],
        2,
        &["--export-ocp 99999", "MPC updates"],
    );
    // The valid index was exported.
    let n = std::fs::read_dir(d.path().join("o"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("ocp_update0003")
        })
        .count();
    assert!(n >= 1);
}
