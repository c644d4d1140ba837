//! Signal windows (SPEC §5): which green window the car aims for at each
//! intersection inside the horizon, as position bounds of the OCP.
//!
//! A *window* is a maximal interval in which the light is passable for
//! planning (green; yellow too if `yellow_is_red` is false). Choosing window
//! `[g, r)` of the stop line at `s` means: the ego's front stays at or
//! behind `s − STOP_MARGIN_M` (or, for a car already there, within
//! `HOLD_ROOM_M` of where its current speed takes it in one step, and never
//! past `s`) at every sample `t_k < g + dt` (so the crossing happens after
//! `g`), and is past `s` at every sample `t_k ≥ r` (the crossing is
//! complete by `r`). Choosing "later" keeps the front behind `s` over the
//! whole horizon. Each intersection in reach gets its windows; the
//! candidates are their consistent combinations (crossings in route order)
//! that survive a kinematic screen.

use crate::scenario::{Road, SignalState};

/// Distance the planned stopping point keeps behind a stop line, m. The
/// planned front never rides the line itself, so that round-off in the
/// solver and the plant cannot put it a micrometre past the line on red.
pub const STOP_MARGIN_M: f64 = 0.2;

/// Room, m, that a hold row keeps ahead of the first planned position
/// `d_1 = d_0 + dt·v_0`, which the initial state fixes. With the bound at
/// the car's position (a car standing at its hold line) the row on `d_1`
/// has no interior, or is violated by the round-off of `dt·v_0` (1e-12 m),
/// whatever the plan: the interior-point multipliers then diverge
/// (docs/CONTROLLER.md, tuning log). The row lets the car 1 µm beyond where its current speed takes it in one
/// step (a standing car creeps at most a micrometre per update), and the
/// hold never passes the stop line itself.
pub const HOLD_ROOM_M: f64 = 1e-6;

/// A passable interval of one signal, absolute times, s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Opening time, s.
    pub start_s: f64,
    /// Closing time, s (∞ if open beyond the recorded timeline).
    pub end_s: f64,
}

/// The choice made at one intersection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Choice {
    /// Cross in this window.
    Cross(Window),
    /// Stay behind the stop line over the whole horizon.
    Later,
}

/// One candidate: a choice per relevant intersection, and the bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// (signal index, stop line m, choice) per relevant intersection.
    pub choices: Vec<(usize, f64, Choice)>,
    /// Upper position bounds at k = 0..n (None: no bound), m.
    pub upper: Vec<Option<f64>>,
    /// Lower position bounds at k = 0..n, m.
    pub lower: Vec<Option<f64>>,
}

impl Candidate {
    /// A short label, e.g. `S3@42.0s|S4:later`.
    pub fn label(&self, road: &Road) -> String {
        if self.choices.is_empty() {
            return "no signal".into();
        }
        self.choices
            .iter()
            .map(|(i, _, c)| match c {
                Choice::Cross(w) => format!("{}@{:.0}s", road.signals[*i].id, w.start_s),
                Choice::Later => format!("{}:later", road.signals[*i].id),
            })
            .collect::<Vec<_>>()
            .join("|")
    }
}

/// Passable windows of signal `i` overlapping `[t0, t1]`.
pub fn windows(road: &Road, i: usize, t0: f64, t1: f64, yellow_is_red: bool) -> Vec<Window> {
    let passable = |s: SignalState| match s {
        SignalState::Green => true,
        SignalState::Yellow => !yellow_is_red,
        _ => false,
    };
    let mut out: Vec<Window> = Vec::new();
    let ivs = &road.signals[i].intervals;
    for (j, iv) in ivs.iter().enumerate() {
        if !passable(iv.state) {
            continue;
        }
        // Open-ended if it is the last interval of the timeline.
        let end = if j + 1 == ivs.len() {
            f64::INFINITY
        } else {
            iv.end_s
        };
        if end < t0 || iv.start_s > t1 {
            continue;
        }
        match out.last_mut() {
            Some(w) if (w.end_s - iv.start_s).abs() < 1e-9 => w.end_s = end,
            _ => out.push(Window {
                start_s: iv.start_s,
                end_s: end,
            }),
        }
    }
    // Before the timeline starts, treat the first state as holding.
    out
}

