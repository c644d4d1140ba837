//! Realism audit of a lead trajectory: is this a plausible human/automated
//! driver that obeys the signals? Thresholds are in [`AuditLimits`] and
//! documented in `docs/SCENARIO_FORMAT.md` ("Realism audit").
//!
//! Checks (with `dt` the sample step, `k` the sample index):
//!
//! 1. **monotone**: `d[k+1] ≥ d[k]` and `v[k] ≥ 0`.
//! 2. **kinematics**: `|d[k+1] − d[k] − dt·(v[k] + v[k+1])/2| ≤ position_tol_m`
//!    (catches teleports and route-distance errors) and
//!    `|v[k+1] − v[k] − dt·a[k]| ≤ speed_tol_mps` (the `a` column is the
//!    forward difference of speed).
//! 3. **acceleration**: `−max_decel_mps2 ≤ a[k] ≤ max_accel_mps2`.
//! 4. **chatter**: jerk `j[k] = (a[k+1] − a[k])/dt`; a reversal at `k` is
//!    `j[k]·j[k+1] < 0` with `|j[k]|, |j[k+1]| ≥ chatter_jerk_mps3`. The
//!    check fails when any window of 1 s holds more than
//!    `max_reversals_per_s` reversals (Krauss-style 0.1 s chatter reverses
//!    at nearly every step).
//! 5. **signals**: the lead crosses stop line `s` at the first sample `k`
//!    with `d[k] ≥ s` (the end of the step in which the front bumper passed
//!    the line, which matches SUMO's step semantics); the crossing is on red
//!    when the signal's state at `t[k]` (half-open intervals) is red, or
//!    yellow when `yellow_is_red`. Any red crossing fails the audit.
//!    Stop lines the lead does not reach are listed, not failed.
//! 6. **speed limit**: `v[k] ≤ (1 + speed_limit_tol)·v_max(d[k])`.

use super::{Scenario, SignalState};
use serde::Serialize;

/// Thresholds of the realism audit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AuditLimits {
    /// Largest acceleration, m/s².
    pub max_accel_mps2: f64,
    /// Largest deceleration (positive number), m/s².
    pub max_decel_mps2: f64,
    /// Jerk amplitude that makes a reversal count as chatter, m/s³.
    pub chatter_jerk_mps3: f64,
    /// Most chatter reversals allowed in any 1 s window.
    pub max_reversals_per_s: usize,
    /// Position-increment tolerance against the speed, m per step.
    pub position_tol_m: f64,
    /// Speed-increment tolerance against the acceleration column, m/s per step.
    pub speed_tol_mps: f64,
    /// Allowed relative excess over the speed limit.
    pub speed_limit_tol: f64,
    /// Count crossings on yellow as red.
    pub yellow_is_red: bool,
}

impl Default for AuditLimits {
    fn default() -> Self {
        Self {
            max_accel_mps2: 3.0,
            max_decel_mps2: 4.5,
            chatter_jerk_mps3: 5.0,
            max_reversals_per_s: 2,
            position_tol_m: 0.05,
            speed_tol_mps: 0.01,
            speed_limit_tol: 0.10,
            yellow_is_red: false,
        }
    }
}

/// Result of one audit check.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AuditCheck {
    /// Short name (`monotone`, `kinematics`, `acceleration`, `chatter`,
    /// `signals`, `speed-limit`).
    pub name: String,
    /// Whether the check passed.
    pub passed: bool,
    /// Human-readable detail (worst value and where).
    pub detail: String,
}

/// How the lead passed one signal.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    /// Signal id.
    pub signal: String,
    /// Stop line, m.
    pub stop_line_m: f64,
    /// Crossing time (first sample at or past the stop line), s; `None`
    /// when the lead does not reach it.
    pub time_s: Option<f64>,
    /// Speed at the crossing, m/s.
    pub speed_mps: Option<f64>,
    /// Signal state at the crossing.
    pub state: Option<SignalState>,
    /// Whether the lead stood still (v < 0.1 m/s) within 100 m before the line.
    pub stopped_before: bool,
}

