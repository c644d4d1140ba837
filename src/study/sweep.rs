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

use super::Stats;
use crate::car::Car;
use crate::config::VehicleConfig;
use crate::mpc::noise::{predictor, run_seed, NoiseConfig, NoiseError};
use crate::scenario::Scenario;
use crate::sim::metrics::{summarize, Summary};
use crate::sim::{run, SimOptions};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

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

/// A sweep grid: scenarios × ambient temperatures × noise configurations ×
/// seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// Scenario names (built-in) or paths.
    pub scenarios: Vec<String>,
    /// Noise configurations.
    pub noise: Vec<NoiseConfig>,
    /// Seeds per (scenario, noise) pair.
    pub seeds: usize,
    /// Master seed.
    #[serde(default)]
    pub master_seed: u64,
    /// Ambient temperatures, °C (empty: the preset's
    /// `environment.ambient_temperature_c` only). A run at ambient T starts
    /// with the pack soaked at T unless the preset sets
    /// `battery.initial_temperature_c`. The seeds do not depend on T, so
    /// every temperature sees the same prediction noise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub ambient_temperature_c: Vec<f64>,
}

impl Grid {
    /// Read a grid from a TOML file (fields as in [`Grid`]; see
    /// `docs/UNCERTAINTY.md`).
    pub fn from_file(path: &Path) -> Result<Self, SweepError> {
        let text = crate::io::read_text(path).map_err(io_err(path))?;
        let g: Self = toml::from_str(&text).map_err(|e| SweepError::GridFile {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        g.validate()?;
        Ok(g)
    }

    /// Check the grid: at least one scenario, configuration and seed; valid
    /// noise; no duplicate scenario or configuration.
    pub fn validate(&self) -> Result<(), SweepError> {
        let bad = |field: &str, message: &str| {
            Err(SweepError::Grid {
                field: field.into(),
                message: message.into(),
            })
        };
        if self.scenarios.is_empty() {
            return bad("scenarios", "at least one scenario is needed");
        }
        if self.noise.is_empty() {
            return bad("noise", "at least one noise configuration is needed");
        }
        if self.seeds == 0 {
            return bad("seeds", "must be ≥ 1");
        }
        if self.checked_len().is_none() {
            return bad(
                "seeds",
                "scenarios × noise configurations × seeds does not fit in a 64-bit run index",
            );
        }
        for (index, n) in self.noise.iter().enumerate() {
            n.validate()
                .map_err(|source| SweepError::Noise { index, source })?;
        }
        for (i, s) in self.scenarios.iter().enumerate() {
            if self.scenarios[..i].contains(s) {
                return bad("scenarios", &format!("`{s}` is listed twice"));
            }
        }
        for (i, n) in self.noise.iter().enumerate() {
            if self.noise[..i].iter().any(|m| m.label() == n.label()) {
                return bad("noise", &format!("`{}` is listed twice", n.label()));
            }
        }
        for (i, &t) in self.ambient_temperature_c.iter().enumerate() {
            if !(t.is_finite() && (-40.0..=60.0).contains(&t)) {
                return bad(
                    &format!("ambient_temperature_c[{i}]"),
                    &format!("{t} is not a temperature in [-40, 60] °C"),
                );
            }
            if self.ambient_temperature_c[..i].contains(&t) {
                return bad("ambient_temperature_c", &format!("{t} is listed twice"));
            }
        }
        Ok(())
    }

    /// Check the grid against a preset: every ambient temperature must be
    /// one the preset's pack model accepts (within its cell table).
    pub fn validate_for(&self, cfg: &VehicleConfig) -> Result<(), SweepError> {
        self.validate()?;
        for (i, &t) in self.ambient_temperature_c.iter().enumerate() {
            let mut c = cfg.clone();
            c.environment.ambient_temperature_c = t;
            if let Err(e) = c.validate_thermal(Path::new("<preset>")) {
                return Err(SweepError::Grid {
                    field: format!("ambient_temperature_c[{i}]"),
                    message: e.to_string(),
                });
            }
        }
        Ok(())
    }

    fn ambients(&self) -> Vec<Option<f64>> {
        if self.ambient_temperature_c.is_empty() {
            vec![None]
        } else {
            self.ambient_temperature_c
                .iter()
                .map(|&t| Some(t))
                .collect()
        }
    }

    /// Total number of runs (the ideal configuration runs once per
    /// scenario: it draws nothing, so every seed would repeat it), or
    /// `None` when it does not fit in a `usize`.
    pub fn checked_len(&self) -> Option<usize> {
        self.scenarios
            .len()
            .checked_mul(self.ambient_temperature_c.len().max(1))?
            .checked_mul(self.block_len()?)
    }

    /// Total number of runs ([`Grid::checked_len`], saturating).
    pub fn len(&self) -> usize {
        self.checked_len().unwrap_or(usize::MAX)
    }

    /// Runs per scenario and ambient temperature.
    fn block_len(&self) -> Option<usize> {
        let ideal = self
            .noise
            .iter()
            .filter(|n| **n == NoiseConfig::IDEAL)
            .count();
        (self.noise.len() - ideal)
            .checked_mul(self.seeds)?
            .checked_add(ideal)
    }

    /// Whether the grid has no run.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Run number `index` of the grid (scenario, ambient temperature,
    /// noise, seed order; the ideal configuration with seed index 0 only),
    /// computed without listing the others; `None` past the end.
    pub fn spec(&self, index: usize) -> Option<RunSpec> {
        let block = self.block_len()?;
        if block == 0 || index >= self.checked_len()? {
            return None;
        }
        let ambients = self.ambients();
        let per_scenario = block * ambients.len();
        let sc = &self.scenarios[index / per_scenario];
        let ambient = ambients[(index % per_scenario) / block];
        let mut rest = index % block;
        for noise in &self.noise {
            let seeds = if *noise == NoiseConfig::IDEAL {
                1
            } else {
                self.seeds
            };
            if rest < seeds {
                return Some(RunSpec {
                    index,
                    scenario: sc.clone(),
                    noise: *noise,
                    seed_index: rest,
                    seed: run_seed(self.master_seed, sc, noise, rest),
                    ambient_temperature_c: ambient,
                });
            }
            rest -= seeds;
        }
        None
    }

    /// Number of runs in shard `shard`.
    pub fn shard_len(&self, shard: Shard) -> usize {
        let total = self.len();
        let first = shard.index - 1;
        if first >= total {
            0
        } else {
            (total - 1 - first) / shard.count + 1
        }
    }

    /// All runs, numbered 0.. in scenario, noise, seed order (the ideal
    /// configuration with seed index 0 only). Lists the whole grid: use
    /// [`Grid::shard_checked`] for grids that may be large.
    pub fn runs(&self) -> Vec<RunSpec> {
        (0..self.len()).map_while(|i| self.spec(i)).collect()
    }

    /// The runs of shard `shard` (see [`Shard`]), listed without listing
    /// the rest of the grid.
    pub fn shard(&self, shard: Shard) -> Vec<RunSpec> {
        (shard.index - 1..self.len())
            .step_by(shard.count)
            .map_while(|i| self.spec(i))
            .collect()
    }

    /// [`Grid::shard`], refused when the shard has more than
    /// [`MAX_SHARD_RUNS`](crate::limits::MAX_SHARD_RUNS) runs.
    pub fn shard_checked(&self, shard: Shard) -> Result<Vec<RunSpec>, SweepError> {
        use crate::limits::{exceeded, MAX_SHARD_RUNS};
        let n = self.shard_len(shard);
        if n > MAX_SHARD_RUNS {
            return Err(SweepError::Grid {
                field: "seeds".into(),
                message: format!(
                    "shard {}/{} of a grid of {} runs: {}; split the grid into more shards (--shard I/N) or use fewer seeds",
                    shard.index,
                    shard.count,
                    self.len(),
                    exceeded("runs in the shard", n, MAX_SHARD_RUNS, "MAX_SHARD_RUNS")
                ),
            });
        }
        Ok(self.shard(shard))
    }
}

/// Shard `index`/`count` (1-based) of a grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// 1-based shard index I.
    pub index: usize,
    /// Number of shards N.
    pub count: usize,
}

impl Shard {
    /// The whole grid.
    pub const ALL: Self = Self { index: 1, count: 1 };

