//! Figures of a scenario (under construction).

use super::Scenario;
use crate::report::PlotError;
use std::path::Path;

/// Draw the scenario figure to `path` (PNG).
pub fn plot(_sc: &Scenario, path: &Path) -> Result<(), PlotError> {
    Err(PlotError::new(path, "not implemented yet"))
}
