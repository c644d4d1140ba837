//! End-to-end: the SUMO pipeline regenerates the fixtures deterministically
//! and the importer reads them. Needs SUMO (the pinned `eclipse-sumo` wheel);
//! skipped, saying so, when it is not installed. Point
//! `ECODRIVE_SUMO_PYTHON` at a Python that has the wheel, or create
//! `.venv` in the repository as tools/sumo/README.md describes.

use ecodrive::scenario::sumo;
use std::path::{Path, PathBuf};
use std::process::Command;

fn sumo_python() -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let candidates = [
        std::env::var_os("ECODRIVE_SUMO_PYTHON").map(PathBuf::from),
        Some(root.join(".venv/bin/python")),
    ];
    candidates.into_iter().flatten().find(|p| {
        p.exists()
            && p.parent()
                .is_some_and(|d| d.join("sumo").exists() && d.join("netconvert").exists())
    })
}

#[test]
fn pipeline_end_to_end_reproduces_fixtures() {
    let Some(py) = sumo_python() else {
        eprintln!("SKIPPED pipeline_end_to_end_reproduces_fixtures: SUMO not installed (pip install eclipse-sumo==1.28.0 into .venv or set ECODRIVE_SUMO_PYTHON)");
        return;
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let tmp = tempfile::tempdir().unwrap();
    let work = tmp.path().join("work");
    let dest = tmp.path().join("fx");
    let out = Command::new(&py)
        .arg(root.join("tools/sumo/pipeline.py"))
        .args(["fixtures", "--work"])
        .arg(&work)
        .arg("--dest")
        .arg(&dest)
        .output()
        .expect("run pipeline");
    assert!(
        out.status.success(),
        "pipeline failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let opts = sumo::ImportOptions {
        lead_length_m: 4.8,
        ..Default::default()
    };
    let fresh = sumo::import(
        &dest.join("mini.net.xml"),
        &dest.join("mini.fcd.xml.gz"),
        &dest.join("mini.tls.xml"),
        "lead00",
        &opts,
    )
    .unwrap();
    let fx = root.join("tests/fixtures/sumo");
    let committed = sumo::import(
        &fx.join("mini.net.xml"),
        &fx.join("mini.fcd.xml.gz"),
        &fx.join("mini.tls.xml"),
        "lead00",
        &opts,
    )
    .unwrap();
    // same SUMO version and seed: the same trajectory and signal timeline
    assert_eq!(fresh.lead, committed.lead);
    assert_eq!(fresh.signals, committed.signals);
}
