//! Shared helpers of the co-simulation tests: they run the real SUMO.
//!
//! Without SUMO the tests skip with a loud message — except when the
//! environment variable `CI` is `true` (CI installs SUMO in `.ci/run`):
//! then a missing SUMO fails them.
#![allow(dead_code)]

use std::path::PathBuf;

/// The `sumo` binary, or `None` (after printing why) when the test must
/// skip. Panics under CI=true when SUMO is missing.
pub fn sumo() -> Option<PathBuf> {
    let explicit = std::env::var_os("ECODRIVE_SUMO_BINARY").map(PathBuf::from);
    match ecodrive::cosim::find_sumo(explicit.as_deref()) {
        Ok(p) => Some(p),
        Err(e) => {
            if std::env::var("CI").is_ok_and(|v| v == "true") {
                panic!("CI=true and SUMO is missing: {e}");
            }
            eprintln!("\n!!!!!!!! SKIPPING a SUMO co-simulation test: {e}\n");
            None
        }
    }
}

/// A file of the small test network (`tests/fixtures/cosim/`).
pub fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/cosim")
        .join(name)
}