/// Outcome of [`audit`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AuditReport {
    /// Scenario name.
    pub name: String,
    /// True when every check passed.
    pub passed: bool,
    /// Names and details of failed checks.
    pub failures: Vec<String>,
    /// All checks.
    pub checks: Vec<AuditCheck>,
    /// Signal crossings in route order.
    pub crossings: Vec<Crossing>,
    /// Trip duration, s.
    pub duration_s: f64,
    /// Distance, m.
    pub distance_m: f64,
    /// Number of signals.
    pub signals: usize,
    /// Number of stops.
    pub stops: usize,
    /// Mean speed, m/s.
    pub mean_speed_mps: f64,
    /// Top speed, m/s.
    pub max_speed_mps: f64,
    /// Most negative acceleration, m/s².
    pub min_accel_mps2: f64,
    /// Largest acceleration, m/s².
    pub max_accel_mps2: f64,
    /// Largest |jerk|, m/s³.
    pub max_abs_jerk_mps3: f64,
    /// RMS jerk, m/s³.
    pub rms_jerk_mps3: f64,
    /// Chatter reversals in the whole trip.
    pub chatter_events: usize,
    /// Crossings on red.
    pub red_crossings: usize,
    /// Crossings on yellow.
    pub yellow_crossings: usize,
    /// Limits used.
    pub limits: AuditLimits,
}

