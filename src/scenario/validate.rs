//! Structural validation of a [`Scenario`]: everything a consumer relies on
//! without checking again. The realism audit ([`super::audit()`]) is separate:
//! a scenario can be valid and still fail the audit.
//!
//! Rules (each violation names the element and the field):
//!
//! - `lead.samples`: at least 2 rows; all numbers finite; `t_s` starts at 0
//!   (±1e-6 s), strictly increasing and evenly spaced (every step within
//!   1e-4 s of the first step, which is in (0, 1] s); `d_m` non-decreasing;
//!   `v_mps` ≥ 0.
//! - `lead.length_m` finite, in (0, 30] m.
//! - `signals[i]`: non-empty `id`; finite `stop_line_m`; stop lines
//!   non-decreasing along the route; `intervals` non-empty, each with finite
//!   `start_s < end_s`, ordered and non-overlapping, and contiguous (each
//!   interval starts where the previous one ends, ±1e-6 s) so the state is
//!   defined everywhere; together they cover `[0, duration]` of the trip.
//! - `speed_limit_mps` / `grade_rad`: `from_m` finite and strictly
//!   increasing; speed limits finite and > 0; grades finite with
//!   |grade| ≤ 0.3 rad.

use super::{RouteProfile, Scenario, ScenarioError};

const T_TOL: f64 = 1e-4;
const COVER_TOL: f64 = 1e-6;

fn finite(file: &str, element: &str, field: &str, x: f64) -> Result<(), ScenarioError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(ScenarioError::invalid(
            file,
            element,
            field,
            "a finite number",
            format!("{x}"),
        ))
    }
}

/// Validate a whole scenario; `file` names the source in errors.
pub fn scenario(sc: &Scenario, file: &str) -> Result<(), ScenarioError> {
    lead(sc, file)?;
    let len = sc.lead_length_m;
    if !(len.is_finite() && len > 0.0 && len <= 30.0) {
        return Err(ScenarioError::invalid(
            file,
            "lead",
            "length_m",
            "a vehicle length in (0, 30] m",
            format!("{len}"),
        ));
    }
    let duration = sc.duration_s();
    let mut prev_stop = f64::NEG_INFINITY;
    for (i, s) in sc.signals.iter().enumerate() {
        let el = format!("signals[{i}]");
        if s.id.trim().is_empty() {
            return Err(ScenarioError::invalid(
                file,
                el,
                "id",
                "a non-empty id",
                "\"\"",
            ));
        }
        finite(file, &el, "stop_line_m", s.stop_line_m)?;
        if s.stop_line_m < prev_stop {
            return Err(ScenarioError::invalid(
                file,
                el,
                "stop_line_m",
                format!("stop lines in route order (≥ {prev_stop})"),
                format!("{}", s.stop_line_m),
            ));
        }
        prev_stop = s.stop_line_m;
        if s.intervals.is_empty() {
            return Err(ScenarioError::invalid(
                file,
                el,
                "intervals",
                "at least one interval",
                "none",
            ));
        }
        for (j, iv) in s.intervals.iter().enumerate() {
            let el = format!("signals[{i}].intervals[{j}]");
            finite(file, &el, "start_s", iv.start_s)?;
            finite(file, &el, "end_s", iv.end_s)?;
            if iv.end_s <= iv.start_s {
                return Err(ScenarioError::invalid(
                    file,
                    el,
                    "end_s",
                    format!("> start_s ({})", iv.start_s),
                    format!("{}", iv.end_s),
                ));
            }
            if j > 0 {
                let prev = &s.intervals[j - 1];
                if iv.start_s < prev.end_s - COVER_TOL {
                    return Err(ScenarioError::invalid(
                        file,
                        el,
                        "start_s",
                        format!(
                            "intervals ordered and non-overlapping (≥ previous end_s {})",
                            prev.end_s
                        ),
                        format!("{}", iv.start_s),
                    ));
                }
                if iv.start_s > prev.end_s + COVER_TOL {
                    return Err(ScenarioError::invalid(
                        file,
                        el,
                        "start_s",
                        format!(
                            "contiguous intervals (= previous end_s {}; no gap of unknown state)",
                            prev.end_s
                        ),
                        format!("{}", iv.start_s),
                    ));
                }
            }
        }
        let (a, b) = s.coverage().unwrap_or((0.0, 0.0));
        if a > COVER_TOL || b < duration - COVER_TOL {
            return Err(ScenarioError::invalid(
                file,
                el,
                "intervals",
                format!("intervals covering the trip [0, {duration}] s"),
                format!("[{a}, {b}] s"),
            ));
        }
    }
    profile(file, "speed_limit_mps", &sc.speed_limit, |v| {
        (v.is_finite() && v > 0.0)
            .then_some(())
            .ok_or("a finite speed > 0 m/s")
    })?;
    profile(file, "grade_rad", &sc.grade, |v| {
        (v.is_finite() && v.abs() <= 0.3)
            .then_some(())
            .ok_or("a finite grade with |grade| ≤ 0.3 rad")
    })?;
    Ok(())
}

