//! The co-simulation and its baseline (the same configuration and seed,
//! every car driven by SUMO) run side by side: two threads, each with its
//! own SUMO process. The two runs share nothing but the read-only vehicle
//! model, so each result is the one a run alone gives (tested).

use super::run::{run, CosimOptions, CosimResult};
use super::CosimError;

/// Run `control` (a co-simulation) and `baseline` (its SUMO-driven twin,
/// `control: false`) at once, each on its own thread and SUMO. `progress`
/// receives the simulation time (s) of each run: `(false, t)` for the
/// baseline, `(true, t)` for the co-simulation. Returns (baseline,
/// co-simulation).
pub fn run_with_baseline(
    vehicle: &crate::Car,
    control: &CosimOptions,
    baseline: &CosimOptions,
    progress: &(dyn Fn(bool, f64) + Sync),
) -> (
    Result<CosimResult, CosimError>,
    Result<CosimResult, CosimError>,
) {
    std::thread::scope(|s| {
        let base = s.spawn(|| run(vehicle, baseline, &|t| progress(false, t)));
        let res = run(vehicle, control, &|t| progress(true, t));
        let base = base.join().unwrap_or_else(|p| std::panic::resume_unwind(p));
        (base, res)
    })
}