/// Run the realism audit. Never fails: a malformed trajectory shows up as
/// failed checks.
pub fn audit(sc: &Scenario, limits: &AuditLimits) -> AuditReport {
    let s = &sc.lead;
    let n = s.len();
    let dt = sc.dt_s().max(1e-9);
    let mut checks = Vec::new();

    // 1. monotone
    let mut worst_back = (0.0_f64, 0usize);
    let mut neg_v = None;
    for k in 0..n {
        if k + 1 < n {
            let back = s[k].d - s[k + 1].d;
            if back > worst_back.0 {
                worst_back = (back, k + 1);
            }
        }
        if s[k].v < 0.0 && neg_v.is_none() {
            neg_v = Some(k);
        }
    }
    let ok = worst_back.0 <= 0.0 && neg_v.is_none();
    checks.push(AuditCheck {
        name: "monotone".into(),
        passed: ok,
        detail: if ok {
            "positions non-decreasing, speeds ≥ 0".into()
        } else if let Some(k) = neg_v {
            format!("negative speed at t = {:.1} s", s[k].t)
        } else {
            format!(
                "moves back {:.3} m at t = {:.1} s",
                worst_back.0, s[worst_back.1].t
            )
        },
    });

    // 2. kinematics
    let (mut wp, mut kp, mut wv, mut kv) = (0.0_f64, 0usize, 0.0_f64, 0usize);
    for k in 0..n.saturating_sub(1) {
        let rp = (s[k + 1].d - s[k].d - dt * 0.5 * (s[k].v + s[k + 1].v)).abs();
        if rp > wp {
            wp = rp;
            kp = k;
        }
        let rv = (s[k + 1].v - s[k].v - dt * s[k].a).abs();
        if rv > wv {
            wv = rv;
            kv = k;
        }
    }
    let ok = wp <= limits.position_tol_m && wv <= limits.speed_tol_mps;
    checks.push(AuditCheck {
        name: "kinematics".into(),
        passed: ok,
        detail: format!(
            "max |Δd − v̄·dt| = {wp:.4} m (t = {:.1} s, limit {}), max |Δv − a·dt| = {wv:.4} m/s (t = {:.1} s, limit {})",
            s.get(kp).map_or(0.0, |x| x.t),
            limits.position_tol_m,
            s.get(kv).map_or(0.0, |x| x.t),
            limits.speed_tol_mps
        ),
    });

    // 3. acceleration
    let (mut amin, mut kmin, mut amax, mut kmax) = (0.0_f64, 0usize, 0.0_f64, 0usize);
    for (k, x) in s.iter().enumerate() {
        if x.a < amin {
            amin = x.a;
            kmin = k;
        }
        if x.a > amax {
            amax = x.a;
            kmax = k;
        }
    }
    let ok = amin >= -limits.max_decel_mps2 && amax <= limits.max_accel_mps2;
    checks.push(AuditCheck {
        name: "acceleration".into(),
        passed: ok,
        detail: format!(
            "a in [{amin:.2}, {amax:.2}] m/s² (at t = {:.1} s and {:.1} s), allowed [{:.2}, {:.2}]",
            s.get(kmin).map_or(0.0, |x| x.t),
            s.get(kmax).map_or(0.0, |x| x.t),
            -limits.max_decel_mps2,
            limits.max_accel_mps2
        ),
    });

    // 4. chatter
    let jerk: Vec<f64> = (0..n.saturating_sub(1))
        .map(|k| (s[k + 1].a - s[k].a) / dt)
        .collect();
    let jc = limits.chatter_jerk_mps3;
    let reversals: Vec<usize> = (0..jerk.len().saturating_sub(1))
        .filter(|&k| jerk[k] * jerk[k + 1] < 0.0 && jerk[k].abs() >= jc && jerk[k + 1].abs() >= jc)
        .collect();
    let win = (1.0 / dt).round().max(1.0) as usize;
    let (mut max_in_win, mut at) = (0usize, 0usize);
    let mut lo = 0;
    for hi in 0..reversals.len() {
        while reversals[hi] - reversals[lo] >= win {
            lo += 1;
        }
        if hi + 1 - lo > max_in_win {
            max_in_win = hi + 1 - lo;
            at = reversals[lo];
        }
    }
    let ok = max_in_win <= limits.max_reversals_per_s;
    checks.push(AuditCheck {
        name: "chatter".into(),
        passed: ok,
        detail: format!(
            "{} jerk reversals ≥ {jc} m/s³ in the trip; at most {max_in_win} in any 1 s{} (allowed {})",
            reversals.len(),
            if max_in_win > 0 {
                format!(" (from t = {:.1} s)", s[at].t)
            } else {
                String::new()
            },
            limits.max_reversals_per_s
        ),
    });
    let max_abs_jerk = jerk.iter().fold(0.0_f64, |m, j| m.max(j.abs()));
    let rms_jerk = if jerk.is_empty() {
        0.0
    } else {
        (jerk.iter().map(|j| j * j).sum::<f64>() / jerk.len() as f64).sqrt()
    };

    // 5. signals
    let mut crossings = Vec::new();
    let (mut reds, mut yellows) = (0, 0);
    let mut red_detail = Vec::new();
    for sig in &sc.signals {
        let k = s.partition_point(|x| x.d < sig.stop_line_m);
        let mut c = Crossing {
            signal: sig.id.clone(),
            stop_line_m: sig.stop_line_m,
            time_s: None,
            speed_mps: None,
            state: None,
            stopped_before: false,
        };
        if k < n {
            let st = sig.state_at(s[k].t);
            c.time_s = Some(s[k].t);
            c.speed_mps = Some(s[k].v);
            c.state = Some(st);
            c.stopped_before = s[..k]
                .iter()
                .any(|x| x.v < 0.1 && x.d > sig.stop_line_m - 100.0);
            let red = st == SignalState::Red || (limits.yellow_is_red && st == SignalState::Yellow);
            if st == SignalState::Yellow {
                yellows += 1;
            }
            if red {
                reds += 1;
                red_detail.push(format!(
                    "{} at t = {:.1} s ({})",
                    sig.id,
                    s[k].t,
                    st.as_str()
                ));
            }
        }
        crossings.push(c);
    }
    let reached = crossings.iter().filter(|c| c.time_s.is_some()).count();
    checks.push(AuditCheck {
        name: "signals".into(),
        passed: reds == 0,
        detail: if reds == 0 {
            format!(
                "{reached} of {} stop lines crossed, none on red ({yellows} on yellow{})",
                crossings.len(),
                if limits.yellow_is_red {
                    ", counted as red"
                } else {
                    ""
                }
            )
        } else {
            format!("crosses on red: {}", red_detail.join(", "))
        },
    });

    // 6. speed limit
    let (mut worst, mut kw) = (f64::NEG_INFINITY, 0usize);
    for (k, x) in s.iter().enumerate() {
        let r = x.v / sc.speed_limit_at(x.d) - 1.0;
        if r > worst {
            worst = r;
            kw = k;
        }
    }
    let ok = worst <= limits.speed_limit_tol;
    checks.push(AuditCheck {
        name: "speed-limit".into(),
        passed: ok,
        detail: if n == 0 {
            "no samples".into()
        } else {
            format!(
                "top speed relative to the limit {:+.1} % at t = {:.1} s (allowed +{:.0} %)",
                100.0 * worst,
                s[kw].t,
                100.0 * limits.speed_limit_tol
            )
        },
    });

    let failures: Vec<String> = checks
        .iter()
        .filter(|c| !c.passed)
        .map(|c| format!("{}: {}", c.name, c.detail))
        .collect();
    let duration = sc.duration_s();
    AuditReport {
        name: sc.name.clone(),
        passed: failures.is_empty(),
        failures,
        checks,
        crossings,
        duration_s: duration,
        distance_m: sc.distance_m(),
        signals: sc.signals.len(),
        stops: sc.stops(),
        mean_speed_mps: if duration > 0.0 {
            sc.distance_m() / duration
        } else {
            0.0
        },
        max_speed_mps: s.iter().fold(0.0_f64, |m, x| m.max(x.v)),
        min_accel_mps2: amin,
        max_accel_mps2: amax,
        max_abs_jerk_mps3: max_abs_jerk,
        rms_jerk_mps3: rms_jerk,
        chatter_events: reversals.len(),
        red_crossings: reds,
        yellow_crossings: yellows,
        limits: *limits,
    }
}