    /// Parse `I/N` with 1 ≤ I ≤ N.
    pub fn parse(s: &str) -> Result<Self, SweepError> {
        let err = || SweepError::Shard(s.to_string());
        let (i, n) = s.split_once('/').ok_or_else(err)?;
        let index: usize = i.trim().parse().map_err(|_| err())?;
        let count: usize = n.trim().parse().map_err(|_| err())?;
        if index == 0 || count == 0 || index > count {
            return Err(err());
        }
        Ok(Self { index, count })
    }

    /// Whether run `run_index` belongs to this shard (`run_index mod N = I − 1`).
    pub fn contains(&self, run_index: usize) -> bool {
        run_index % self.count == self.index - 1
    }
}

/// One run of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSpec {
    /// Index in the full grid.
    pub index: usize,
    /// Scenario name.
    pub scenario: String,
    /// Noise configuration.
    pub noise: NoiseConfig,
    /// Seed index 0..seeds.
    pub seed_index: usize,
    /// The run's seed ([`run_seed`]).
    pub seed: u64,
    /// Ambient temperature of the run, °C (`None`: the preset's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ambient_temperature_c: Option<f64>,
}

impl RunSpec {
    /// The car of this run: `car` at the run's ambient temperature
    /// (`car` itself when the run has none). Fails when the temperature is
    /// outside what the car's pack model accepts ([`Grid::validate_for`]
    /// checks a whole grid up front).
    pub fn car(&self, car: &Car) -> Result<Car, crate::Error> {
        match self.ambient_temperature_c {
            Some(t) => car.at_ambient_temperature(t),
            None => Ok(car.clone()),
        }
    }
}

/// Options of a sweep.
#[derive(Clone)]
pub struct SweepOptions {
    /// Base options of every run (the predictor is replaced per run).
    pub sim: SimOptions,
    /// Remove the wall-time budgets (iteration budgets only) so that
    /// results do not depend on machine load. Default on.
    pub deterministic: bool,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            sim: SimOptions::default(),
            deterministic: true,
        }
    }
}

impl SweepOptions {
    /// The simulation options of one run.
    pub fn run_options(&self, cfg: &VehicleConfig, spec: &RunSpec) -> SimOptions {
        let mut o = self.sim.clone();
        if self.deterministic {
            o.mpc.solve.max_time_s = f64::INFINITY;
            o.mpc.solve.ipm.max_time_s = f64::INFINITY;
        }
        o.predictor = if spec.noise == NoiseConfig::IDEAL {
            None
        } else {
            Some(predictor(
                spec.noise,
                spec.seed,
                cfg.horizon_steps(),
                cfg.controller.dt_s,
            ))
        };
        o
    }
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct SweepRun {
    /// What was run.
    pub spec: RunSpec,
    /// Its metrics.
    pub summary: Summary,
    /// Updates whose (noisy) prediction made the hard gap infeasible.
    pub hard_gap_infeasible_updates: usize,
    /// Wall time of the run, s.
    pub wall_s: f64,
}

/// Run `specs` in parallel (rayon); `scenarios` maps every scenario name
/// of the specs to its scenario. Results come back in the order of `specs`;
/// `progress` is called once per finished run (from worker threads).
/// Specs whose scenario is missing from `scenarios` are skipped.
pub fn run_specs(
    car: &Car,
    scenarios: &BTreeMap<String, Arc<Scenario>>,
    specs: &[RunSpec],
    opts: &SweepOptions,
    progress: &(dyn Fn(&SweepRun) + Sync),
) -> Vec<SweepRun> {
    specs
        .par_iter()
        .filter_map(|spec| {
            let sc = scenarios.get(&spec.scenario)?;
            let t0 = Instant::now();
            // Grids are checked by `Grid::validate_for` before they run.
            let car = spec.car(car).ok()?;
            let car = &car;
            let o = opts.run_options(car.config(), spec);
            let result = run(car, sc, &o);
            let summary = summarize(car.config(), car.plant(), sc, &result);
            let r = SweepRun {
                spec: spec.clone(),
                hard_gap_infeasible_updates: result
                    .updates
                    .iter()
                    .filter(|u| u.hard_gap_infeasible)
                    .count(),
                summary,
                wall_s: t0.elapsed().as_secs_f64(),
            };
            progress(&r);
            Some(r)
        })
        .collect()
}

/// A typed table cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Unsigned integer.
    U(u64),
    /// Signed integer.
    I(i64),
    /// Float.
    F(f64),
    /// Boolean.
    B(bool),
    /// Text.
    S(String),
}

