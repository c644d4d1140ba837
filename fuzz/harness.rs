//! One entry point per parser of ecodrive, shared by the `cargo fuzz`
//! targets (`fuzz/fuzz_targets/*.rs`) and the corpus replay test
//! (`tests/hardening_fuzz.rs`, run by `cargo test --release`). Each entry
//! point feeds arbitrary bytes to a parser and, when it accepts them, to
//! what consumes its result; returning normally (error or not) is a pass,
//! a panic or an abort is a finding.
#![allow(dead_code)] // each target uses one entry point

use ecodrive::study::sweep::{Grid, Manifest, Shard};
use std::path::{Path, PathBuf};

/// An entry point: arbitrary bytes in, nothing out.
pub type Entry = fn(&[u8]);

/// The parsers under fuzzing, by corpus directory name.
pub const TARGETS: &[(&str, Entry)] = &[
    ("vehicle_toml", vehicle_toml),
    ("motor_map", motor_map),
    ("scenario", scenario),
    ("sumo_net", sumo_net),
    ("sumo_fcd", sumo_fcd),
    ("sumo_tls", sumo_tls),
    ("ocp_json", ocp_json),
    ("speed_trace", speed_trace),
    ("sweep_grid", sweep_grid),
    ("sweep_manifest", sweep_manifest),
];

fn text(data: &[u8]) -> Option<String> {
    ecodrive::io::decode_text(data.to_vec()).ok()
}

/// A scratch file holding `data` (the SUMO readers stream from files).
fn scratch(name: &str, data: &[u8]) -> PathBuf {
    let p = std::env::temp_dir().join(format!(
        "ecodrive-fuzz-{}-{:?}-{name}",
        std::process::id(),
        std::thread::current().id()
    ));
    std::fs::write(&p, data).expect("write scratch file");
    p
}

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures/sumo")
        .join(name)
        .canonicalize()
        .unwrap_or_else(|_| {
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/fixtures/sumo")
                .join(name)
        })
}

/// A vehicle preset: parse, validate and, when its maps are built-in, build
/// the plant and fit the surrogates.
pub fn vehicle_toml(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(cfg) = ecodrive::config::VehicleConfig::from_toml_str(&t, Path::new("fuzz.toml")) else {
        return;
    };
    let builtin = |m: &str| ecodrive::maps::BUILTIN_MAPS.iter().any(|(n, _)| *n == m);
    if builtin(&cfg.motors.front.map) && builtin(&cfg.motors.rear.map) {
        if let Ok(p) = ecodrive::models::Plant::from_config(&cfg) {
            let _ = cfg.to_toml();
            if cfg.surrogate.samples_speed * cfg.surrogate.samples_torque <= 4000 {
                let _ = p
                    .drivetrain
                    .fit_surrogates(&cfg.surrogate, cfg.controller.v_max_mps);
            }
        }
    }
}

/// A `motor-map/1` document, then its envelope and losses queried.
pub fn motor_map(data: &[u8]) {
    let Some(t) = text(data) else { return };
    if let Ok(m) = ecodrive::maps::MotorMap::from_json(&t, Path::new("fuzz.json"), 0.6, 1.0) {
        for w in [0.0, 10.0, 300.0, 1e4] {
            let _ = m.envelope.max_at(w);
            let _ = m.envelope.min_at(w);
        }
    }
}

/// An `ecodrive-scenario/1` document (plain or gzip).
pub fn scenario(data: &[u8]) {
    if let Ok(sc) = ecodrive::scenario::format::from_bytes(data, "fuzz.json") {
        let _ = sc.duration_s();
        let _ = sc.lead_at(sc.duration_s() * 0.5);
        let _ = ecodrive::scenario::audit(&sc, &ecodrive::scenario::AuditLimits::default());
    }
}

fn import(net: &Path, fcd: &Path, tls: &Path) {
    let o = ecodrive::scenario::sumo::ImportOptions {
        lead_length_m: 4.8,
        ..Default::default()
    };
    let _ = ecodrive::scenario::sumo::import(net, fcd, tls, "lead00", &o);
}

/// A SUMO network, read alone and then used for the fixture's vehicle.
pub fn sumo_net(data: &[u8]) {
    let p = scratch("net.xml", data);
    if ecodrive::scenario::sumo::Network::read(&p).is_ok() {
        import(&p, &fixture("mini.fcd.xml.gz"), &fixture("mini.tls.xml"));
    }
    let _ = std::fs::remove_file(p);
}

/// A SUMO FCD output with the fixture's network and signals.
pub fn sumo_fcd(data: &[u8]) {
    let p = scratch("fcd.xml", data);
    import(&fixture("mini.net.xml"), &p, &fixture("mini.tls.xml"));
    let _ = std::fs::remove_file(p);
}

/// A SUMO traffic-light log with the fixture's network and FCD.
pub fn sumo_tls(data: &[u8]) {
    let p = scratch("tls.xml", data);
    import(&fixture("mini.net.xml"), &fixture("mini.fcd.xml.gz"), &p);
    let _ = std::fs::remove_file(p);
}

/// An `ecodrive-ocp/1` instance: parsed, evaluated on a zero trajectory and,
/// when small, solved on a short budget.
pub fn ocp_json(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(inst) = ecodrive::ocp::OcpInstance::from_json(&t) else {
        return;
    };
    let u = vec![[0.0; 3]; inst.n()];
    let _ = inst.rollout(&u);
    if inst.n() <= 40 {
        let o = ecodrive::ocp::SolveOptions {
            max_time_s: 0.2,
            ..Default::default()
        };
        let _ = ecodrive::ocp::solve_instance(&inst, &o, None);
    }
}

/// A `time_s,speed_mps` speed trace, resampled and turned into a scenario.
pub fn speed_trace(data: &[u8]) {
    let Some(t) = text(data) else { return };
    if let Ok(tr) = ecodrive::cycles::SpeedTrace::from_csv(&t, "fuzz", Path::new("fuzz.csv")) {
        let _ = tr.resample(0.1).map(|r| r.distance_m());
        let _ = ecodrive::scenario::Scenario::from_speed_trace("fuzz", &tr.time_s, &tr.speed_mps);
    }
}

/// A sweep grid (TOML): validated, sized and one shard listed.
pub fn sweep_grid(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(g) = toml::from_str::<Grid>(&t) else {
        return;
    };
    if g.validate().is_ok() {
        let _ = g.checked_len();
        // One run of the grid, and the whole grid when it is small.
        let one = Shard {
            index: 1,
            count: g.len().max(1),
        };
        let _ = g.shard_checked(one);
        if g.len() <= 10_000 {
            let _ = g.shard_checked(Shard::ALL);
        }
        let _ = g.spec(g.len().saturating_sub(1));
    }
}

/// A sweep manifest (`sweep.json`), then merged on its own.
pub fn sweep_manifest(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(m) = serde_json::from_str::<Manifest>(&t) else {
        return;
    };
    if m.grid.validate().is_ok() {
        let table = ecodrive::study::sweep::Table {
            columns: m.columns.clone(),
            types: m.types.clone(),
            rows: Vec::new(),
        };
        let _ = ecodrive::study::sweep::merge(&[(m, table)]);
    }
}
