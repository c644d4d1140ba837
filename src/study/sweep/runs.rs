//! Running the runs of a grid (in parallel, deterministic per seed).

use super::grid::RunSpec;
use crate::car::Car;
use crate::config::VehicleConfig;
use crate::mpc::noise::{predictor, NoiseConfig};
use crate::scenario::Scenario;
use crate::sim::metrics::{summarize, Summary};
use crate::sim::{run, SimOptions};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::Instant;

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
