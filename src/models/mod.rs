//! Physical models: longitudinal vehicle dynamics, battery, the dual-motor
//! drivetrain with its torque-split rules, and the plant step.

pub mod battery;
pub mod cell;
pub mod drivetrain;
pub mod plant;
pub mod vehicle;

pub use battery::Battery;
pub use drivetrain::{Drivetrain, Split};
pub use plant::{BatteryStep, Plant, PlantInput, PlantState, PlantStep};
pub use vehicle::Vehicle;

/// A physical model was used outside its domain.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The battery cannot deliver the requested power (the Rint square root
    /// would be negative).
    #[error(
        "battery power {power_w:.0} W exceeds the deliverable maximum {max_w:.0} W (U_oc²/(4·R_b))"
    )]
    BatteryPower {
        /// Requested terminal power, W.
        power_w: f64,
        /// Rint maximum U_oc²/(4·R_b), W.
        max_w: f64,
    },
    /// A speed trace has an invalid sample.
    #[error("speed trace {name}: sample {index} (t = {time_s} s): {message}")]
    Trace {
        /// Trace name or file.
        name: String,
        /// Sample index.
        index: usize,
        /// Time of the sample, s.
        time_s: f64,
        /// What is wrong.
        message: String,
    },
}
