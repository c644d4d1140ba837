//! Figures of a closed-loop run: time–space diagram, states, powertrain,
//! and both motors' efficiency maps with the operating points.

use super::motor_maps::draw_efficiency_map;
use super::{init_fonts, PlotError};
use crate::models::Plant;
use crate::scenario::{Scenario, SignalState};
use crate::sim::SimResult;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Colour of the ego vehicle in every figure.
pub const EGO: RGBColor = RGBColor(200, 60, 20);
/// Colour of the lead vehicle in every figure.
pub const LEAD: RGBColor = RGBColor(20, 60, 200);

/// Colour of a signal state.
pub fn signal_color(s: SignalState) -> RGBColor {
    match s {
        SignalState::Green => RGBColor(0, 160, 60),
        SignalState::Yellow => RGBColor(240, 180, 0),
        SignalState::Red => RGBColor(210, 30, 30),
    }
}

/// One line of a panel: label, colour, dashed?, points.
pub struct Line {
    /// Legend label.
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Dashed line.
    pub dashed: bool,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
}

fn line(label: &str, color: RGBColor, dashed: bool, points: Vec<(f64, f64)>) -> Line {
    Line {
        label: label.into(),
        color,
        dashed,
        points,
    }
}

/// Draw a panel of lines over time on `area`.
pub fn line_panel(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    path: &Path,
    title: &str,
    y_desc: &str,
    t_max: f64,
    lines: &[Line],
) -> Result<(), PlotError> {
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for l in lines {
        for &(_, y) in &l.points {
            if y.is_finite() {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    let pad = 0.06 * (hi - lo).max(1e-6);
    let mut ch = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(35)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_max, (lo - pad)..(hi + pad))
        .map_err(|e| err(&e))?;
    ch.configure_mesh()
        .x_desc("time t (s)")
        .y_desc(y_desc)
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| err(&e))?;
    for l in lines {
        let c = l.color;
        let anno = if l.dashed {
            ch.draw_series(DashedLineSeries::new(
                l.points.iter().copied(),
                6,
                4,
                c.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
        } else {
            ch.draw_series(LineSeries::new(l.points.iter().copied(), c.stroke_width(2)))
                .map_err(|e| err(&e))?
        };
        anno.label(l.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    ch.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(150, 150, 150))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(|e| err(&e))?;
    Ok(())
}

/// Draw each signal's green/yellow/red intervals as bars of half-height
/// `h` (m) at its stop line, up to `t_max` (s), with one legend entry per
/// state (none when the scenario has no signals).
pub fn draw_signal_bars(
    ch: &mut ChartContext<'_, BitMapBackend<'_>, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    sc: &Scenario,
    t_max: f64,
    h: f64,
    path: &Path,
) -> Result<(), PlotError> {
    for state in [SignalState::Green, SignalState::Yellow, SignalState::Red] {
        let c = signal_color(state);
        let bars = sc.signals.iter().flat_map(|s| {
            s.intervals
                .iter()
                .filter(move |iv| iv.state == state && iv.end_s > 0.0 && iv.start_s < t_max)
                .map(move |iv| {
                    Rectangle::new(
                        [
                            (iv.start_s.max(0.0), s.stop_line_m - h),
                            (iv.end_s.min(t_max), s.stop_line_m + h),
                        ],
                        c.filled(),
                    )
                })
        });
        let a = ch.draw_series(bars).map_err(|e| PlotError::new(path, e))?;
        if !sc.signals.is_empty() {
            a.label(format!("signal {}", state.as_str()))
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 20, y + 5)], c.filled()));
        }
    }
    Ok(())
}