/// Column types of a [`Table`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ColumnType {
    /// u64.
    U64,
    /// i64.
    I64,
    /// f64.
    F64,
    /// bool.
    Bool,
    /// UTF-8 text.
    Str,
}

impl Cell {
    fn ty(&self) -> ColumnType {
        match self {
            Self::U(_) => ColumnType::U64,
            Self::I(_) => ColumnType::I64,
            Self::F(_) => ColumnType::F64,
            Self::B(_) => ColumnType::Bool,
            Self::S(_) => ColumnType::Str,
        }
    }

    /// The CSV text (floats in Rust's shortest round-trip form).
    pub fn to_text(&self) -> String {
        match self {
            Self::U(v) => v.to_string(),
            Self::I(v) => v.to_string(),
            Self::F(v) => v.to_string(),
            Self::B(v) => v.to_string(),
            Self::S(v) => v.clone(),
        }
    }

    fn parse(ty: ColumnType, s: &str) -> Option<Self> {
        Some(match ty {
            ColumnType::U64 => Self::U(s.parse().ok()?),
            ColumnType::I64 => Self::I(s.parse().ok()?),
            ColumnType::F64 => Self::F(s.parse().ok()?),
            ColumnType::Bool => Self::B(s.parse().ok()?),
            ColumnType::Str => Self::S(s.to_string()),
        })
    }

    /// The value as f64 (integers converted, booleans 0/1, text NaN).
    pub fn as_f64(&self) -> f64 {
        match self {
            Self::U(v) => *v as f64,
            Self::I(v) => *v as f64,
            Self::F(v) => *v,
            Self::B(v) => f64::from(u8::from(*v)),
            Self::S(_) => f64::NAN,
        }
    }
}

/// A sweep table: one row per run, typed columns.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// Column types.
    pub types: Vec<ColumnType>,
    /// Rows (same length as `columns`).
    pub rows: Vec<Vec<Cell>>,
}

/// The summary's fields in declaration order with their types.
fn summary_cells(s: &Summary) -> Vec<(String, Cell)> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let json = serde_json::to_value(s).unwrap_or_default();
    if w.serialize(s).is_err() {
        return Vec::new();
    }
    let Ok(data) = w.into_inner() else {
        return Vec::new();
    };
    let mut r = csv::Reader::from_reader(&data[..]);
    let Ok(headers) = r.headers().cloned() else {
        return Vec::new();
    };
    let Some(Ok(rec)) = r.records().next() else {
        return Vec::new();
    };
    headers
        .iter()
        .zip(rec.iter())
        .map(|(h, v)| {
            let cell = match json.get(h) {
                Some(serde_json::Value::Bool(b)) => Cell::B(*b),
                Some(serde_json::Value::Number(n)) if n.is_u64() => {
                    Cell::U(n.as_u64().unwrap_or_default())
                }
                Some(serde_json::Value::Number(n)) if n.is_i64() => {
                    Cell::I(n.as_i64().unwrap_or_default())
                }
                Some(serde_json::Value::String(s)) => Cell::S(s.clone()),
                // f64 (serde_json writes NaN/inf as null): the CSV text.
                _ => Cell::F(v.parse().unwrap_or(f64::NAN)),
            };
            (h.to_string(), cell)
        })
        .collect()
}

impl SweepRun {
    /// The row's (column, cell) pairs.
    pub fn cells(&self) -> Vec<(String, Cell)> {
        let s = &self.spec;
        let mut out = vec![
            ("run_index".to_string(), Cell::U(s.index as u64)),
            ("scenario".into(), Cell::S(s.scenario.clone())),
            ("noise".into(), Cell::S(s.noise.label())),
            ("noise_kind".into(), Cell::S(s.noise.kind().as_str().into())),
            ("sigma_mps2".into(), Cell::F(s.noise.sigma_mps2)),
            ("mu_mps2".into(), Cell::F(s.noise.mu_mps2)),
            ("phase_s".into(), Cell::F(s.noise.phase_s)),
            ("seed_index".into(), Cell::U(s.seed_index as u64)),
            ("seed".into(), Cell::U(s.seed)),
        ];
        out.extend(
            summary_cells(&self.summary)
                .into_iter()
                .filter(|(h, _)| h != "scenario"),
        );
        out.push((
            "hard_gap_infeasible_updates".into(),
            Cell::U(self.hard_gap_infeasible_updates as u64),
        ));
        out.push(("wall_s".into(), Cell::F(self.wall_s)));
        out
    }
}

impl Table {
    /// The table of finished runs (in the given order).
    pub fn from_runs(runs: &[SweepRun]) -> Self {
        let mut t = Self::default();
        for r in runs {
            let cells = r.cells();
            if t.columns.is_empty() {
                t.columns = cells.iter().map(|(h, _)| h.clone()).collect();
                t.types = cells.iter().map(|(_, c)| c.ty()).collect();
            }
            t.rows.push(cells.into_iter().map(|(_, c)| c).collect());
        }
        t
    }

