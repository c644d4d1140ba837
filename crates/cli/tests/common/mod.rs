//! Helpers of the hardening tests: run the built binary, check that a bad
//! input fails with a usage/input error (exit code 2) whose message names
//! what it must name, and never panics.
#![allow(dead_code)] // each test file uses a subset

use std::path::Path;
use std::process::{Command, Output};

/// Run `ecodrive` with `args` in directory `dir`.
pub fn ecodrive_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ecodrive"))
        .args(args)
        .current_dir(dir)
        .env("RUST_BACKTRACE", "0")
        .output()
        .expect("run ecodrive")
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Assert that `ecodrive args` (in `dir`) exits with `code`, does not
/// panic, and its standard error contains every one of `needles`;
/// returns standard error.
pub fn fails_with(dir: &Path, args: &[&str], code: i32, needles: &[&str]) -> String {
    let o = ecodrive_in(dir, args);
    let e = stderr(&o);
    assert!(
        !e.contains("panicked") && !e.contains("memory allocation"),
        "ecodrive {args:?} panicked or aborted:\n{e}"
    );
    assert_eq!(o.status.code(), Some(code), "ecodrive {args:?}:\n{e}");
    for n in needles {
        assert!(e.contains(n), "ecodrive {args:?}: `{n}` missing in\n{e}");
    }
    e
}

/// A fresh temporary directory.
pub fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

/// A path under the repository root (for `data/…`; this crate lives in
/// `crates/cli`).
pub fn repo(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}
