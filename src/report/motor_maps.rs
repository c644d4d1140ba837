//! Efficiency-map figure of one motor: efficiency over (ω, T) as a colour
//! map, the motoring and regenerating envelopes, the reachable speed, and
//! optional operating points.

use super::{init_fonts, PlotError};
use crate::maps::MotorMap;
use plotters::prelude::*;
use std::path::Path;

/// Operating points to overlay: (label, colour, points (ω rad/s, T N·m)).
pub type PointSet<'a> = (&'a str, RGBColor, &'a [(f64, f64)]);

/// Colour of efficiency `e` on a perceptual ramp from `lo` (dark blue) to
/// `hi` (yellow).
fn ramp(e: f64, lo: f64, hi: f64) -> RGBColor {
    let stops = [
        (0.0, (48, 18, 59)),
        (0.2, (65, 105, 225)),
        (0.4, (33, 180, 200)),
        (0.6, (80, 210, 110)),
        (0.8, (200, 220, 50)),
        (1.0, (250, 190, 30)),
    ];
    let x = ((e - lo) / (hi - lo)).clamp(0.0, 1.0);
    for w in stops.windows(2) {
        let ((x0, c0), (x1, c1)) = (w[0], w[1]);
        if x <= x1 {
            let f = (x - x0) / (x1 - x0);
            let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
            return RGBColor(mix(c0.0, c1.0), mix(c0.1, c1.1), mix(c0.2, c1.2));
        }
    }
    RGBColor(250, 190, 30)
}

/// Draw the efficiency map of `map` to `path` (PNG, 1000×700 px).
/// `omega_reach` marks the highest motor speed the car reaches (n·v_max).
pub fn draw_efficiency_map(
    map: &MotorMap,
    title: &str,
    omega_reach: f64,
    points: &[PointSet<'_>],
    path: &Path,
) -> Result<(), PlotError> {
    init_fonts();
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    crate::report::render_png(path, (1000, 700), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (main, bar) = root.split_horizontally(880);
        let w_max = map.speed_max();
        let t_hi = map.envelope.t_max.iter().fold(0.0f64, |m, &t| m.max(t)) * 1.05;
        let t_lo = map.envelope.t_min.iter().fold(0.0f64, |m, &t| m.min(t)) * 1.05;
        let mut chart = ChartBuilder::on(&main)
            .caption(title, ("sans-serif", 24))
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..w_max, t_lo..t_hi)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("motor speed ω (rad/s)")
            .y_desc("torque T (N·m)   (negative = regeneration)")
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .disable_mesh()
            .draw()
            .map_err(|e| err(&e))?;
        let (lo, hi) = (0.6, 0.96);
        let (nx, ny) = (220usize, 180usize);
        let (dx, dy) = (w_max / nx as f64, (t_hi - t_lo) / ny as f64);
        let mut cells = Vec::with_capacity(nx * ny);
        for i in 0..nx {
            let w = (i as f64 + 0.5) * dx;
            for j in 0..ny {
                let t = t_lo + (j as f64 + 0.5) * dy;
                if !map.in_envelope(w, t) {
                    continue;
                }
                if let Some(e) = map.efficiency_at(w, t) {
                    let c = ramp(e, lo, hi);
                    cells.push(Rectangle::new(
                        [(w - 0.5 * dx, t - 0.5 * dy), (w + 0.5 * dx, t + 0.5 * dy)],
                        c.filled(),
                    ));
                }
            }
        }
        chart.draw_series(cells).map_err(|e| err(&e))?;
        let env = &map.envelope;
        chart
            .draw_series(LineSeries::new(
                env.omega.iter().zip(&env.t_max).map(|(&w, &t)| (w, t)),
                BLACK.stroke_width(3),
            ))
            .map_err(|e| err(&e))?
            .label("motoring envelope")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(3)));
        chart
            .draw_series(LineSeries::new(
                env.omega.iter().zip(&env.t_min).map(|(&w, &t)| (w, t)),
                RED.stroke_width(3),
            ))
            .map_err(|e| err(&e))?
            .label("regenerating envelope")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(3)));
        if omega_reach > 0.0 && omega_reach < w_max {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(omega_reach, t_lo), (omega_reach, t_hi)],
                    8,
                    5,
                    BLACK.stroke_width(2),
                ))
                .map_err(|e| err(&e))?
                .label(format!("n·v_max = {omega_reach:.0} rad/s"))
                .legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2))
                });
        }
        for (label, colour, pts) in points {
            let c = *colour;
            chart
                .draw_series(pts.iter().map(|&(w, t)| Circle::new((w, t), 2, c.filled())))
                .map_err(|e| err(&e))?
                .label(*label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(|e| err(&e))?;
        // Colour bar.
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(60)
            .margin_bottom(65)
            .margin_right(10)
            .y_label_area_size(60)
            .caption("η (-)", ("sans-serif", 18))
            .build_cartesian_2d(0.0..1.0, lo..hi)
            .map_err(|e| err(&e))?;
        cb.configure_mesh()
            .disable_x_mesh()
            .disable_x_axis()
            .disable_y_mesh()
            .y_labels(8)
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| err(&e))?;
        let steps = 100;
        cb.draw_series((0..steps).map(|k| {
            let a = lo + (hi - lo) * k as f64 / steps as f64;
            let b = lo + (hi - lo) * (k + 1) as f64 / steps as f64;
            Rectangle::new([(0.0, a), (1.0, b)], ramp(0.5 * (a + b), lo, hi).filled())
        }))
        .map_err(|e| err(&e))?;
        Ok(())
    })
}
