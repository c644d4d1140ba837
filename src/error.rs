//! Errors of the library's layers, combined into [`Error`].
//!
//! Each layer has its own `thiserror` enum carrying data (file, field, index,
//! what was expected); none of them is a pre-formatted string. Not
//! converging is a solver *status*, not an error.

pub use crate::config::ConfigError;
pub use crate::maps::MapError;
pub use crate::models::ModelError;

/// Any error of the ecodrive library.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Invalid vehicle or controller configuration.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// Invalid or unreadable motor map.
    #[error(transparent)]
    Map(#[from] MapError),
    /// A physical model was used outside its domain.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// Invalid or unreadable cell table.
    #[error(transparent)]
    Cell(#[from] crate::models::cell::CellError),
    /// Invalid or unreadable drive cycle / speed trace.
    #[error(transparent)]
    Cycle(#[from] crate::cycles::CycleError),
    /// Invalid or unreadable traffic scenario (also from the SUMO importer).
    #[error(transparent)]
    Scenario(#[from] crate::scenario::ScenarioError),
    /// Invalid prediction-noise configuration.
    #[error(transparent)]
    Noise(#[from] crate::mpc::noise::NoiseError),
    /// Invalid sweep grid, shard or table.
    #[error(transparent)]
    Sweep(#[from] crate::study::sweep::SweepError),
    /// Invalid OCP instance.
    #[error(transparent)]
    Instance(#[from] crate::ocp::instance::InstanceError),
    /// Unreadable OCP instance document.
    #[error(transparent)]
    OcpRead(#[from] crate::ocp::instance::OcpReadError),
}

/// A number as error messages print it: plain for ordinary magnitudes,
/// scientific (`1e308`, `1e-300`) for very large or very small ones so a
/// message never prints hundreds of digits.
pub fn show_f64(x: f64) -> String {
    let a = x.abs();
    if x != 0.0 && x.is_finite() && !(1e-4..1e9).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
