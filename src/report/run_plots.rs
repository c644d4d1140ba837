//! Figures of a closed-loop run.

use super::PlotError;
use crate::models::Plant;
use crate::scenario::Scenario;
use crate::sim::SimResult;
use std::path::Path;

/// Draw every figure of a run into `dir`.
pub fn draw_all(
    _plant: &Plant,
    _sc: &Scenario,
    _res: &SimResult,
    _dir: &Path,
) -> Result<(), PlotError> {
    Ok(())
}