fn time_space(sc: &Scenario, res: &SimResult, path: &Path) -> Result<(), PlotError> {
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    crate::report::render_png(path, (1400, 800), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let t_max = res.steps.last().map_or(1.0, |s| s.t_s).max(1.0);
        let lo = res
            .steps
            .iter()
            .map(|s| s.ego_d_m)
            .fold(f64::INFINITY, f64::min);
        let hi = res
            .steps
            .iter()
            .map(|s| s.lead_d_m)
            .fold(f64::NEG_INFINITY, f64::max);
        let pad = 0.02 * (hi - lo).max(10.0);
        let mut ch = ChartBuilder::on(&root)
            .caption(
                format!(
                    "{}: time–space diagram (ego MPC vs lead; signal state at each stop line)",
                    sc.name
                ),
                ("sans-serif", 22),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..t_max, (lo - pad)..(hi + pad))
            .map_err(|e| err(&e))?;
        ch.configure_mesh()
            .x_desc("time t (s)")
            .y_desc("position along route d (m)")
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| err(&e))?;
        let h = 0.005 * (hi - lo + 2.0 * pad);
        draw_signal_bars(&mut ch, sc, t_max, h, path)?;
        ch.draw_series(LineSeries::new(
            res.steps.iter().map(|s| (s.t_s, s.lead_rear_m)),
            LEAD.stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label("lead rear bumper")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], LEAD.stroke_width(2)));
        ch.draw_series(LineSeries::new(
            res.steps.iter().map(|s| (s.t_s, s.ego_d_m)),
            EGO.stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label("ego front bumper (MPC)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], EGO.stroke_width(2)));
        ch.configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(150, 150, 150))
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(|e| err(&e))?;
        Ok(())
    })
}

fn states(sc: &Scenario, res: &SimResult, path: &Path) -> Result<(), PlotError> {
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    crate::report::render_png(path, (1400, 1300), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (title, body) = root.split_vertically(40);
        title
            .draw_text(
                &format!("{}: states, ego (MPC) vs lead", sc.name),
                &("sans-serif", 22).into_font().color(&BLACK),
                (20, 10),
            )
            .map_err(|e| err(&e))?;
        let panels = body.split_evenly((4, 1));
        let t_max = res.steps.last().map_or(1.0, |s| s.t_s).max(1.0);
        let st = &res.steps;
        let p = |f: &dyn Fn(&crate::sim::StepRecord) -> f64| {
            st.iter().map(|s| (s.t_s, f(s))).collect::<Vec<_>>()
        };
        line_panel(
            &panels[0],
            path,
            "speed",
            "v (m/s)",
            t_max,
            &[
                line("lead", LEAD, false, p(&|s| s.lead_v_mps)),
                line("ego", EGO, false, p(&|s| s.ego_v_mps)),
            ],
        )?;
        line_panel(
            &panels[1],
            path,
            "bumper gap lead rear − ego front",
            "gap (m)",
            t_max,
            &[line("gap", EGO, false, p(&|s| s.gap_m))],
        )?;
        line_panel(
            &panels[2],
            path,
            "acceleration",
            "a (m/s²)",
            t_max,
            &[
                line("lead", LEAD, false, p(&|s| s.lead_a_mps2)),
                line("ego", EGO, false, p(&|s| s.ego_a_mps2)),
            ],
        )?;
        // Lead SOC from its rule-based baseline is in the summary; show the ego's.
        line_panel(
            &panels[3],
            path,
            "battery state of charge",
            "SOC (-)",
            t_max,
            &[line("ego", EGO, false, p(&|s| s.ego_soc))],
        )?;
        Ok(())
    })
}

