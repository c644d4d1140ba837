//! The shipped scenario set: every built-in loads, passes the realism
//! audit, and the reference analogs are designated.

use ecodrive::scenario::{self, audit, AuditLimits};
use std::path::Path;

fn sumo_builtins() -> Vec<&'static str> {
    let cycles = scenario::cycle_names();
    scenario::builtin_names()
        .into_iter()
        .filter(|n| !cycles.contains(n))
        .collect()
}

#[test]
fn at_least_twenty_four_corridor_scenarios_ship() {
    let names = sumo_builtins();
    assert!(names.len() >= 24, "{names:?}");
}

#[test]
fn every_shipped_scenario_passes_check() {
    for name in sumo_builtins() {
        let sc = scenario::load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(sc.name, name);
        assert!((sc.dt_s() - 0.1).abs() < 1e-9, "{name}");
        assert!(!sc.signals.is_empty(), "{name} has no signals");
        assert_eq!(
            sc.metadata.sumo_version.as_deref(),
            Some("1.28.0"),
            "{name}"
        );
        let rep = audit(&sc, &AuditLimits::default());
        assert!(rep.passed, "{name}: {:?}", rep.failures);
        assert_eq!(rep.red_crossings, 0, "{name}");
        // every listed signal is actually crossed during the trip
        assert!(rep.crossings.iter().all(|c| c.time_s.is_some()), "{name}");
    }
}

#[test]
fn reference_analogs_are_designated_with_close_durations() {
    // the reference vehicles of docs/SPEC.md section 10
    let expected = [
        ("101", 163.4),
        ("9799", 293.7),
        ("10196", 363.9),
        ("11084", 303.9),
    ];
    assert_eq!(scenario::REFERENCE_ANALOGS.len(), expected.len());
    for ((id, name, dur), (eid, edur)) in scenario::REFERENCE_ANALOGS.into_iter().zip(expected) {
        assert_eq!((id, dur), (eid, edur));
        assert_eq!(name, format!("analog-{id}"));
        let sc = scenario::load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(sc.reference_analog.as_deref(), Some(id));
        let rel = (sc.duration_s() - dur).abs() / dur;
        assert!(rel < 0.06, "{name}: {} s vs {dur} s", sc.duration_s());
    }
    // no other scenario claims to be an analog
    let n = sumo_builtins()
        .into_iter()
        .filter(|n| scenario::load(n).unwrap().reference_analog.is_some())
        .count();
    assert_eq!(n, 4);
}

#[test]
fn manifest_lists_exactly_the_embedded_files() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/scenarios");
    let manifest = std::fs::read_to_string(dir.join("manifest.toml")).unwrap();
    let v: toml::Value = toml::from_str(&manifest).unwrap();
    let listed: Vec<String> = v["scenario"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap().to_string())
        .collect();
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| {
            let n = e.unwrap().file_name().to_string_lossy().into_owned();
            n.strip_suffix(".json.gz").map(str::to_string)
        })
        .collect();
    files.sort();
    let mut l = listed.clone();
    l.sort();
    assert_eq!(l, files);
    let mut embedded: Vec<String> = sumo_builtins().into_iter().map(String::from).collect();
    embedded.sort();
    assert_eq!(embedded, files);
    // the bundle stays small
    let total: u64 = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().metadata().unwrap().len())
        .sum();
    assert!(total < 4_000_000, "{total} bytes");
}

#[test]
fn drive_cycles_load_when_their_csv_exists() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/cycles");
    for name in scenario::cycle_names() {
        let res = scenario::load(name);
        if dir.join(format!("{name}.csv")).exists() {
            let sc = res.unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(sc.signals.is_empty());
            assert!((sc.dt_s() - 0.1).abs() < 1e-9);
            assert!(sc.duration_s() > 500.0, "{name}");
        } else {
            eprintln!("skipping {name}: data/cycles/{name}.csv not present");
            let msg = res.unwrap_err().to_string();
            assert!(msg.contains(&format!("{name}.csv")), "{msg}");
        }
    }
}

#[test]
#[cfg(feature = "figures")]
fn plot_writes_a_png() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("a.png");
    let sc = scenario::load("analog-101").unwrap();
    scenario::plot::plot(&sc, &p).unwrap();
    let bytes = std::fs::read(&p).unwrap();
    assert!(bytes.starts_with(&[0x89, b'P', b'N', b'G']));
    assert!(bytes.len() > 20_000);
}
