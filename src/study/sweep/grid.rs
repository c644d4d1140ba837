//! The sweep grid (scenarios × noise configurations × ambient temperatures ×
//! seeds), its expansion into numbered runs, and shards of it.

use super::{io_err, SweepError};
use crate::car::Car;
use crate::config::VehicleConfig;
use crate::mpc::noise::{run_seed, NoiseConfig};
use serde::{Deserialize, Serialize};
use std::path::Path;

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
