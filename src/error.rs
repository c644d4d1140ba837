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
    /// Invalid or unreadable drive cycle / speed trace.
    #[error(transparent)]
    Cycle(#[from] crate::cycles::CycleError),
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