fn lead(sc: &Scenario, file: &str) -> Result<(), ScenarioError> {
    let s = &sc.lead;
    if s.len() < 2 {
        return Err(ScenarioError::invalid(
            file,
            "lead",
            "samples",
            "at least 2 samples",
            format!("{}", s.len()),
        ));
    }
    let dt = s[1].t - s[0].t;
    for (i, r) in s.iter().enumerate() {
        let el = format!("lead.samples[{i}]");
        finite(file, &el, "t_s", r.t)?;
        finite(file, &el, "d_m", r.d)?;
        finite(file, &el, "v_mps", r.v)?;
        finite(file, &el, "a_mps2", r.a)?;
        if r.v < 0.0 {
            return Err(ScenarioError::invalid(
                file,
                el,
                "v_mps",
                "a speed ≥ 0",
                format!("{}", r.v),
            ));
        }
        if i == 0 {
            if r.t.abs() > 1e-6 {
                return Err(ScenarioError::invalid(
                    file,
                    el,
                    "t_s",
                    "the first sample at t = 0",
                    format!("{}", r.t),
                ));
            }
            continue;
        }
        let p = &s[i - 1];
        if r.t <= p.t {
            return Err(ScenarioError::invalid(
                file,
                el,
                "t_s",
                format!("strictly increasing times (> {})", p.t),
                format!("{}", r.t),
            ));
        }
        if i == 1 && !(dt > 0.0 && dt <= 1.0) {
            return Err(ScenarioError::invalid(
                file,
                el,
                "t_s",
                "a time step in (0, 1] s",
                format!("step {dt}"),
            ));
        }
        if ((r.t - p.t) - dt).abs() > T_TOL {
            return Err(ScenarioError::invalid(
                file,
                el,
                "t_s",
                format!("evenly spaced times (step {dt} s, i.e. {})", p.t + dt),
                format!("{} (step {})", r.t, r.t - p.t),
            ));
        }
        if r.d < p.d {
            return Err(ScenarioError::invalid(
                file,
                el,
                "d_m",
                format!("non-decreasing positions (≥ {})", p.d),
                format!("{}", r.d),
            ));
        }
    }
    Ok(())
}

fn profile(
    file: &str,
    name: &str,
    p: &RouteProfile,
    check: impl Fn(f64) -> Result<(), &'static str>,
) -> Result<(), ScenarioError> {
    for (i, piece) in p.pieces.iter().enumerate() {
        let el = format!("{name}[{i}]");
        finite(file, &el, "from_m", piece.from_m)?;
        if i > 0 && piece.from_m <= p.pieces[i - 1].from_m {
            return Err(ScenarioError::invalid(
                file,
                el,
                "from_m",
                format!("strictly increasing (> {})", p.pieces[i - 1].from_m),
                format!("{}", piece.from_m),
            ));
        }
        if let Err(expected) = check(piece.value) {
            return Err(ScenarioError::invalid(
                file,
                el,
                "value",
                expected,
                format!("{}", piece.value),
            ));
        }
    }
    Ok(())
}
