//! Figures of a co-simulation: the time–space diagram of the corridor and
//! energy against penetration.

use super::run::CosimResult;
use crate::report::{init_fonts, PlotError};
use plotters::prelude::*;
use std::collections::HashMap;
use std::path::Path;

/// Offsets (m) of the edges the reference vehicle `reference` drove, along
/// its route: the route axis of the time–space diagram.
pub fn route_axis(res: &CosimResult, reference: &str) -> HashMap<u32, f64> {
    let mut axis = HashMap::new();
    let Some(tr) = res.vehicles.get(reference) else {
        return axis;
    };
    let odo0 = tr
        .samples
        .first()
        .map_or(0.0, |s| s.odo_m - s.lane_pos_m as f64);
    for s in tr.samples.iter().filter(|s| s.edge != super::run::NO_EDGE) {
        axis.entry(s.edge)
            .or_insert(s.odo_m - s.lane_pos_m as f64 - odo0);
    }
    axis
}

/// The time–space diagram: every vehicle on the reference vehicle's route
/// (grey), the controlled cars highlighted.
pub fn time_space(
    res: &CosimResult,
    reference: &str,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    init_fonts();
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    let axis = route_axis(res, reference);
    let dt = res.dt_s;
    // polylines of each vehicle while on the axis
    let mut lines: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    let (mut y_max, mut t_lo, mut t_hi) = (1.0f64, f64::INFINITY, f64::NEG_INFINITY);
    for tr in res.vehicles.values() {
        let ctl = res.controlled.contains_key(&tr.id);
        let mut cur: Vec<(f64, f64)> = Vec::new();
        for (k, s) in tr.samples.iter().enumerate() {
            if s.edge == super::run::NO_EDGE {
                continue;
            }
            let t = tr.depart_s + k as f64 * dt;
            match axis.get(&s.edge) {
                Some(off) => {
                    let y = off + s.lane_pos_m as f64;
                    y_max = y_max.max(y);
                    t_lo = t_lo.min(t);
                    t_hi = t_hi.max(t);
                    cur.push((t, y));
                }
                None => {
                    if cur.len() > 1 {
                        lines.push((ctl, std::mem::take(&mut cur)));
                    }
                    cur.clear();
                }
            }
        }
        if cur.len() > 1 {
            lines.push((ctl, cur));
        }
    }
    if !t_lo.is_finite() {
        t_lo = res.begin_s;
        t_hi = res.end_s.max(t_lo + 1.0);
    }
    crate::report::render_png(path, (1400, 800), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut ch = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(t_lo..t_hi, 0.0..y_max * 1.02)
            .map_err(|e| err(&e))?;
        ch.configure_mesh()
            .x_desc("simulation time (s)")
            .y_desc(format!("position along the route of {reference} (m)"))
            .axis_desc_style(("sans-serif", 16))
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| err(&e))?;
        let grey = RGBColor(150, 150, 150);
        let orange = RGBColor(220, 90, 0);
        let mut first = (true, true);
        for (ctl, pts) in lines.iter().filter(|l| !l.0) {
            let s = ch
                .draw_series(LineSeries::new(pts.iter().copied(), grey.stroke_width(1)))
                .map_err(|e| err(&e))?;
            if first.0 && !ctl {
                s.label("SUMO-driven vehicle").legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(2))
                });
                first.0 = false;
            }
        }
        for (_, pts) in lines.iter().filter(|l| l.0) {
            let s = ch
                .draw_series(LineSeries::new(pts.iter().copied(), orange.stroke_width(3)))
                .map_err(|e| err(&e))?;
            if first.1 {
                s.label("ecodrive-controlled car").legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], orange.stroke_width(3))
                });
                first.1 = false;
            }
        }
        ch.configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(|e| err(&e))?;
        Ok(())
    })
}

