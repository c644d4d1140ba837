//! Rendering of results: the markdown reports and, with the `figures`
//! feature, every figure and the shared plotting helpers (fonts, colours,
//! output paths).
//!
//! Every figure of ecodrive is a PNG drawn with `plotters` on a bitmap
//! backend. Text uses the DejaVu Sans font embedded in the binary
//! (`data/fonts/`, Bitstream Vera licence), so figures render identically on
//! any machine without system fonts.

#[cfg(feature = "figures")]
pub mod motor_maps;
pub mod reproduce;
#[cfg(feature = "figures")]
pub mod run_plots;
pub mod sweep;
pub mod thermal;

#[cfg(feature = "figures")]
use std::sync::Once;

#[cfg(feature = "figures")]
static FONT: &[u8] = include_bytes!("../../data/fonts/DejaVuSans.ttf");
#[cfg(feature = "figures")]
static INIT: Once = Once::new();

/// Register the embedded font as `sans-serif` for plotters. Idempotent; call
/// it before drawing any text.
#[cfg(feature = "figures")]
pub fn init_fonts() {
    INIT.call_once(|| {
        // The embedded font is a valid TTF; registration can only fail on a
        // malformed font, which a unit test rules out.
        let _ =
            plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, FONT);
    });
}

/// Error while drawing or writing a figure.
#[cfg(feature = "figures")]
#[derive(Debug, thiserror::Error)]
#[error("cannot draw figure {path}: {message}")]
pub struct PlotError {
    /// Output file of the figure.
    pub path: String,
    /// What went wrong (from the drawing backend).
    pub message: String,
}

#[cfg(feature = "figures")]
impl PlotError {
    /// Wrap any displayable backend error for the figure at `path`.
    pub fn new(path: &std::path::Path, err: impl std::fmt::Display) -> Self {
        Self {
            path: path.display().to_string(),
            message: err.to_string(),
        }
    }
}

/// Draw a figure with `draw` into a temporary file beside `path`, then
/// rename it to `path` (see [`crate::io::write_atomic_with`]): an
/// interrupted run never leaves a half-written PNG.
#[cfg(feature = "figures")]
pub fn atomic_figure(
    path: &std::path::Path,
    draw: impl FnOnce(&std::path::Path) -> Result<(), PlotError>,
) -> Result<(), PlotError> {
    crate::io::write_atomic_with(path, draw, |e| PlotError::new(path, e))
}

#[cfg(all(test, feature = "figures"))]
mod tests {
    use plotters::prelude::*;

    #[test]
    fn embedded_font_renders_text() {
        super::init_fonts();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.png");
        {
            let root = BitMapBackend::new(&path, (200, 100)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            root.draw_text(
                "ecodrive",
                &("sans-serif", 20).into_font().color(&BLACK),
                (10, 10),
            )
            .unwrap();
            root.present().unwrap();
        }
        assert!(std::fs::metadata(&path).unwrap().len() > 100);
    }
}
