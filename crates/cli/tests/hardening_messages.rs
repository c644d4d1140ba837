//! Error messages: each cause once, gzip and a UTF-8 BOM accepted wherever
//! text is read, CSV errors with the right line, sweep merge naming the
//! shard folder and the column (issue #15, "messages").

mod common;
use common::{ecodrive_in, fails_with, repo, stderr, tmp};
use std::io::Write;
use std::path::Path;

fn gz(path: &Path, text: &str) {
    let f = std::fs::File::create(path).unwrap();
    let mut e = flate2::write::GzEncoder::new(f, flate2::Compression::fast());
    e.write_all(text.as_bytes()).unwrap();
    e.finish().unwrap();
}

#[test]
fn io_errors_are_not_repeated() {
    let d = tmp();
    let e = fails_with(
        d.path(),
        &["config", "--vehicle", "nope.toml"],
        2,
        &["nope.toml", "No such file"],
    );
    assert_eq!(e.matches("No such file").count(), 1, "{e}");
    let e = fails_with(
        d.path(),
        &[
            "sweep", "--sigma", "0.5", "--mu", "0", "--phase", "0", "--seeds", "1", "--grid",
            "g.toml",
        ],
        2,
        &["g.toml"],
    );
    assert!(e.matches("No such file").count() <= 1, "{e}");
}

#[test]
fn gzip_and_bom_are_accepted_for_every_text_input() {
    let d = tmp();
    let p = d.path();
    // Preset, gzip'd, with a BOM.
    gz(&p.join("v.toml"), "\u{feff}[vehicle]\nmass_kg = 2000.0\n");
    let o = ecodrive_in(p, &["config", "--vehicle", "v.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("mass_kg = 2000.0"));
    // Speed trace with a BOM, and gzip'd.
    std::fs::write(
        p.join("t.csv"),
        "\u{feff}time_s,speed_mps\n0,0\n1,2\n2,3\n3,1\n4,0\n",
    )
    .unwrap();
    let o = ecodrive_in(p, &["baseline", "--cycle", "t.csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    gz(
        &p.join("t2.csv"),
        "time_s,speed_mps\n0,0\n1,2\n2,3\n3,1\n4,0\n",
    );
    let o = ecodrive_in(p, &["baseline", "--cycle", "t2.csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // OCP instance, gzip'd with a BOM.
    let inst = std::fs::read_to_string(repo("data/ocp_instances/cruise_12.json")).unwrap();
    gz(&p.join("i.json"), &format!("\u{feff}{inst}"));
    let o = ecodrive_in(p, &["ocp", "solve", "i.json", "--out", "s.json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Motor map, gzip'd.
    let map = std::fs::read_to_string(repo("data/motors/MC_PM49.json")).unwrap();
    gz(&p.join("m.json"), &map);
    std::fs::write(p.join("w.toml"), "[motors.rear]\nmap = \"m.json\"\n").unwrap();
    let o = ecodrive_in(p, &["config", "--vehicle", "w.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Sweep grid with a BOM.
    std::fs::write(
        p.join("g.toml"),
        "\u{feff}scenarios = [\"udds\"]\nseeds = 1\n[[noise]]\nsigma_mps2 = 0.0\nmu_mps2 = 0.0\nphase_s = 0.0\n",
    )
    .unwrap();
    let o = ecodrive_in(p, &["sweep", "--grid", "g.toml", "--out", "sw", "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn binary_input_says_what_was_expected_once() {
    let d = tmp();
    std::fs::write(d.path().join("b.toml"), b"\x00\xff\xfe garbage").unwrap();
    let e = fails_with(
        d.path(),
        &["config", "--vehicle", "b.toml"],
        2,
        &["b.toml", "not UTF-8 text", "line 1"],
    );
    assert_eq!(e.matches("UTF-8").count(), 2, "{e}"); // "not UTF-8 … expected UTF-8"
}

#[test]
fn csv_errors_name_the_right_line_without_debug_output() {
    let d = tmp();
    let mut text = String::from("time_s,speed_mps\n");
    for k in 0..50 {
        text.push_str(&format!("{k},1\n"));
    }
    text.push_str("50.5,1\n"); // line 52
    std::fs::write(d.path().join("c.csv"), text).unwrap();
    let e = fails_with(
        d.path(),
        &["baseline", "--cycle", "c.csv"],
        2,
        &["c.csv", "line 52", "time_s", "constant step"],
    );
    assert!(!e.contains("line 0"), "{e}");
    std::fs::write(d.path().join("h.csv"), "t,v\n0,1\n1,1\n").unwrap();
    let e = fails_with(
        d.path(),
        &["baseline", "--cycle", "h.csv"],
        2,
        &["columns `t,v`", "time_s"],
    );
    assert!(!e.contains("StringRecord"), "{e}");
}

#[test]
fn sweep_merge_errors_name_the_shard_folder_and_column() {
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
    // A manifest whose column list was edited.
    let mp = d.path().join("s2/sweep.json");
    let mut m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&mp).unwrap()).unwrap();
    m["columns"][3] = serde_json::json!("renamed");
    std::fs::write(&mp, m.to_string()).unwrap();
    fails_with(
        d.path(),
        &["sweep", "merge", "s1", "s2", "--out", "m"],
        2,
        &["s2", "column 4", "renamed", "noise_kind"],
    );
    // A table cell that is not a number.
    let cp = d.path().join("s1/sweep.csv");
    let t = std::fs::read_to_string(&cp).unwrap();
    let mut lines: Vec<String> = t.lines().map(str::to_string).collect();
    let mut cells: Vec<String> = lines[1].split(',').map(str::to_string).collect();
    cells[0] = "x".into();
    lines[1] = cells.join(",");
    std::fs::write(&cp, lines.join("\n") + "\n").unwrap();
    fails_with(
        d.path(),
        &["sweep", "merge", "s1", "--out", "m2"],
        2,
        &["s1", "sweep.csv", "line 2", "run_index", "`x`"],
    );
}
