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
}
