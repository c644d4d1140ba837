//! Monte Carlo sweeps: scenarios × noise configurations × seeds (SPEC §8).
//!
//! A [`Grid`] expands into numbered [`RunSpec`]s in a fixed order
//! (scenario-major, then noise configuration, then seed index). Each run's
//! seed is [`crate::mpc::noise::run_seed`] of the master seed, the scenario
//! name, the noise label and the seed index, so a run's result depends only
//! on its configuration and seed — never on the thread count, the order of
//! execution or the shard it ran in.
//!
//! **Timing independence.** The MPC normally has wall-time budgets
//! (`MpcOptions.solve.max_time_s`, the interior-point `max_time_s`); a
//! solve that hits one would make results depend on machine load. With
//! [`SweepOptions::deterministic`] (the default) both budgets are removed
//! and the solves are bounded by their iteration budgets only (interior
//! point `max_iter` per phase, `refine_rounds` and `max_single_flips`
//! rounds), which do not depend on timing.
//!
//! **Shards.** Shard `I/N` (1-based) holds the runs whose index `r`
//! satisfies `r mod N = I − 1` (round robin, so every shard gets a similar
//! mix of scenarios and configurations). [`merge`] concatenates shard tables
//! and orders them by run index, giving exactly the unsharded table.
//!
//! **Tables.** One row per run: the configuration (`run_index`, `scenario`,
//! `noise`, `noise_kind`, `sigma_mps2`, `mu_mps2`, `phase_s`, `seed_index`,
//! `seed`), every `summary.json` metric, `hard_gap_infeasible_updates` and
//! the run's wall time `wall_s`. The columns in [`TIMING_COLUMNS`] are wall
//! clock measurements and differ between otherwise identical runs.
//!
//! Submodules by concern: the [`Grid`], its [`RunSpec`]s and [`Shard`]s
//! (`grid.rs`); running them ([`run_specs`], `runs.rs`); the typed
//! [`Table`] with its CSV and Parquet I/O (`table.rs`); the [`Manifest`] of
//! an output directory and [`merge`] (`manifest.rs`); the resume
//! [`Journal`] (`journal.rs`); statistics ([`GroupStats`], [`SafetyTotals`],
//! `stats.rs`). The markdown of a sweep is rendered by
//! [`crate::report::sweep`].

mod grid;
mod journal;
mod manifest;
mod runs;
mod stats;
mod table;

pub use grid::{reference_noise_configs, Grid, RunSpec, Shard, REFERENCE_NOISE_SCENARIO};
pub use journal::{Journal, JournalRows, JOURNAL_FORMAT, JOURNAL_NAME};
pub use manifest::{
    merge, merge_dirs, read_dir, write_dir, Manifest, CSV_NAME, MANIFEST_FORMAT, MANIFEST_NAME,
    PARQUET_NAME,
};
pub use runs::{run_specs, SweepOptions, SweepRun};
pub use stats::{GroupStats, SafetyTotals};
pub use table::{Cell, ColumnType, Table};

use crate::mpc::noise::NoiseError;
use std::path::{Path, PathBuf};

/// Columns holding wall-clock times: non-deterministic, excluded from
/// identity checks.
pub const TIMING_COLUMNS: [&str; 5] = [
    "solve_time_mean_s",
    "solve_time_median_s",
    "solve_time_p95_s",
    "solve_time_max_s",
    "wall_s",
];

/// Errors of sweeps (grid files, tables, merging).
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// Reading or writing a file failed.
    #[error("{path}: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause (in the message, not chained).
        error: std::io::Error,
    },
    /// The grid file is not valid TOML for a grid.
    #[error("{path}: {message}")]
    GridFile {
        /// The file.
        path: PathBuf,
        /// The parser's message (names the field).
        message: String,
    },
    /// A grid field is invalid.
    #[error("grid field `{field}`: {message}")]
    Grid {
        /// Field name.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A noise configuration is invalid.
    #[error("grid field `noise[{index}]`: {source}")]
    Noise {
        /// Index in the grid's noise list.
        index: usize,
        /// The cause.
        source: NoiseError,
    },
    /// A shard specification `I/N` is invalid.
    #[error("shard `{0}`: expected I/N with 1 ≤ I ≤ N")]
    Shard(String),
    /// A CSV table or manifest is malformed.
    #[error("{path}: {message}")]
    Table {
        /// The file.
        path: PathBuf,
        /// What is wrong (row, column).
        message: String,
    },
    /// Shard outputs do not combine into one grid.
    #[error("merge: {0}")]
    Merge(String),
    /// Writing Parquet failed.
    #[error("{path}: parquet: {message}")]
    Parquet {
        /// The file.
        path: PathBuf,
        /// The cause.
        message: String,
    },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |error| SweepError::Io {
        path: path.to_path_buf(),
        error,
    }
}