fn powertrain(sc: &Scenario, res: &SimResult, path: &Path) -> Result<(), PlotError> {
    let err = |e: &dyn std::fmt::Display| PlotError::new(path, e);
    crate::report::render_png(path, (1400, 1100), |root| {
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (title, body) = root.split_vertically(40);
        title
            .draw_text(
                &format!("{}: ego powertrain", sc.name),
                &("sans-serif", 22).into_font().color(&BLACK),
                (20, 10),
            )
            .map_err(|e| err(&e))?;
        let panels = body.split_evenly((3, 1));
        let t_max = res.steps.last().map_or(1.0, |s| s.t_s).max(1.0);
        let st = &res.steps;
        let p = |f: &dyn Fn(&crate::sim::StepRecord) -> f64| {
            st.iter().map(|s| (s.t_s, f(s))).collect::<Vec<_>>()
        };
        let front = RGBColor(120, 40, 160);
        let rear = RGBColor(0, 140, 140);
        line_panel(
            &panels[0],
            path,
            "motor torques (applied = re-split on the plant maps; planned = OCP split)",
            "T (N·m)",
            t_max,
            &[
                line("front applied", front, false, p(&|s| s.t_front_nm)),
                line("rear applied", rear, false, p(&|s| s.t_rear_nm)),
                line(
                    "front planned",
                    front.mix(0.6).to_rgba().into_rgb(),
                    true,
                    p(&|s| s.t_front_plan_nm),
                ),
                line("rear planned", rear, true, p(&|s| s.t_rear_plan_nm)),
            ],
        )?;
        line_panel(
            &panels[1],
            path,
            "friction brake force",
            "F_b (kN)",
            t_max,
            &[line(
                "brake",
                RGBColor(90, 90, 90),
                false,
                p(&|s| s.brake_n / 1000.0),
            )],
        )?;
        line_panel(
            &panels[2],
            path,
            "battery power (positive = discharge)",
            "P_bat (kW)",
            t_max,
            &[line("battery", EGO, false, p(&|s| s.p_bat_w / 1000.0))],
        )?;
        Ok(())
    })
}

trait IntoRgb {
    fn into_rgb(self) -> RGBColor;
}
impl IntoRgb for RGBAColor {
    fn into_rgb(self) -> RGBColor {
        RGBColor(self.0, self.1, self.2)
    }
}

/// Draw every figure of a run into `dir`: `time_space.png`, `states.png`,
/// `powertrain.png`, `motor_front.png`, `motor_rear.png`.
pub fn draw_all(
    plant: &Plant,
    sc: &Scenario,
    res: &SimResult,
    dir: &Path,
) -> Result<(), PlotError> {
    init_fonts();
    time_space(sc, res, &dir.join("time_space.png"))?;
    states(sc, res, &dir.join("states.png"))?;
    powertrain(sc, res, &dir.join("powertrain.png"))?;
    let d = &plant.drivetrain;
    let w_reach = res
        .steps
        .iter()
        .map(|s| d.omega(s.ego_v_mps))
        .fold(0.0, f64::max);
    let mut applied_f = Vec::new();
    let mut applied_r = Vec::new();
    let mut rule_f = Vec::new();
    let mut rule_r = Vec::new();
    for s in res.steps.iter().step_by(2) {
        let w = d.omega(s.ego_v_mps);
        let total = s.t_front_nm + s.t_rear_nm;
        if total.abs() < 1e-6 && s.brake_n > 0.0 {
            continue;
        }
        applied_f.push((w, s.t_front_nm));
        applied_r.push((w, s.t_rear_nm));
        let r = d.rule_split(s.ego_v_mps, total * d.ratio_per_m);
        rule_f.push((w, r.t_front_nm));
        rule_r.push((w, r.t_rear_nm));
    }
    let white = RGBColor(255, 255, 255);
    let black = RGBColor(0, 0, 0);
    for (axle, m, app, rule) in [
        ("front", &d.front, &applied_f, &rule_f),
        ("rear", &d.rear, &applied_r, &rule_r),
    ] {
        let title = format!("{}: {axle} motor {} — operating points", sc.name, m.name);
        draw_efficiency_map(
            m,
            &title,
            w_reach,
            &[
                ("1:1 rule on the same total torque", white, rule),
                ("co-optimized split (applied)", black, app),
            ],
            &dir.join(format!("motor_{axle}.png")),
        )?;
    }
    Ok(())
}
