//! Scenario figure: the time–space diagram of the lead vehicle with the
//! signal state drawn as coloured bars at each stop line, and the speed
//! profile with the speed limit at the lead's position.

use super::Scenario;
use crate::report::{init_fonts, PlotError};
use plotters::prelude::*;
use std::path::Path;

use crate::report::run_plots::LEAD;

/// Draw the scenario figure (1400 × 1000 px PNG) to `path`.
pub fn plot(sc: &Scenario, path: &Path) -> Result<(), PlotError> {
    init_fonts();
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    crate::report::render_png(path, (1400, 1000), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (title, body) = root.split_vertically(60);
        let analog = sc
            .reference_analog
            .as_ref()
            .map(|r| format!(" — analog of reference vehicle {r}"))
            .unwrap_or_default();
        title
            .draw_text(
                &format!("Scenario {}{}", sc.name, analog),
                &("sans-serif", 28).into_font().color(&BLACK),
                (20, 8),
            )
            .map_err(|e| err(&e))?;
        title
            .draw_text(
                &format!(
                    "{:.1} s, {:.0} m, {} signals, {} stops; source: {}{}",
                    sc.duration_s(),
                    sc.distance_m(),
                    sc.signals.len(),
                    sc.stops(),
                    sc.metadata.source,
                    sc.metadata
                        .vehicle_id
                        .as_ref()
                        .map(|v| format!(" (vehicle {v})"))
                        .unwrap_or_default()
                ),
                &("sans-serif", 18).into_font().color(&RGBColor(80, 80, 80)),
                (20, 38),
            )
            .map_err(|e| err(&e))?;
        let (top, bottom) = body.split_vertically(620);

        let t_max = sc.duration_s().max(1.0);
        let d0 = sc.lead.first().map_or(0.0, |s| s.d);
        let d1 = sc.lead.last().map_or(1.0, |s| s.d);
        let pad = 0.03 * (d1 - d0).max(10.0);
        let (ylo, yhi) = (d0 - pad, d1 + pad);

        // --- time–space diagram
        let mut ch = ChartBuilder::on(&top)
            .caption(
                if sc.signals.is_empty() {
                    "Time–space diagram (no signals)"
                } else {
                    "Time–space diagram (signal state of the lead's movement at each stop line)"
                },
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .margin_right(80)
            .build_cartesian_2d(0.0..t_max, ylo..yhi)
            .map_err(|e| err(&e))?;
        ch.configure_mesh()
            .x_desc("time t (s)")
            .y_desc("position along route d (m)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| err(&e))?;
        let h = 0.006 * (yhi - ylo);
        crate::report::run_plots::draw_signal_bars(&mut ch, sc, t_max, h, path)?;
        ch.draw_series(LineSeries::new(
            sc.lead.iter().map(|s| (s.t, s.d)),
            LEAD.stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label("lead front bumper")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], LEAD.stroke_width(2)));
        let len = sc.lead_length_m;
        ch.draw_series(LineSeries::new(
            sc.lead.iter().map(|s| (s.t, s.d - len)),
            LEAD.mix(0.35).stroke_width(1),
        ))
        .map_err(|e| err(&e))?
        .label(format!("lead rear bumper (−{len} m)"))
        .legend(|(x, y)| {
            PathElement::new(vec![(x, y), (x + 24, y)], LEAD.mix(0.35).stroke_width(1))
        });
        // signal ids in the right margin, next to their stop lines
        for s in &sc.signals {
            let (x, y) = ch.backend_coord(&(t_max, s.stop_line_m));
            // backend_coord is in root pixels
            root.draw_text(
                &s.id,
                &("sans-serif", 15).into_font().color(&RGBColor(40, 40, 40)),
                (x + 8, y - 8),
            )
            .map_err(|e| err(&e))?;
        }
        ch.configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.92))
            .border_style(RGBColor(150, 150, 150))
            .label_font(("sans-serif", 16))
            .draw()
            .map_err(|e| err(&e))?;

        // --- speed profile
        let vmax = sc
            .lead
            .iter()
            .map(|s| s.v.max(sc.speed_limit_at(s.d)))
            .fold(1.0_f64, f64::max)
            * 1.08;
        let mut ch = ChartBuilder::on(&bottom)
            .caption("Speed profile", ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .margin_right(80)
            .build_cartesian_2d(0.0..t_max, 0.0..vmax)
            .map_err(|e| err(&e))?;
        ch.configure_mesh()
            .x_desc("time t (s)")
            .y_desc("speed v (m/s)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| err(&e))?;
        ch.draw_series(LineSeries::new(
            sc.lead.iter().map(|s| (s.t, sc.speed_limit_at(s.d))),
            ShapeStyle::from(&RGBColor(90, 90, 90)).stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label("speed limit at the lead's position")
        .legend(|(x, y)| {
            PathElement::new(
                vec![(x, y), (x + 24, y)],
                ShapeStyle::from(&RGBColor(90, 90, 90)).stroke_width(2),
            )
        });
        ch.draw_series(LineSeries::new(
            sc.lead.iter().map(|s| (s.t, s.v)),
            LEAD.stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label("lead speed")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], LEAD.stroke_width(2)));
        // crossing times of the stop lines
        let lead = &sc.lead;
        let marks: Vec<(f64, f64)> = sc
            .signals
            .iter()
            .filter_map(|s| {
                let k = lead.partition_point(|x| x.d < s.stop_line_m);
                lead.get(k).map(|x| (x.t, x.v))
            })
            .collect();
        if !marks.is_empty() {
            ch.draw_series(
                marks
                    .iter()
                    .map(|&(t, v)| Circle::new((t, v), 4, BLACK.filled())),
            )
            .map_err(|e| err(&e))?
            .label("stop-line crossing")
            .legend(|(x, y)| Circle::new((x + 12, y), 4, BLACK.filled()));
        }
        ch.configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(150, 150, 150))
            .label_font(("sans-serif", 16))
            .draw()
            .map_err(|e| err(&e))?;
        Ok(())
    })
}
