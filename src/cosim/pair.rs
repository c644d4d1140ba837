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
    let (base, res, _) = run_with_baseline_then(vehicle, control, baseline, progress, |_| ());
    (base, res)
}

/// [`run_with_baseline`], and `then` on the baseline's thread as soon as
/// the baseline has ended, while the co-simulation may still run (the
/// replays of its recorded trips, [`super::replay`], use the core the
/// baseline leaves free). Returns (baseline, co-simulation, what `then`
/// returned); `then` does not run when the inputs are refused before
/// either SUMO starts.
pub fn run_with_baseline_then<R: Send>(
    vehicle: &crate::Car,
    control: &CosimOptions,
    baseline: &CosimOptions,
    progress: &(dyn Fn(bool, f64) + Sync),
    then: impl FnOnce(&Result<CosimResult, CosimError>) -> R + Send,
) -> (
    Result<CosimResult, CosimError>,
    Result<CosimResult, CosimError>,
    Option<R>,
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
        return (not_run(checked(baseline)), not_run(checked(control)), None);
    }
    std::thread::scope(|s| {
        let base = s.spawn(|| {
            let base = run(vehicle, baseline, &|t| progress(false, t));
            let after = then(&base);
            (base, after)
        });
        let res = run(vehicle, control, &|t| progress(true, t));
        let (base, after) = base.join().unwrap_or_else(|p| std::panic::resume_unwind(p));
        (base, res, Some(after))
    })
}
