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
    // ecodrive's own check of the inputs first (a configuration without a
    // network names the file and the missing <net-file>), before either
    // SUMO starts and fails with its own, less helpful, message
    let checked = |o: &CosimOptions| o.inputs.net_file().map(|_| ());
    if checked(baseline).is_err() || checked(control).is_err() {
        let not_run = |r: Result<(), CosimError>| match r {
            Err(e) => Err(e),
            Ok(()) => Err(CosimError::Input {
                file: "the SUMO inputs".into(),
                message: "not run: the other run's inputs are not usable".into(),
            }),
        };
        return (not_run(checked(baseline)), not_run(checked(control)));
    }
    std::thread::scope(|s| {
        let base = s.spawn(|| run(vehicle, baseline, &|t| progress(false, t)));
        let res = run(vehicle, control, &|t| progress(true, t));
        let base = base.join().unwrap_or_else(|p| std::panic::resume_unwind(p));
        (base, res)
    })
}
