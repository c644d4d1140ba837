//! Corpus replay of the fuzz targets (issue #15, "fuzzing"): every file of
//! `fuzz/corpus/<target>/` (seeds and the inputs that once crashed) goes
//! through the target's entry point in `fuzz/harness.rs`, and so do
//! deterministic byte-level mutations of each (a stable-toolchain fuzz pass
//! that runs in CI; `tools/fuzz.sh` runs the libFuzzer targets with
//! `cargo +nightly fuzz`). A panic or abort fails the test.

#[path = "../fuzz/harness.rs"]
mod harness;

use rand::{Rng, SeedableRng};
use std::path::Path;

/// Mutations per corpus file.
const MUTATIONS: usize = 24;

fn corpus(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| {
            let p = e.unwrap().path();
            (p.display().to_string(), std::fs::read(&p).unwrap())
        })
        .collect();
    v.sort();
    v
}

/// A mutation of `data`: flip, insert, delete or duplicate a few bytes, or
/// splice in a token that parsers treat specially.
fn mutate(rng: &mut rand_chacha::ChaCha8Rng, data: &[u8]) -> Vec<u8> {
    const TOKENS: &[&[u8]] = &[
        b"NaN",
        b"-1",
        b"1e308",
        b"-0",
        b"\"",
        b",",
        b"\n",
        b"]",
        b"}",
        b"<",
        b"/>",
        b"1e-300",
        b"9999999999999999999",
        b"\xef\xbb\xbf",
        b"=",
        b"[[",
    ];
    let mut d = data.to_vec();
    for _ in 0..rng.gen_range(1..4) {
        let at = if d.is_empty() {
            0
        } else {
            rng.gen_range(0..d.len())
        };
        match rng.gen_range(0..5) {
            0 if !d.is_empty() => d[at] ^= 1 << rng.gen_range(0..8),
            1 => {
                let t = TOKENS[rng.gen_range(0..TOKENS.len())];
                d.splice(at..at, t.iter().copied());
            }
            2 if !d.is_empty() => {
                let end = (at + rng.gen_range(1..16)).min(d.len());
                d.drain(at..end);
            }
            3 if !d.is_empty() => {
                // overwrite a number-ish run with a token
                let end = (at + rng.gen_range(1..8)).min(d.len());
                let t = TOKENS[rng.gen_range(0..TOKENS.len())];
                d.splice(at..end, t.iter().copied());
            }
            _ => d.truncate(at),
        }
    }
    d
}

#[test]
fn every_corpus_input_and_its_mutations_run_without_panicking() {
    for (target, entry) in harness::TARGETS {
        let files = corpus(target);
        assert!(!files.is_empty(), "no corpus for {target}");
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
        for (name, data) in &files {
            entry(data);
            // Large seeds (SUMO logs) get fewer mutations: each one re-reads
            // the whole file.
            let n = if data.len() > 20_000 { 4 } else { MUTATIONS };
            for k in 0..n {
                let m = mutate(&mut rng, data);
                let r = std::panic::catch_unwind(|| entry(&m));
                if r.is_err() {
                    let out = std::env::temp_dir().join(format!("ecodrive-crash-{target}-{k}"));
                    let _ = std::fs::write(&out, &m);
                    panic!(
                        "{target}: mutation {k} of {name} panicked (input saved to {})",
                        out.display()
                    );
                }
            }
        }
    }
}
