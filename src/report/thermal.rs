//! The battery-temperature study's table and figure (`ecodrive thermal`).

#[cfg(feature = "figures")]
use super::{init_fonts, PlotError};
use crate::study::thermal::ThermalRow;
#[cfg(feature = "figures")]
use plotters::prelude::*;
use std::fmt::Write as _;
#[cfg(feature = "figures")]
use std::path::Path;

#[cfg(feature = "figures")]
const COLOURS: [RGBColor; 8] = [
    RGBColor(200, 60, 20),
    RGBColor(20, 60, 200),
    RGBColor(0, 140, 60),
    RGBColor(150, 40, 160),
    RGBColor(220, 140, 0),
    RGBColor(0, 150, 170),
    RGBColor(110, 110, 110),
    RGBColor(160, 100, 40),
];

/// Three panels against ambient temperature: Wh/km (ego solid, lead
/// dashed), regenerated share of the braking energy (same), and R_SOC.
#[cfg(feature = "figures")]
pub fn thermal_figure(rows: &[ThermalRow], path: &Path) -> Result<(), PlotError> {
    init_fonts();
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    crate::report::render_png(path, (1800, 640), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (title, body) = root.split_vertically(40);
        title
        .draw_text(
            "Battery temperature study: ego MPC (solid) and lead 1:1 rule (dashed), pack soaked at the ambient",
            &("sans-serif", 20).into_font().color(&BLACK),
            (20, 10),
        )
        .map_err(|e| err(&e))?;
        let panels = body.split_evenly((1, 3));
        let mut names: Vec<String> = Vec::new();
        for r in rows {
            if !names.contains(&r.scenario) {
                names.push(r.scenario.clone());
            }
        }
        let t_lo = rows
            .iter()
            .map(|r| r.ambient_c)
            .fold(f64::INFINITY, f64::min)
            - 3.0;
        let t_hi = rows
            .iter()
            .map(|r| r.ambient_c)
            .fold(f64::NEG_INFINITY, f64::max)
            + 3.0;
        type Get = fn(&ThermalRow) -> f64;
        let specs: [(&str, &str, Get, Option<Get>); 3] = [
            (
                "Energy from the cells per km (terminal + I²R)",
                "Wh/km",
                |r| r.ego_chemical_wh_per_km,
                Some(|r| r.lead_chemical_wh_per_km),
            ),
            (
                "Regenerated share of the braking energy",
                "%",
                |r| r.ego_regen_pct,
                Some(|r| r.lead_regen_pct),
            ),
            ("R_SOC of the ego over its lead", "%", |r| r.r_soc_pct, None),
        ];
        for (pi, (panel, (caption, unit, ego, lead))) in panels.iter().zip(specs).enumerate() {
            let vals: Vec<f64> = rows
                .iter()
                .flat_map(|r| std::iter::once(ego(r)).chain(lead.map(|l| l(r))))
                .filter(|v| v.is_finite())
                .collect();
            let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let pad = ((hi - lo) * 0.08).max(1.0);
            let mut ch = ChartBuilder::on(panel)
                .caption(caption, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(45)
                .y_label_area_size(60)
                .build_cartesian_2d(t_lo..t_hi, (lo - pad)..(hi + pad))
                .map_err(|e| err(&e))?;
            ch.configure_mesh()
                .x_desc("ambient temperature (°C)")
                .y_desc(unit)
                .axis_desc_style(("sans-serif", 15))
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(|e| err(&e))?;
            for (i, name) in names.iter().enumerate() {
                let c = COLOURS[i % COLOURS.len()];
                let pts = |f: Get| -> Vec<(f64, f64)> {
                    rows.iter()
                        .filter(|r| &r.scenario == name)
                        .map(|r| (r.ambient_c, f(r)))
                        .filter(|p| p.1.is_finite())
                        .collect()
                };
                let e = pts(ego);
                ch.draw_series(LineSeries::new(e.clone(), c.stroke_width(2)))
                    .map_err(|er| err(&er))?
                    .label(name.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                    });
                ch.draw_series(e.iter().map(|&p| Circle::new(p, 4, c.filled())))
                    .map_err(|er| err(&er))?;
                if let Some(l) = lead {
                    let lp = pts(l);
                    for w in lp.windows(2) {
                        // dashed: short segments along each leg
                        let (a, b) = (w[0], w[1]);
                        for k in 0..10 {
                            let s0 = k as f64 / 10.0;
                            let s1 = s0 + 0.05;
                            let p = |s: f64| (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1));
                            ch.draw_series(std::iter::once(PathElement::new(
                                vec![p(s0), p(s1)],
                                c.stroke_width(2),
                            )))
                            .map_err(|er| err(&er))?;
                        }
                    }
                    ch.draw_series(lp.iter().map(|&p| TriangleMarker::new(p, 4, c.filled())))
                        .map_err(|er| err(&er))?;
                }
            }
            if pi != 1 {
                // one legend (same colours in every panel), where the middle
                // panel has room
                continue;
            }
            ch.configure_series_labels()
                .position(SeriesLabelPosition::LowerRight)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(150, 150, 150))
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(|e| err(&e))?;
        }
        Ok(())
    })
}

/// Markdown table of the rows.
pub fn markdown(rows: &[ThermalRow]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "| scenario | ambient °C | R_b mΩ | charge limit kW | lead Wh/km | ego Wh/km | lead Wh/km from cells | ego Wh/km from cells | saving % | R_SOC % | regen lead % | regen ego % | ego mean braking m/s² | ΔT ego K | ΔT lead K | heat ego Wh | steps at charge limit lead / ego | violations | fallbacks |");
    let _ = writeln!(
        md,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for r in rows {
        let _ = writeln!(
            md,
            "| {} | {:.0} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.2} | {:.2} | {:.1} | {} | {:.2} | {:.2} | {:.2} | {:.1} | {} / {} | {} | {} |",
            r.scenario, r.ambient_c, 1e3 * r.r_b_ohm, r.charge_limit_kw, r.lead_wh_per_km,
            r.ego_wh_per_km, r.lead_chemical_wh_per_km, r.ego_chemical_wh_per_km, r.segment_saving_pct, r.r_soc_pct, r.lead_regen_pct,
            if r.ego_regen_pct.is_finite() { format!("{:.1}", r.ego_regen_pct) } else { "— (no braking)".into() },
            r.ego_mean_braking_mps2, r.ego_temp_rise_k, r.lead_temp_rise_k, r.ego_heat_wh,
            r.lead_charge_limited_steps, r.ego_charge_limited_steps, r.violations, r.fallbacks
        );
    }
    md
}
