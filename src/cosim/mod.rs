//! Live co-simulation in SUMO: ecodrive's MPC and plant drive vehicles of
//! a running SUMO simulation over TraCI (docs/COSIM.md).
//!
//! - [`traci`] — a small TraCI client (framing, typed commands, batches);
//! - [`sumo`] — finding, starting and stopping the `sumo` binary;
//! - [`signals`] — signal windows from a traffic light's program
//!   (fixed-time exact, actuated predicted);
//! - [`predict`] — predictors of the lead over the horizon (oracle,
//!   constant speed, constant acceleration, car-following model);
//! - [`run`] — the co-simulation loop (controlled cars on ecodrive's plant,
//!   everything else on SUMO's models) and its records;
//! - [`pair`] — the co-simulation and its baseline run side by side;
//! - [`replay`] — the reference's protocol on the baseline run: a
//!   controlled car's own SUMO trip as the lead of a closed loop;
//! - [`state`] — repair of SUMO's saved state before the oracle loads it;
//! - [`metrics`] — per-vehicle and fleet metrics against the baseline run;
//! - [`plots`] — the time–space diagram and energy against penetration;
//! - [`lanes`] — room for the lane changes a route needs (controlled cars
//!   drop back where SUMO's lane-change model is blocked);
//! - [`yielding`] — right of way for controlled cars (SUMO's speed mode in
//!   yield zones, when SUMO held a car).

pub mod lanes;
pub mod metrics;
pub mod pair;
#[cfg(feature = "figures")]
pub mod plots;
pub mod predict;
pub mod replay;
pub mod run;
pub mod signals;
pub mod state;
pub mod sumo;
pub mod traci;
pub mod yielding;

pub use pair::{run_with_baseline, run_with_baseline_then};
pub use predict::PredictorKind;
pub use run::{run, CosimOptions, CosimResult};
pub use sumo::{find_sumo, SumoInputs};

/// An error of the co-simulation.
#[derive(Debug, thiserror::Error)]
pub enum CosimError {
    /// No `sumo` binary was found.
    #[error("SUMO not found (tried {tried}): {hint}")]
    SumoNotFound {
        /// Where it was looked for.
        tried: String,
        /// What to install.
        hint: String,
    },
    /// SUMO did not start or did not accept the TraCI connection.
    #[error("SUMO ({binary}) did not start: {message}")]
    SumoStart {
        /// Binary.
        binary: String,
        /// What happened (SUMO's own messages included).
        message: String,
    },
    /// SUMO failed or stopped answering during the run.
    #[error("SUMO failed during the run at simulation time {t_s} s: {message}")]
    SumoRun {
        /// Simulation time, s.
        t_s: f64,
        /// The TraCI error and SUMO's last log lines.
        message: String,
    },
    /// A TraCI command failed.
    #[error("TraCI at simulation time {t_s} s: {source}")]
    Traci {
        /// Simulation time, s.
        t_s: f64,
        /// The TraCI error.
        source: traci::TraciError,
    },
    /// A bad input file or option.
    #[error("{file}: {message}")]
    Input {
        /// File or option concerned.
        file: String,
        /// What is wrong and what was expected.
        message: String,
    },
    /// The vehicle model could not be built.
    #[error(transparent)]
    Model(#[from] crate::Error),
}