/// Kinematic data for screening.
#[derive(Debug, Clone, Copy)]
pub struct Kinematics {
    /// Ego front position now, m.
    pub d0: f64,
    /// Ego speed now, m/s.
    pub v0: f64,
    /// Deceleration bound (positive), m/s².
    pub decel: f64,
    /// Acceleration bound, m/s².
    pub accel: f64,
    /// Speed limit, m/s.
    pub v_max: f64,
}

impl Kinematics {
    /// Furthest reachable position after `t` s (full acceleration to v_max).
    pub fn d_far(&self, t: f64) -> f64 {
        let t_acc = ((self.v_max - self.v0) / self.accel).max(0.0);
        if t <= t_acc {
            self.d0 + self.v0 * t + 0.5 * self.accel * t * t
        } else {
            self.d0 + self.v0 * t_acc + 0.5 * self.accel * t_acc * t_acc + self.v_max * (t - t_acc)
        }
    }
    /// Nearest position after `t` s (full braking to a stop).
    pub fn d_near(&self, t: f64) -> f64 {
        let t_stop = self.v0 / self.decel;
        let tt = t.min(t_stop);
        self.d0 + self.v0 * tt - 0.5 * self.decel * tt * tt
    }
}

/// Build the candidates at time `t0_s` for an `n`-step horizon of `dt_s`.
/// `lead_rear` is the predicted lead rear bumper (k = 0..n) and `gap_hard`
/// the hard minimum gap, used to screen out crossings the lead blocks.
#[allow(clippy::too_many_arguments)]
pub fn candidates(
    road: &Road,
    t0_s: f64,
    n: usize,
    dt_s: f64,
    kin: &Kinematics,
    lead_rear: &[f64],
    gap_hard: f64,
    yellow_is_red: bool,
) -> Vec<Candidate> {
    let horizon = n as f64 * dt_s;
    let t_end = t0_s + horizon;
    let reach = kin.d_far(horizon);
    // Intersections ahead within reach, in route order.
    let mut relevant: Vec<(usize, f64)> = road
        .signals
        .iter()
        .enumerate()
        .filter(|(_, s)| s.stop_line_m > kin.d0 && s.stop_line_m <= reach)
        .map(|(i, s)| (i, s.stop_line_m))
        .collect();
    relevant.sort_by(|a, b| a.1.total_cmp(&b.1));
    // Choices per intersection.
    let per: Vec<Vec<Choice>> = relevant
        .iter()
        .map(|&(i, _)| {
            let mut c: Vec<Choice> = windows(road, i, t0_s, t_end, yellow_is_red)
                .into_iter()
                .map(Choice::Cross)
                .collect();
            c.push(Choice::Later);
            c
        })
        .collect();
    // Cartesian product, keeping route order of the crossing times.
    let mut combos: Vec<Vec<Choice>> = vec![vec![]];
    for choices in &per {
        let mut next = Vec::new();
        for combo in &combos {
            for &c in choices {
                // Once an intersection is "later", every further one is too;
                // a further crossing cannot close before the previous opens.
                let ok = match (combo.last(), c) {
                    (Some(Choice::Later), Choice::Cross(_)) => false,
                    (Some(Choice::Cross(p)), Choice::Cross(w)) => w.end_s > p.start_s,
                    _ => true,
                };
                if ok {
                    let mut v = combo.clone();
                    v.push(c);
                    next.push(v);
                }
            }
        }
        combos = next;
    }
    let times: Vec<f64> = (0..=n).map(|k| t0_s + k as f64 * dt_s).collect();
    let mut out = Vec::new();
    'combo: for combo in combos {
        let mut upper = vec![None::<f64>; n + 1];
        let mut lower = vec![None::<f64>; n + 1];
        let mut choices = Vec::new();
        for (&(i, s), &c) in relevant.iter().zip(&combo) {
            choices.push((i, s, c));
            let (open, close) = match c {
                Choice::Cross(w) => (w.start_s, w.end_s),
                Choice::Later => (f64::INFINITY, f64::INFINITY),
            };
            // Screen: stay behind s until `open` must be possible ...
            // never past the line itself: a car that cannot stop before
            // it keeps an infeasible row (and fails), as it should
            let d1 = kin.d0 + dt_s * kin.v0.max(0.0);
            let hold = (s - STOP_MARGIN_M).max((d1 + HOLD_ROOM_M).min(s));
            // The rows below bound the samples k ≥ 1 with t_k < open + dt;
            // the screen checks the last of them (none when the window is
            // already open at t0: the car may cross in the first step).
            let k_last = (((open - t0_s) / dt_s + 1.0 - 1e-9).ceil() - 1.0).min(n as f64);
            if k_last >= 1.0 && kin.d_near(k_last * dt_s) > hold + 1e-6 {
                continue 'combo;
            }
            // ... and being past s by `close` must be possible, also behind the lead.
            // The rows below demand d_k ≥ s from the first sample with
            // t_k ≥ close − dt; check exactly those samples.
            if close <= t_end {
                for (k, &t) in times.iter().enumerate().skip(1) {
                    if t >= close - dt_s - 1e-9
                        && (kin.d_far(t - t0_s) < s
                            || lead_rear.get(k).is_some_and(|&r| r - gap_hard < s))
                    {
                        continue 'combo;
                    }
                }
            }
            for (k, &t) in times.iter().enumerate().skip(1) {
                if t < open + dt_s - 1e-9 {
                    upper[k] = Some(upper[k].map_or(hold, |u: f64| u.min(hold)));
                }
                if t >= close - dt_s - 1e-9 {
                    lower[k] = Some(lower[k].map_or(s, |l: f64| l.max(s)));
                }
            }
        }
        out.push(Candidate {
            choices,
            upper,
            lower,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{Signal, SignalInterval};

    fn road(stop_line_m: f64, green_from_s: f64) -> Road {
        let iv = |start_s, end_s, state| SignalInterval {
            start_s,
            end_s,
            state,
        };
        Road {
            signals: vec![Signal {
                id: "J:0".into(),
                stop_line_m,
                intervals: vec![
                    iv(0.0, green_from_s, SignalState::Red),
                    iv(green_from_s, green_from_s + 40.0, SignalState::Green),
                    iv(
                        green_from_s + 40.0,
                        green_from_s + 43.0,
                        SignalState::Yellow,
                    ),
                ],
            }],
            ..Road::default()
        }
    }

    fn kin(d0: f64, v0: f64) -> Kinematics {
        Kinematics {
            d0,
            v0,
            decel: 3.0,
            accel: 2.0,
            v_max: 14.0,
        }
    }

    fn crosses(c: &[Candidate]) -> bool {
        c.iter()
            .any(|c| matches!(c.choices.as_slice(), [(_, _, Choice::Cross(_))]))
    }

    #[test]
    fn a_window_opening_at_the_update_is_kept_for_a_car_at_its_stop_margin() {
        // The car is at the stop margin, too fast to stop, as its light
        // turns green: it may cross in the first step, which no row bounds.
        let (n, dt) = (150, 0.1);
        let r = road(100.0, 45.0);
        let k = kin(100.0 - STOP_MARGIN_M, 13.6);
        let far = vec![1e6; n + 1];
        let c = candidates(&r, 45.0, n, dt, &k, &far, 0.5, true);
        assert!(crosses(&c), "{c:?}");
        let cross = c.iter().find(|c| crosses(std::slice::from_ref(c))).unwrap();
        assert!(cross.upper.iter().all(Option::is_none), "{:?}", cross.upper);
        // One step before the green the same car cannot hold behind the
        // line at the sample of the switch: no candidate.
        let early = candidates(&r, 44.9, n, dt, &k, &far, 0.5, true);
        assert!(!crosses(&early), "{early:?}");
    }

    #[test]
    fn the_screen_checks_the_last_sample_the_hold_rows_bound() {
        // Green at t0 + 2 s: the rows bound k = 1..=20; a car that braking
        // fully is exactly at the line at k = 20, still rolling at 1 m/s,
        // keeps the window (it crosses in the step after the switch).
        let (n, dt) = (150, 0.1);
        let r = road(100.0, 12.0);
        let v0 = 7.0;
        let d0 = 100.0 - STOP_MARGIN_M - (v0 * 2.0 - 0.5 * 3.0 * 4.0);
        let far = vec![1e6; n + 1];
        let c = candidates(&r, 10.0, n, dt, &kin(d0, v0), &far, 0.5, true);
        let cross = c.iter().find(|c| crosses(std::slice::from_ref(c))).unwrap();
        let bounded: Vec<usize> = (0..=n).filter(|&k| cross.upper[k].is_some()).collect();
        assert_eq!(bounded, (1..=20).collect::<Vec<_>>());
        // a little faster and it cannot: the window is screened out
        let c = candidates(&r, 10.0, n, dt, &kin(d0, v0 + 0.3), &far, 0.5, true);
        assert!(!crosses(&c));
    }
}
