//! Batches of closed-loop runs: the reproduction of the reference's
//! benefit table and the distribution over the shipped scenario set, and
//! Monte Carlo sweeps under prediction noise ([`sweep`]).
//!
//! Runs are independent and executed in parallel (rayon); every run's
//! result depends only on its scenario and configuration, and results are
//! returned in input order, whatever the thread count.

use crate::car::Car;
use crate::scenario::Scenario;
use crate::sim::metrics::{summarize, Summary};
use crate::sim::{run, SimOptions, SimResult};
use rayon::prelude::*;

pub mod sweep;

/// The reference's results (SPEC §10): vehicle, R_SOC %, R_m %, average
/// solve time s, period s.
pub const REFERENCE: [(&str, f64, f64, f64, f64); 4] = [
    ("101", 12.80, 3.92, 0.863, 163.4),
    ("9799", 24.52, 4.40, 0.917, 293.7),
    ("10196", 13.54, 3.16, 0.962, 363.9),
    ("11084", 18.65, 3.54, 0.837, 303.9),
];

/// One finished run.
pub struct RunOutcome {
    /// The scenario.
    pub scenario: Scenario,
    /// Full result (time series, updates).
    pub result: SimResult,
    /// Metrics.
    pub summary: Summary,
}

/// Run every scenario in parallel; `progress` is called once per finished
/// run (from worker threads).
pub fn run_all(
    car: &Car,
    scenarios: Vec<Scenario>,
    opts: &SimOptions,
    progress: &(dyn Fn(&Summary) + Sync),
) -> Vec<RunOutcome> {
    scenarios
        .into_par_iter()
        .map(|sc| {
            let result = run(car, &sc, opts);
            let summary = summarize(car.config(), car.plant(), &sc, &result);
            progress(&summary);
            RunOutcome {
                scenario: sc,
                result,
                summary,
            }
        })
        .collect()
}

/// Mean, standard deviation, min, 5th, 50th and 95th percentile, max.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Stats {
    /// Sample count.
    pub n: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub std: f64,
    /// Minimum.
    pub min: f64,
    /// 5th percentile (nearest rank).
    pub p5: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile (nearest rank).
    pub p95: f64,
    /// Maximum.
    pub max: f64,
}

impl Stats {
    /// Statistics of `xs` (NaN-free).
    pub fn of(xs: &[f64]) -> Self {
        let mut v: Vec<f64> = xs.iter().copied().filter(|x| x.is_finite()).collect();
        v.sort_by(f64::total_cmp);
        let n = v.len();
        if n == 0 {
            return Self {
                n: 0,
                mean: f64::NAN,
                std: f64::NAN,
                min: f64::NAN,
                p5: f64::NAN,
                p50: f64::NAN,
                p95: f64::NAN,
                max: f64::NAN,
            };
        }
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = if n > 1 {
            v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64
        } else {
            0.0
        };
        let q = |p: f64| v[((n - 1) as f64 * p).round() as usize];
        Self {
            n,
            mean,
            std: var.sqrt(),
            min: v[0],
            p5: q(0.05),
            p50: q(0.5),
            p95: q(0.95),
            max: v[n - 1],
        }
    }
}