/// One row of the penetration study (means over seeds).
#[derive(Debug, Clone, serde::Serialize)]
pub struct PenetrationRow {
    /// Share of controlled vehicles.
    pub penetration: f64,
    /// Seeds averaged.
    pub seeds: usize,
    /// Controlled cars (mean per seed).
    pub controlled: f64,
    /// Fleet Wh/km (each vehicle over the stretch it drove in both runs).
    pub fleet_wh_per_km: f64,
    /// The same vehicles and stretches with SUMO driving everybody, Wh/km.
    pub fleet_baseline_wh_per_km: f64,
    /// Controlled cars' Wh/km (NaN at 0 %).
    pub controlled_wh_per_km: f64,
    /// Uncontrolled vehicles' Wh/km (NaN at 100 %).
    pub uncontrolled_wh_per_km: f64,
    /// Mean travel time (vehicles arrived in this run and the baseline), s.
    pub travel_time_mean_s: f64,
    /// The same vehicles' mean travel time in the baseline, s.
    pub baseline_travel_time_mean_s: f64,
    /// Mean stops per vehicle.
    pub stops_mean: f64,
    /// Arrived vehicles.
    pub arrived: f64,
    /// Collisions (sum over seeds).
    pub collisions: usize,
    /// Red crossings by controlled cars (sum over seeds).
    pub red_crossings: usize,
    /// Teleports (sum over seeds).
    pub teleports: usize,
}

/// Energy and travel time against penetration.
pub fn penetration_figure(rows: &[PenetrationRow], path: &Path) -> Result<(), PlotError> {
    init_fonts();
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    crate::report::render_png(path, (1300, 560), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (l, r) = root.split_horizontally(720);
        let vals = rows
            .iter()
            .flat_map(|r| {
                [
                    r.fleet_wh_per_km,
                    r.fleet_baseline_wh_per_km,
                    r.controlled_wh_per_km,
                    r.uncontrolled_wh_per_km,
                ]
            })
            .filter(|v| v.is_finite());
        let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        let (lo, hi) = if lo.is_finite() {
            (lo * 0.9, hi * 1.08)
        } else {
            (0.0, 1.0)
        };
        let mut ch = ChartBuilder::on(&l)
            .caption("Energy against CAV penetration", ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(65)
            .build_cartesian_2d(-0.02..1.02, lo..hi)
            .map_err(|e| err(&e))?;
        ch.configure_mesh()
            .x_desc("share of vehicles controlled by ecodrive")
            .y_desc("battery energy (Wh/km)")
            .axis_desc_style(("sans-serif", 15))
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| err(&e))?;
        type Get = fn(&PenetrationRow) -> f64;
        let base: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (r.penetration, r.fleet_baseline_wh_per_km))
            .filter(|p| p.1.is_finite())
            .collect();
        let grey = RGBColor(120, 120, 120);
        ch.draw_series(DashedLineSeries::new(base, 8, 5, grey.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label("fleet, SUMO driving every vehicle (same stretches)")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(2))
            });
        let series: [(&str, RGBColor, Get); 3] = [
            ("fleet", BLACK, |r| r.fleet_wh_per_km),
            ("controlled cars", RGBColor(220, 90, 0), |r| {
                r.controlled_wh_per_km
            }),
            ("SUMO-driven vehicles", RGBColor(20, 60, 200), |r| {
                r.uncontrolled_wh_per_km
            }),
        ];
        for (name, color, get) in series {
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .map(|r| (r.penetration, get(r)))
                .filter(|p| p.1.is_finite())
                .collect();
            ch.draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                .map_err(|e| err(&e))?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            ch.draw_series(pts.iter().map(|p| Circle::new(*p, 4, color.filled())))
                .map_err(|e| err(&e))?;
        }
        ch.configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| err(&e))?;
        let tt: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (r.penetration, r.travel_time_mean_s))
            .filter(|p| p.1.is_finite())
            .collect();
        let tt_base: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (r.penetration, r.baseline_travel_time_mean_s))
            .filter(|p| p.1.is_finite())
            .collect();
        let (a, b) = tt
            .iter()
            .chain(tt_base.iter())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        let (a, b) = if a.is_finite() {
            (a * 0.95, b * 1.05)
        } else {
            (0.0, 1.0)
        };
        let mut ch = ChartBuilder::on(&r)
            .caption("Mean travel time", ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.02..1.02, a..b)
            .map_err(|e| err(&e))?;
        ch.configure_mesh()
            .x_desc("share controlled")
            .y_desc("travel time (s)")
            .axis_desc_style(("sans-serif", 15))
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| err(&e))?;
        ch.draw_series(DashedLineSeries::new(tt_base, 8, 5, grey.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label("SUMO driving every vehicle")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(2))
            });
        ch.draw_series(LineSeries::new(tt.clone(), BLACK.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label("co-simulation")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2))
            });
        ch.draw_series(tt.iter().map(|p| Circle::new(*p, 4, BLACK.filled())))
            .map_err(|e| err(&e))?;
        ch.configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| err(&e))?;
        Ok(())
    })
}