    /// Index of column `name`.
    pub fn col(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// Column `name` as f64 values (empty when missing).
    pub fn f64s(&self, name: &str) -> Vec<f64> {
        self.col(name)
            .map(|i| self.rows.iter().map(|r| r[i].as_f64()).collect())
            .unwrap_or_default()
    }

    /// The same table without the [`TIMING_COLUMNS`] (for identity checks).
    pub fn without_timing(&self) -> Self {
        let keep: Vec<usize> = (0..self.columns.len())
            .filter(|&i| !TIMING_COLUMNS.contains(&self.columns[i].as_str()))
            .collect();
        Self {
            columns: keep.iter().map(|&i| self.columns[i].clone()).collect(),
            types: keep.iter().map(|&i| self.types[i]).collect(),
            rows: self
                .rows
                .iter()
                .map(|r| keep.iter().map(|&i| r[i].clone()).collect())
                .collect(),
        }
    }

    /// Write as CSV (header row, floats in shortest round-trip form).
    pub fn write_csv(&self, path: &Path) -> Result<(), SweepError> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(&self.columns)
            .map_err(|e| csv_err(path, e))?;
        for r in &self.rows {
            w.write_record(r.iter().map(Cell::to_text))
                .map_err(|e| csv_err(path, e))?;
        }
        let bytes = w.into_inner().map_err(|e| SweepError::Table {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        crate::io::write_atomic(path, bytes).map_err(io_err(path))
    }

    /// Read a CSV written by [`Table::write_csv`] with the given column
    /// names and types (from the manifest).
    pub fn read_csv(
        path: &Path,
        columns: &[String],
        types: &[ColumnType],
    ) -> Result<Self, SweepError> {
        let bad = |message: String| SweepError::Table {
            path: path.to_path_buf(),
            message,
        };
        let text = crate::io::read_text(path).map_err(io_err(path))?;
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let headers: Vec<String> = r
            .headers()
            .map_err(|e| csv_err(path, e))?
            .iter()
            .map(str::to_string)
            .collect();
        if headers != columns {
            let i = (0..headers.len().max(columns.len()))
                .find(|&i| headers.get(i) != columns.get(i))
                .unwrap_or(0);
            return Err(bad(format!(
                "line 1: column {} is `{}`, the manifest says `{}` ({} columns here, {} in the manifest)",
                i + 1,
                headers.get(i).map_or("(none)", String::as_str),
                columns.get(i).map_or("(none)", String::as_str),
                headers.len(),
                columns.len()
            )));
        }
        let mut t = Self {
            columns: columns.to_vec(),
            types: types.to_vec(),
            rows: Vec::new(),
        };
        for (i, rec) in r.records().enumerate() {
            let rec = rec.map_err(|e| csv_err(path, e))?;
            let mut row = Vec::with_capacity(columns.len());
            for (j, (v, ty)) in rec.iter().zip(types).enumerate() {
                row.push(Cell::parse(*ty, v).ok_or_else(|| {
                    bad(format!(
                        "line {}, column `{}`: `{v}` is not a {}",
                        i + 2,
                        columns[j],
                        match ty {
                            ColumnType::U64 => "non-negative integer",
                            ColumnType::I64 => "integer",
                            ColumnType::F64 => "number",
                            ColumnType::Bool => "boolean (true/false)",
                            ColumnType::Str => "text",
                        }
                    ))
                })?);
            }
            if row.len() != columns.len() {
                return Err(bad(format!(
                    "line {}: {} fields, expected {}",
                    i + 2,
                    row.len(),
                    columns.len()
                )));
            }
            t.rows.push(row);
        }
        Ok(t)
    }

    /// Write as Parquet (one row group, uncompressed, every column
    /// required): u64 columns as INT64 with the unsigned 64-bit logical
    /// type, i64 as INT64, f64 as DOUBLE, bool as BOOLEAN, text as UTF-8
    /// BYTE_ARRAY. Arrow, pandas and polars read it with these types.
    pub fn write_parquet(&self, path: &Path) -> Result<(), SweepError> {
        use parquet::basic::{IntType, LogicalType, Repetition, Type as Physical};
        use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
        use parquet::file::properties::WriterProperties;
        use parquet::file::writer::SerializedFileWriter;
        use parquet::schema::types::Type;
        let perr = |e: parquet::errors::ParquetError| SweepError::Parquet {
            path: path.to_path_buf(),
            message: e.to_string(),
        };
        let fields = self
            .columns
            .iter()
            .zip(&self.types)
            .map(|(c, t)| {
                let (physical, logical) = match t {
                    ColumnType::U64 => (
                        Physical::INT64,
                        Some(LogicalType::Integer(IntType {
                            bit_width: 64,
                            is_signed: false,
                        })),
                    ),
                    ColumnType::I64 => (Physical::INT64, None),
                    ColumnType::F64 => (Physical::DOUBLE, None),
                    ColumnType::Bool => (Physical::BOOLEAN, None),
                    ColumnType::Str => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
                };
                Type::primitive_type_builder(c, physical)
                    .with_repetition(Repetition::REQUIRED)
                    .with_logical_type(logical)
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(perr)?;
        let schema = Type::group_type_builder("sweep")
            .with_fields(fields)
            .build()
            .map_err(perr)?;
        crate::io::write_atomic_with(
            path,
            |tmp| {
                let file = std::fs::File::create(tmp).map_err(io_err(path))?;
                let props = Arc::new(WriterProperties::builder().build());
                let mut writer =
                    SerializedFileWriter::new(file, Arc::new(schema), props).map_err(perr)?;
                let mut group = writer.next_row_group().map_err(perr)?;
                let mut j = 0;
                while let Some(mut col) = group.next_column().map_err(perr)? {
                    let cells = self.rows.iter().map(|r| &r[j]);
                    match self.types[j] {
                        ColumnType::U64 | ColumnType::I64 => {
                            let v: Vec<i64> = cells
                                .map(|c| match c {
                                    // the unsigned logical type reads the bits back as u64
                                    Cell::U(v) => *v as i64,
                                    Cell::I(v) => *v,
                                    _ => 0,
                                })
                                .collect();
                            col.typed::<Int64Type>().write_batch(&v, None, None)
                        }
                        ColumnType::F64 => {
                            let v: Vec<f64> = cells.map(Cell::as_f64).collect();
                            col.typed::<DoubleType>().write_batch(&v, None, None)
                        }
                        ColumnType::Bool => {
                            let v: Vec<bool> = cells.map(|c| matches!(c, Cell::B(true))).collect();
                            col.typed::<BoolType>().write_batch(&v, None, None)
                        }
                        ColumnType::Str => {
                            let v: Vec<ByteArray> = cells
                                .map(|c| match c {
                                    Cell::S(s) => ByteArray::from(s.as_str()),
                                    _ => ByteArray::from(""),
                                })
                                .collect();
                            col.typed::<ByteArrayType>().write_batch(&v, None, None)
                        }
                    }
                    .map_err(perr)?;
                    col.close().map_err(perr)?;
                    j += 1;
                }
                group.close().map_err(perr)?;
                writer.close().map_err(perr)?;
                Ok(())
            },
            io_err(path),
        )
    }
}

fn csv_err(path: &Path, e: csv::Error) -> SweepError {
    SweepError::Table {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// The manifest `sweep.json` written beside a (shard) table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Format tag, `ecodrive-sweep/1`.
    pub format: String,
    /// The full grid.
    pub grid: Grid,
    /// The shard this table holds (1/1 for a whole or merged table).
    pub shard: Shard,
    /// Whether wall-time budgets were off.
    pub deterministic: bool,
    /// Column names.
    pub columns: Vec<String>,
    /// Column types.
    pub types: Vec<ColumnType>,
    /// Run indices in the table.
    pub run_indices: Vec<usize>,
    /// Wall time of the sweep, s.
    pub wall_s: f64,
    /// Worker threads.
    pub threads: usize,
}

/// Format tag of [`Manifest`].
pub const MANIFEST_FORMAT: &str = "ecodrive-sweep/1";

/// File names inside a sweep output directory.
pub const CSV_NAME: &str = "sweep.csv";
/// Parquet table file name.
pub const PARQUET_NAME: &str = "sweep.parquet";
/// Manifest file name.
pub const MANIFEST_NAME: &str = "sweep.json";

/// Write `table` as `sweep.csv`, `sweep.parquet` and `sweep.json` in `dir`.
pub fn write_dir(dir: &Path, table: &Table, manifest: &Manifest) -> Result<(), SweepError> {
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    table.write_csv(&dir.join(CSV_NAME))?;
    table.write_parquet(&dir.join(PARQUET_NAME))?;
    let p = dir.join(MANIFEST_NAME);
    let text = serde_json::to_string_pretty(manifest).map_err(|e| SweepError::Table {
        path: p.clone(),
        message: e.to_string(),
    })?;
    crate::io::write_atomic(&p, text).map_err(io_err(&p))
}

/// Read the manifest and table of a sweep output directory.
pub fn read_dir(dir: &Path) -> Result<(Manifest, Table), SweepError> {
    let p = dir.join(MANIFEST_NAME);
    let text = crate::io::read_text(&p).map_err(io_err(&p))?;
    let m: Manifest = serde_json::from_str(&text).map_err(|e| SweepError::Table {
        path: p.clone(),
        message: e.to_string(),
    })?;
    if m.format != MANIFEST_FORMAT {
        return Err(SweepError::Table {
            path: p,
            message: format!("format `{}`, expected `{MANIFEST_FORMAT}`", m.format),
        });
    }
    let t = Table::read_csv(&dir.join(CSV_NAME), &m.columns, &m.types)?;
    Ok((m, t))
}

/// [`merge`] of shard directories: the same checks, but an error names the
/// shard directory and, for differing columns, the column.
pub fn merge_dirs(parts: &[(PathBuf, Manifest, Table)]) -> Result<(Manifest, Table), SweepError> {
    if let Some((d0, m0, _)) = parts.first() {
        for (d, m, _) in &parts[1..] {
            let name = |d: &Path, m: &Manifest| {
                format!(
                    "{} (shard {}/{})",
                    d.display(),
                    m.shard.index,
                    m.shard.count
                )
            };
            if m.grid != m0.grid {
                return Err(SweepError::Merge(format!(
                    "{} is of a different grid than {}",
                    name(d, m),
                    name(d0, m0)
                )));
            }
            if m.columns != m0.columns || m.types != m0.types {
                let i = (0..m.columns.len().max(m0.columns.len()))
                    .find(|&i| {
                        m.columns.get(i) != m0.columns.get(i) || m.types.get(i) != m0.types.get(i)
                    })
                    .unwrap_or(0);
                return Err(SweepError::Merge(format!(
                    "{} has column {} `{}` ({:?}) where {} has `{}` ({:?})",
                    name(d, m),
                    i + 1,
                    m.columns.get(i).map_or("(none)", String::as_str),
                    m.types.get(i),
                    name(d0, m0),
                    m0.columns.get(i).map_or("(none)", String::as_str),
                    m0.types.get(i),
                )));
            }
            if m.deterministic != m0.deterministic {
                return Err(SweepError::Merge(format!(
                    "{} differs from {} in `deterministic` (one was run with --timed)",
                    name(d, m),
                    name(d0, m0)
                )));
            }
        }
    }
    let plain: Vec<(Manifest, Table)> = parts
        .iter()
        .map(|(_, m, t)| (m.clone(), t.clone()))
        .collect();
    merge(&plain).map_err(|e| match e {
        SweepError::Merge(msg) => {
            let dirs: Vec<String> = parts
                .iter()
                .map(|(d, _, _)| d.display().to_string())
                .collect();
            SweepError::Merge(format!("{msg} (shards {})", dirs.join(", ")))
        }
        other => other,
    })
}

/// Merge shard tables of one grid into the table of the whole grid,
/// ordered by run index. Fails when the parts are of different grids or
/// columns, a run appears twice, or a run is missing.
pub fn merge(parts: &[(Manifest, Table)]) -> Result<(Manifest, Table), SweepError> {
    let Some((first, _)) = parts.first() else {
        return Err(SweepError::Merge("no shard given".into()));
    };
    let mut rows: Vec<(u64, Vec<Cell>)> = Vec::new();
    let mut wall = 0.0f64;
    for (m, t) in parts {
        if m.grid != first.grid {
            return Err(SweepError::Merge(format!(
                "shard {}/{} is of a different grid",
                m.shard.index, m.shard.count
            )));
        }
        if m.columns != first.columns || m.types != first.types {
            return Err(SweepError::Merge(format!(
                "shard {}/{} has different columns",
                m.shard.index, m.shard.count
            )));
        }
        if m.deterministic != first.deterministic {
            return Err(SweepError::Merge("shards differ in `deterministic`".into()));
        }
        let ri = t
            .col("run_index")
            .ok_or_else(|| SweepError::Merge("no run_index column".into()))?;
        wall = wall.max(m.wall_s);
        for r in &t.rows {
            let Cell::U(i) = r[ri] else {
                return Err(SweepError::Merge("run_index is not an integer".into()));
            };
            rows.push((i, r.clone()));
        }
    }
    rows.sort_by_key(|(i, _)| *i);
    for w in rows.windows(2) {
        if w[0].0 == w[1].0 {
            return Err(SweepError::Merge(format!("run {} appears twice", w[0].0)));
        }
    }
    let total = first.grid.len();
    if rows.len() != total {
        let have: std::collections::BTreeSet<u64> = rows.iter().map(|(i, _)| *i).collect();
        let missing: Vec<u64> = (0..total as u64)
            .filter(|i| !have.contains(i))
            .take(10)
            .collect();
        return Err(SweepError::Merge(format!(
            "{} of {total} runs present; missing e.g. {missing:?}",
            rows.len()
        )));
    }
    let table = Table {
        columns: first.columns.clone(),
        types: first.types.clone(),
        rows: rows.into_iter().map(|(_, r)| r).collect(),
    };
    let manifest = Manifest {
        shard: Shard::ALL,
        run_indices: (0..total).collect(),
        wall_s: wall,
        ..first.clone()
    };
    Ok((manifest, table))
}

/// Statistics of one (scenario, noise) group of a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupStats {
    /// Scenario.
    pub scenario: String,
    /// Noise label.
    pub noise: String,
    /// σ, m/s².
    pub sigma_mps2: f64,
    /// μ, m/s².
    pub mu_mps2: f64,
    /// P_s, s.
    pub phase_s: f64,
    /// R_SOC statistics, %.
    pub r_soc: Stats,
    /// Worst (smallest) minimum gap, m.
    pub min_gap_m: f64,
    /// Collisions, summed.
    pub collisions: u64,
    /// Red-light crossings, summed.
    pub red_crossings: u64,
    /// Updates with an infeasible hard gap, summed.
    pub hard_gap_infeasible_updates: u64,
    /// Fallbacks, summed.
    pub fallbacks: u64,
    /// Safety-layer interventions, summed.
    pub safety_interventions: u64,
    /// Mean over the runs of the share of moving time below a 1 s time
    /// headway, % (NaN for tables without the column).
    pub time_headway_below_1s_pct: f64,
    /// Steps whose speed the gap guard capped, summed.
    pub guard_steps: u64,
}

/// Safety totals over a whole table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SafetyTotals {
    /// Runs.
    pub runs: usize,
    /// Collisions.
    pub collisions: u64,
    /// Red-light crossings.
    pub red_crossings: u64,
    /// Worst minimum gap, m.
    pub min_gap_m: f64,
    /// Updates whose prediction made the hard gap infeasible.
    pub hard_gap_infeasible_updates: u64,
    /// MPC updates in all.
    pub updates: u64,
    /// Fallbacks (shifted plan or car-following law).
    pub fallbacks: u64,
    /// Fallbacks to the car-following law.
    pub fallbacks_car_following: u64,
    /// Safety-layer interventions (episodes).
    pub safety_interventions: u64,
    /// Safety-layer steps.
    pub safety_steps: u64,
    /// MPC updates skipped while the safety layer braked.
    pub updates_skipped_safety: u64,
    /// Steps whose speed the gap guard capped.
    pub guard_steps: u64,
    /// Mean over the runs of the share of moving time below a 1 s time
    /// headway, %.
    pub time_headway_below_1s_pct: f64,
}

impl Table {
    fn sum(&self, rows: &[usize], name: &str) -> u64 {
        let Some(c) = self.col(name) else { return 0 };
        rows.iter().map(|&i| self.rows[i][c].as_f64() as u64).sum()
    }

    fn min(&self, rows: &[usize], name: &str) -> f64 {
        let Some(c) = self.col(name) else {
            return f64::NAN;
        };
        rows.iter()
            .map(|&i| self.rows[i][c].as_f64())
            .fold(f64::INFINITY, f64::min)
    }

    fn mean(&self, rows: &[usize], name: &str) -> f64 {
        let Some(c) = self.col(name) else {
            return f64::NAN;
        };
        rows.iter().map(|&i| self.rows[i][c].as_f64()).sum::<f64>() / rows.len().max(1) as f64
    }

    fn text(&self, row: usize, name: &str) -> String {
        self.col(name)
            .map(|c| self.rows[row][c].to_text())
            .unwrap_or_default()
    }

    /// Per (scenario, ambient temperature, noise) statistics, groups in
    /// first-seen order.
    pub fn group_stats(&self) -> Vec<GroupStats> {
        let mut keys: Vec<(String, String)> = Vec::new();
        let mut members: Vec<Vec<usize>> = Vec::new();
        let temps: Vec<String> = (0..self.rows.len())
            .map(|i| self.text(i, "ambient_temperature_c"))
            .collect();
        let several_temps = temps.iter().any(|t| *t != temps[0]);
        for (i, temp) in temps.iter().enumerate() {
            let scenario = if several_temps {
                format!("{} @ {temp} °C", self.text(i, "scenario"))
            } else {
                self.text(i, "scenario")
            };
            let k = (scenario, self.text(i, "noise"));
            match keys.iter().position(|x| *x == k) {
                Some(j) => members[j].push(i),
                None => {
                    keys.push(k);
                    members.push(vec![i]);
                }
            }
        }
        let r_soc = self.f64s("r_soc_pct");
        let first = |rows: &[usize], name: &str| {
            self.col(name)
                .map_or(f64::NAN, |c| self.rows[rows[0]][c].as_f64())
        };
        keys.into_iter()
            .zip(members)
            .map(|((scenario, noise), rows)| GroupStats {
                scenario,
                noise,
                sigma_mps2: first(&rows, "sigma_mps2"),
                mu_mps2: first(&rows, "mu_mps2"),
                phase_s: first(&rows, "phase_s"),
                r_soc: Stats::of(&rows.iter().map(|&i| r_soc[i]).collect::<Vec<_>>()),
                min_gap_m: self.min(&rows, "min_gap_m"),
                collisions: self.sum(&rows, "collisions"),
                red_crossings: self.sum(&rows, "red_crossings"),
                hard_gap_infeasible_updates: self.sum(&rows, "hard_gap_infeasible_updates"),
                fallbacks: self.sum(&rows, "fallbacks"),
                safety_interventions: self.sum(&rows, "safety_interventions"),
                time_headway_below_1s_pct: self.mean(&rows, "time_headway_below_1s_pct"),
                guard_steps: self.sum(&rows, "guard_steps"),
            })
            .collect()
    }

    /// Safety totals over every row.
    pub fn safety_totals(&self) -> SafetyTotals {
        let all: Vec<usize> = (0..self.rows.len()).collect();
        SafetyTotals {
            runs: all.len(),
            collisions: self.sum(&all, "collisions"),
            red_crossings: self.sum(&all, "red_crossings"),
            min_gap_m: self.min(&all, "min_gap_m"),
            hard_gap_infeasible_updates: self.sum(&all, "hard_gap_infeasible_updates"),
            updates: self.sum(&all, "updates"),
            fallbacks: self.sum(&all, "fallbacks"),
            fallbacks_car_following: self.sum(&all, "fallbacks_car_following"),
            safety_interventions: self.sum(&all, "safety_interventions"),
            safety_steps: self.sum(&all, "safety_steps"),
            updates_skipped_safety: self.sum(&all, "updates_skipped_safety"),
            guard_steps: self.sum(&all, "guard_steps"),
            time_headway_below_1s_pct: self.mean(&all, "time_headway_below_1s_pct"),
        }
    }
}

/// File name of the journal of finished runs in a sweep output directory.
pub const JOURNAL_NAME: &str = "sweep.journal.jsonl";

/// Format tag of the journal's first line.
pub const JOURNAL_FORMAT: &str = "ecodrive-sweep-journal/1";

/// The journal of a sweep in progress: one JSON line per finished run,
/// appended (and flushed) as soon as the run ends, after a header line that
/// identifies the sweep (grid, shard, options, preset). A sweep killed at
/// any moment and started again with the same command reads it back and
/// runs only what is missing; a line cut by the kill is dropped (that run
/// is redone). The journal is removed once the tables are written.
pub struct Journal {
    path: PathBuf,
    file: std::sync::Mutex<std::fs::File>,
}

#[derive(Serialize, Deserialize)]
struct JournalHeader {
    format: String,
    key: String,
}

#[derive(Serialize, Deserialize)]
struct JournalRow {
    run_index: usize,
    cells: Vec<(String, ColumnType, String)>,
}

/// Rows of finished runs read back from a journal: `(run index, columns,
/// types, cells)`.
pub type JournalRows = Vec<(usize, Vec<String>, Vec<ColumnType>, Vec<Cell>)>;

impl Journal {
    /// Open the journal in `dir` for the sweep identified by `key` (any
    /// text that changes when the results would: grid, shard, options,
    /// preset). Returns the journal, positioned to append, and the runs it
    /// already holds; a journal of another sweep is discarded.
    pub fn open(dir: &Path, key: &str) -> Result<(Self, JournalRows), SweepError> {
        use std::io::Write as _;
        let path = dir.join(JOURNAL_NAME);
        let mut rows: JournalRows = Vec::new();
        let mut valid_len = 0usize;
        if let Ok(text) = std::fs::read_to_string(&path) {
            let mut lines = text.split_inclusive('\n');
            let header_ok = lines.next().is_some_and(|l| {
                l.ends_with('\n')
                    && serde_json::from_str::<JournalHeader>(l)
                        .is_ok_and(|h| h.format == JOURNAL_FORMAT && h.key == key)
            });
            if header_ok {
                valid_len = text.split_inclusive('\n').next().map_or(0, str::len);
                for l in lines {
                    // A line without its newline was cut by a kill.
                    let Some(row) = l
                        .strip_suffix('\n')
                        .and_then(|l| serde_json::from_str::<JournalRow>(l).ok())
                    else {
                        break;
                    };
                    let mut cells = Vec::with_capacity(row.cells.len());
                    for (_, ty, text) in &row.cells {
                        match Cell::parse(*ty, text) {
                            Some(c) => cells.push(c),
                            None => break,
                        }
                    }
                    if cells.len() != row.cells.len() {
                        break;
                    }
                    let (cols, types): (Vec<String>, Vec<ColumnType>) =
                        row.cells.into_iter().map(|(c, t, _)| (c, t)).unzip();
                    rows.push((row.run_index, cols, types, cells));
                    valid_len += l.len();
                }
            }
        }
        let io = io_err(&path);
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(io)?;
        if valid_len == 0 {
            rows.clear();
            file.set_len(0).map_err(io_err(&path))?;
            let h = serde_json::to_string(&JournalHeader {
                format: JOURNAL_FORMAT.into(),
                key: key.into(),
            })
            .unwrap_or_default();
            writeln!(file, "{h}").map_err(io_err(&path))?;
        } else {
            file.set_len(valid_len as u64).map_err(io_err(&path))?;
        }
        use std::io::Seek as _;
        file.seek(std::io::SeekFrom::End(0))
            .map_err(io_err(&path))?;
        file.flush().map_err(io_err(&path))?;
        Ok((
            Self {
                path,
                file: std::sync::Mutex::new(file),
            },
            rows,
        ))
    }

    /// Append a finished run (one line, written with a single `write`).
    pub fn record(&self, run: &SweepRun) -> Result<(), SweepError> {
        use std::io::Write as _;
        let row = JournalRow {
            run_index: run.spec.index,
            cells: run
                .cells()
                .into_iter()
                .map(|(c, cell)| (c, cell.ty(), cell.to_text()))
                .collect(),
        };
        let mut line = serde_json::to_string(&row).unwrap_or_default();
        line.push('\n');
        let mut f = self.file.lock().unwrap_or_else(|e| e.into_inner());
        f.write_all(line.as_bytes())
            .and_then(|()| f.flush())
            .map_err(io_err(&self.path))
    }

    /// Remove the journal (after the tables are written).
    pub fn remove(self) -> Result<(), SweepError> {
        let path = self.path.clone();
        drop(self.file);
        std::fs::remove_file(&path).map_err(io_err(&path))
    }
}

impl Table {
    /// The table of journal rows and newly finished runs, ordered by run
    /// index. Fails when their columns differ.
    pub fn from_journal_and_runs(old: JournalRows, runs: &[SweepRun]) -> Result<Self, SweepError> {
        let new = Self::from_runs(runs);
        let mut t = new.clone();
        t.rows.clear();
        let mut rows: Vec<(usize, Vec<Cell>)> =
            runs.iter().map(|r| r.spec.index).zip(new.rows).collect();
        for (i, cols, types, cells) in old {
            if t.columns.is_empty() {
                t.columns = cols.clone();
                t.types = types.clone();
            }
            if cols != t.columns || types != t.types {
                return Err(SweepError::Merge(format!(
                    "the journal's run {i} has other columns than this ecodrive writes; remove {JOURNAL_NAME} and run again"
                )));
            }
            rows.push((i, cells));
        }
        rows.sort_by_key(|(i, _)| *i);
        rows.dedup_by_key(|(i, _)| *i);
        t.rows = rows.into_iter().map(|(_, r)| r).collect();
        Ok(t)
    }
}

/// Markdown summary of a sweep table: per-group statistics and safety.
pub fn markdown(table: &Table, title: &str) -> String {
    use std::fmt::Write as _;
    let mut md = String::new();
    let _ = writeln!(md, "# {title}\n");
    let _ = writeln!(md, "| scenario | noise | σ m/s² | μ m/s² | P_s s | runs | R_SOC mean % | std | p5 | p95 | min gap m | below 1 s headway % | hard-gap infeasible updates | fallbacks | safety | guard steps | collisions | red |");
    let _ = writeln!(
        md,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for g in table.group_stats() {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {} | {} | {} | {} | {} | {} |",
            g.scenario, g.noise, g.sigma_mps2, g.mu_mps2, g.phase_s, g.r_soc.n, g.r_soc.mean, g.r_soc.std,
            g.r_soc.p5, g.r_soc.p95, g.min_gap_m, g.time_headway_below_1s_pct, g.hard_gap_infeasible_updates, g.fallbacks,
            g.safety_interventions, g.guard_steps, g.collisions, g.red_crossings
        );
    }
    md.push('\n');
    md.push_str(&safety_markdown(&table.safety_totals()));
    md
}

/// One paragraph on the safety totals.
pub fn safety_markdown(s: &SafetyTotals) -> String {
    format!(
        "Safety across all {} runs: {} collisions, {} red-light crossings, worst minimum gap {:.2} m; \
         {} of {} updates had a prediction that made the hard gap infeasible; {} fallbacks \
         ({} to the car-following law); {} safety-layer interventions ({} steps; {} scheduled \
         updates skipped while the brake held, their plans would not have been applied); \
         {} steps capped by the gap guard; {:.1} % of the moving time below a 1 s time headway \
         (mean over the runs).\n",
        s.runs,
        s.collisions,
        s.red_crossings,
        s.min_gap_m,
        s.hard_gap_infeasible_updates,
        s.updates,
        s.fallbacks,
        s.fallbacks_car_following,
        s.safety_interventions,
        s.safety_steps,
        s.updates_skipped_safety,
        s.guard_steps,
        s.time_headway_below_1s_pct
    )
}

/// The reference's noise configurations for its vehicle 11084 (SPEC §10)
/// with its single-draw R_SOC (%) where it reports one.
pub fn reference_noise_configs() -> Vec<(NoiseConfig, Option<f64>)> {
    let c = |sigma_mps2: f64, mu_mps2: f64, phase_s: f64| NoiseConfig {
        sigma_mps2,
        mu_mps2,
        phase_s,
    };
    vec![
        (c(0.20, 0.50, 0.0), None),
        (c(0.20, -0.50, 0.0), None),
        (c(0.75, 0.0, 0.0), Some(18.24)),
        (c(3.00, 0.0, 0.0), Some(1.58)),
        (c(0.0, 0.0, 3.0), Some(16.92)),
        (c(0.0, 0.0, 5.0), Some(14.59)),
        (c(0.5, 0.0, 3.0), Some(15.49)),
        (c(0.5, 0.25, 1.0), None),
    ]
}

/// The scenario of the reference's noise study (its vehicle 11084's analog).
pub const REFERENCE_NOISE_SCENARIO: &str = "analog-11084";
