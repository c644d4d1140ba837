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

/// The drawing area of a figure: the whole in-memory RGB bitmap.
#[cfg(feature = "figures")]
pub type Canvas<'a> =
    plotters::drawing::DrawingArea<plotters::prelude::BitMapBackend<'a>, plotters::coord::Shift>;

/// Draw a figure of `size` = (width, height) pixels with `draw` on an
/// in-memory RGB bitmap, then write it as a PNG at `path` through a
/// temporary file beside it (see [`crate::io::write_atomic`]): an
/// interrupted run never leaves a half-written PNG, and a failed drawing
/// writes nothing.
///
/// The PNG is 8-bit RGB, encoded by the `png` crate with fast compression
/// and adaptive filtering (the settings of the `image` crate's encoder).
///
/// ```
/// use ecodrive::report::{render_png, PlotError};
/// use plotters::prelude::*;
///
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("square.png");
/// render_png(&path, (120, 80), |root| {
///     let err = |e: &dyn std::fmt::Display| PlotError::new(&path, e);
///     root.fill(&WHITE).map_err(|e| err(&e))?;
///     root.draw(&Rectangle::new([(20, 20), (60, 60)], BLUE.filled()))
///         .map_err(|e| err(&e))
/// })?;
/// assert!(std::fs::metadata(&path)?.len() > 0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[cfg(feature = "figures")]
pub fn render_png(
    path: &std::path::Path,
    (width, height): (u32, u32),
    draw: impl FnOnce(Canvas<'_>) -> Result<(), PlotError>,
) -> Result<(), PlotError> {
    use plotters::prelude::{BitMapBackend, IntoDrawingArea};
    let mut rgb = vec![0u8; 3 * width as usize * height as usize];
    draw(BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area())?;
    let png = encode_png(&rgb, (width, height)).map_err(|e| PlotError::new(path, e))?;
    crate::io::write_atomic(path, png).map_err(|e| PlotError::new(path, e))
}

/// PNG bytes of an 8-bit RGB bitmap of `width`×`height` pixels, row-major.
#[cfg(feature = "figures")]
fn encode_png(rgb: &[u8], (width, height): (u32, u32)) -> Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    encoder.set_filter(png::FilterType::Sub);
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(rgb)?;
    writer.finish()?;
    Ok(out)
}

#[cfg(all(test, feature = "figures"))]
mod tests {
    use plotters::prelude::*;

    /// The embedded font draws text, and `render_png` writes a PNG of the
    /// requested size holding what was drawn (decoded back here).
    #[test]
    fn embedded_font_renders_text_into_a_png() {
        super::init_fonts();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.png");
        super::render_png(&path, (200, 100), |root| {
            root.fill(&WHITE).unwrap();
            root.draw_text(
                "ecodrive",
                &("sans-serif", 20).into_font().color(&BLACK),
                (10, 10),
            )
            .unwrap();
            Ok(())
        })
        .unwrap();
        let decoder = png::Decoder::new(std::fs::File::open(&path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut rgb = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut rgb).unwrap();
        assert_eq!((info.width, info.height), (200, 100));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        let pixel = |x: usize, y: usize| &rgb[3 * (y * 200 + x)..3 * (y * 200 + x) + 3];
        // Background white, far from the text; glyph pixels dark near it.
        assert_eq!(pixel(190, 90), [255, 255, 255]);
        let dark = (10..100)
            .flat_map(|x| (10..35).map(move |y| (x, y)))
            .filter(|&(x, y)| pixel(x, y).iter().all(|&c| c < 100))
            .count();
        assert!(dark > 50, "{dark} dark pixels where the text is");
        // Nothing is left beside the figure but the figure itself.
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1);
    }

    /// A drawing that fails writes nothing at the figure's path.
    #[test]
    fn failed_drawing_writes_no_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.png");
        let r = super::render_png(&path, (20, 10), |_| {
            Err(super::PlotError::new(&path, "refused"))
        });
        assert!(r.is_err());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
