//! Predictors of the vehicle ahead over the controller's horizon, from
//! what a connected car could know at an update.
//!
//! Positions are on the controlled car's own route axis (its odometer, m):
//! the lead's rear bumper is the controlled car's front plus the bumper
//! gap SUMO reports. The oracle's prediction comes from a look-ahead of
//! SUMO itself ([`crate::cosim::run`]); the others are computed here.

use crate::mpc::prediction::Prediction;
use crate::scenario::{Signal, SignalState};
use serde::Serialize;

/// Which predictor the controlled cars use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PredictorKind {
    /// SUMO simulates one horizon ahead from a saved state (the controlled
    /// cars following their current plans), the lead is recorded, the
    /// state restored: the ideal prediction inside a live run.
    Oracle,
    /// The lead keeps its current speed.
    ConstantSpeed,
    /// The lead keeps its current acceleration (never reversing).
    ConstantAccel,
    /// The lead follows a car-following law (IDM) behind its own leader
    /// (at that leader's current speed) and stops for signals that will
    /// not be green when it gets there.
    Model,
}

impl PredictorKind {
    /// Name as on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Oracle => "oracle",
            Self::ConstantSpeed => "constant-speed",
            Self::ConstantAccel => "constant-accel",
            Self::Model => "model",
        }
    }
}

/// The lead as measured at an update.
#[derive(Debug, Clone)]
pub struct LeadNow {
    /// Rear bumper on the controlled car's axis, m.
    pub rear_m: f64,
    /// Speed, m/s.
    pub v_mps: f64,
    /// Acceleration over SUMO's last step, m/s².
    pub a_mps2: f64,
    /// Length, m.
    pub length_m: f64,
    /// Speed allowed for the lead on its lane, m/s.
    pub v_allowed_mps: f64,
    /// The lead's own leader: (bumper gap m, speed m/s).
    pub own_leader: Option<(f64, f64)>,
    /// Signals ahead of the lead on its route (stop lines on the
    /// controlled car's axis, in absolute time).
    pub signals: Vec<Signal>,
}

/// Constant speed over `n` steps of `dt_s` from time index 0.
pub fn constant_speed(lead: &LeadNow, n: usize, dt_s: f64) -> Prediction {
    let v = lead.v_mps.max(0.0);
    Prediction {
        rear_m: (0..=n).map(|k| lead.rear_m + v * k as f64 * dt_s).collect(),
        v_mps: vec![v; n + 1],
        a_mps2: vec![0.0; n + 1],
    }
}

/// Constant acceleration (explicit Euler as in the OCP; the speed stops
/// at zero and at 1.2 times the lead's allowed speed).
pub fn constant_accel(lead: &LeadNow, n: usize, dt_s: f64) -> Prediction {
    let v_cap = (1.2 * lead.v_allowed_mps).max(lead.v_mps);
    let (mut d, mut v) = (lead.rear_m, lead.v_mps.max(0.0));
    let mut p = Prediction {
        rear_m: Vec::with_capacity(n + 1),
        v_mps: Vec::with_capacity(n + 1),
        a_mps2: Vec::with_capacity(n + 1),
    };
    for _ in 0..=n {
        let v1 = (v + lead.a_mps2 * dt_s).clamp(0.0, v_cap);
        p.rear_m.push(d);
        p.v_mps.push(v);
        p.a_mps2.push((v1 - v) / dt_s);
        d += dt_s * v;
        v = v1;
    }
    p
}

/// IDM parameters of the model predictor (SUMO's default passenger car:
/// accel 2.6 m/s², decel 4.5 m/s², minGap 2.5 m, tau 1 s).
#[derive(Debug, Clone, Copy)]
pub struct IdmParams {
    /// Maximum acceleration, m/s².
    pub a: f64,
    /// Comfortable deceleration, m/s².
    pub b: f64,
    /// Standstill gap, m.
    pub s0: f64,
    /// Time headway, s.
    pub t: f64,
}

impl Default for IdmParams {
    fn default() -> Self {
        Self {
            a: 2.6,
            b: 4.5,
            s0: 2.5,
            t: 1.0,
        }
    }
}

fn idm(p: &IdmParams, v: f64, v0: f64, gap: f64, v_lead: f64) -> f64 {
    let s_star = p.s0 + (v * p.t + v * (v - v_lead) / (2.0 * (p.a * p.b).sqrt())).max(0.0);
    p.a * (1.0 - (v / v0.max(0.1)).powi(4) - (s_star / gap.max(0.1)).powi(2))
}

/// Car-following model through known signal windows: the vehicle whose
/// front is at `front0_m` (speed `v0_mps`, desired speed `v_des_mps`)
/// follows IDM behind `own_leader` (bumper gap, speed; held constant) and
/// treats a stop line whose signal is not green when it would reach it as
/// a stopped vehicle, if it can still stop there at `p.b`. Returns the
/// front positions, speeds and accelerations, k = 0..n.
#[allow(clippy::too_many_arguments)]
pub fn model_trajectory(
    p: &IdmParams,
    front0_m: f64,
    v0_mps: f64,
    v_des_mps: f64,
    own_leader: Option<(f64, f64)>,
    signals: &[Signal],
    t0_s: f64,
    n: usize,
    dt_s: f64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (mut d, mut v) = (front0_m, v0_mps.max(0.0));
    let mut leader = own_leader.map(|(g, vl)| (front0_m + g, vl));
    let (mut ds, mut vs, mut accs) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..=n {
        let t = t0_s + k as f64 * dt_s;
        let mut a = match leader {
            Some((rear, vl)) => idm(p, v, v_des_mps, rear - d, vl),
            None => idm(p, v, v_des_mps, 1e6, v_des_mps),
        };
        for s in signals {
            let dist = s.stop_line_m - d;
            if dist <= 0.0 || dist > 300.0 {
                continue;
            }
            // the state when the car would arrive at its current speed
            let eta = if v > 0.1 { dist / v } else { 0.0 };
            let st = s.state_at(t + eta.min(60.0));
            if st != SignalState::Green && v * v / (2.0 * p.b) <= dist + 0.5 {
                a = a.min(idm(p, v, v_des_mps, dist + p.s0 * 0.4, 0.0));
            }
        }
        let a = a.clamp(-9.0, p.a);
        let v1 = (v + a * dt_s).max(0.0);
        ds.push(d);
        vs.push(v);
        accs.push((v1 - v) / dt_s);
        d += dt_s * v;
        v = v1;
        if let Some((rear, vl)) = leader.as_mut() {
            *rear += dt_s * *vl;
        }
    }
    (ds, vs, accs)
}

/// The model predictor of the lead.
pub fn model(lead: &LeadNow, t0_s: f64, n: usize, dt_s: f64) -> Prediction {
    let p = IdmParams::default();
    let front0 = lead.rear_m + lead.length_m;
    let (d, v, a) = model_trajectory(
        &p,
        front0,
        lead.v_mps,
        lead.v_allowed_mps.max(1.0),
        lead.own_leader,
        &lead.signals,
        t0_s,
        n,
        dt_s,
    );
    Prediction {
        rear_m: d.iter().map(|x| x - lead.length_m).collect(),
        v_mps: v,
        a_mps2: a,
    }
}

/// The prediction used when no vehicle is ahead within the look-ahead: a
/// virtual lead `offset_m` ahead of the controlled car that drives the
/// model trajectory of a free car starting from the controlled car's own
/// state (desired speed `v_des_mps`, stopping for the signals ahead). It
/// keeps the controller's far-gap band satisfiable without pulling the car
/// through a red light.
#[allow(clippy::too_many_arguments)]
pub fn free_road(
    d0_m: f64,
    v0_mps: f64,
    v_des_mps: f64,
    offset_m: f64,
    signals: &[Signal],
    t0_s: f64,
    n: usize,
    dt_s: f64,
) -> Prediction {
    let p = IdmParams::default();
    let (d, v, a) = model_trajectory(&p, d0_m, v0_mps, v_des_mps, None, signals, t0_s, n, dt_s);
    Prediction {
        rear_m: d.iter().map(|x| x + offset_m).collect(),
        v_mps: v,
        a_mps2: a,
    }
}

/// The lead the controller follows: at each step the nearer of the
/// predicted vehicle ahead and the virtual free-road lead
/// ([`free_road`] from the controlled car's own state).
///
/// A vehicle far ahead (beyond the controller's far-gap band `d_max`, up to
/// the 250 m look-ahead), or one that will have crossed a stop line the
/// controlled car must wait at, is not something to close up to: the far
/// band would pull the car towards it (through a red if need be), and the
/// gap slacks of hundreds of metres scale the OCP so badly that its solves
/// run out of iterations. Where the vehicle ahead is nearer than the
/// virtual lead, it is followed unchanged. Positions, speeds and
/// accelerations are taken together from the same source at each step.
pub fn nearer_of(lead: &Prediction, virtual_lead: &Prediction) -> Prediction {
    let n = lead.rear_m.len().min(virtual_lead.rear_m.len());
    let mut p = Prediction {
        rear_m: Vec::with_capacity(n),
        v_mps: Vec::with_capacity(n),
        a_mps2: Vec::with_capacity(n),
    };
    for k in 0..n {
        let src = if lead.rear_m[k] <= virtual_lead.rear_m[k] {
            lead
        } else {
            virtual_lead
        };
        p.rear_m.push(src.rear_m[k]);
        p.v_mps.push(src.v_mps[k]);
        p.a_mps2.push(src.a_mps2[k]);
    }
    p
}

/// A lead's prediction that stops where its rear is `rear_limit_m` (m, in
/// the follower's frame): from the first step that would pass it, the lead
/// stands there. A controlled lead whose plan crosses a stop line that is
/// not green now and whose switch to green is only predicted (an actuated
/// light) may be stopped there by SUMO at any moment; the car behind plans
/// as if it stops.
///
/// A limit behind the lead's present rear holds it where it is.
pub fn stopped_at(pred: &mut Prediction, rear_limit_m: f64) {
    let Some(&r0) = pred.rear_m.first() else {
        return;
    };
    let limit = rear_limit_m.max(r0);
    let Some(k0) = pred.rear_m.iter().position(|&r| r > limit) else {
        return;
    };
    for k in k0..pred.rear_m.len() {
        pred.rear_m[k] = limit;
        pred.v_mps[k] = 0.0;
        if let Some(a) = pred.a_mps2.get_mut(k) {
            *a = 0.0;
        }
    }
}

/// Root-mean-square difference of two position series over their common
/// length, m (NaN when empty).
pub fn rmse(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    if n == 0 {
        return f64::NAN;
    }
    (a.iter()
        .zip(b)
        .take(n)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        / n as f64)
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::SignalInterval;

    #[test]
    fn a_lead_stopped_at_its_line_stands_there_from_the_first_step_past_it() {
        let mut p = Prediction {
            rear_m: vec![10.0, 12.0, 14.0, 16.0, 18.0],
            v_mps: vec![2.0; 5],
            a_mps2: vec![0.0; 5],
        };
        let untouched = p.clone();
        stopped_at(&mut p, 20.0);
        assert_eq!(p, untouched, "never past the line: unchanged");
        stopped_at(&mut p, 15.0);
        assert_eq!(p.rear_m, vec![10.0, 12.0, 14.0, 15.0, 15.0]);
        assert_eq!(p.v_mps, vec![2.0, 2.0, 2.0, 0.0, 0.0]);
        // a limit behind its rear: it stands where it is
        let mut q = untouched.clone();
        stopped_at(&mut q, 5.0);
        assert_eq!(q.rear_m, vec![10.0; 5]);
        assert_eq!(q.v_mps[1..], [0.0; 4]);
    }

    fn lead(v: f64, a: f64) -> LeadNow {
        LeadNow {
            rear_m: 30.0,
            v_mps: v,
            a_mps2: a,
            length_m: 5.0,
            v_allowed_mps: 13.9,
            own_leader: None,
            signals: vec![],
        }
    }

    #[test]
    fn constant_predictors_kinematics() {
        let p = constant_speed(&lead(10.0, 0.0), 150, 0.1);
        assert!((p.rear_m[150] - (30.0 + 150.0)).abs() < 1e-9);
        // braking at 2 m/s² from 10 m/s stops after 5 s and stays stopped
        let p = constant_accel(&lead(10.0, -2.0), 150, 0.1);
        assert_eq!(p.v_mps[150], 0.0);
        let stop = p.rear_m[150] - 30.0;
        // Euler: sum of v_k·dt for v_k = 10 − 0.2k, k = 0..49 = 25.5 m
        assert!((stop - 25.5).abs() < 1e-6, "{stop}");
        assert!(p.rear_m.windows(2).all(|w| w[1] >= w[0]));
    }

    #[test]
    fn a_lead_beyond_the_virtual_lead_is_not_followed() {
        // the virtual lead of a car at 0 m, 10 m/s, stopping for a red at
        // 100 m: 64 m ahead of its own free trajectory
        let red = Signal {
            id: "J:0".into(),
            stop_line_m: 100.0,
            intervals: vec![SignalInterval {
                start_s: 0.0,
                end_s: 100.0,
                state: SignalState::Red,
            }],
        };
        let virt = free_road(0.0, 10.0, 13.9, 64.0, &[red], 0.0, 150, 0.1);
        // a lead 200 m ahead at 15 m/s (it crossed before the red)
        let mut far = lead(15.0, 0.0);
        far.rear_m = 200.0;
        let p = nearer_of(&constant_speed(&far, 150, 0.1), &virt);
        assert_eq!(p.rear_m, virt.rear_m);
        assert_eq!(p.v_mps, virt.v_mps);
        // the car can stay within the far-gap band (80 m) of what it
        // follows while it waits at the line
        assert!(p.rear_m[150] - 100.0 < 80.0, "{}", p.rear_m[150]);
        // a lead 30 m ahead, slower than the virtual one, is followed
        // until the virtual lead, stopping for the red, is nearer
        let near = constant_speed(&lead(8.0, 0.0), 150, 0.1);
        let p = nearer_of(&near, &virt);
        assert_eq!(p.rear_m[..20], near.rear_m[..20]);
        assert_eq!(p.v_mps[..20], near.v_mps[..20]);
        for k in 0..=150 {
            assert_eq!(p.rear_m[k], near.rear_m[k].min(virt.rear_m[k]));
        }
        assert!(p.rear_m.windows(2).all(|w| w[1] >= w[0] - 1e-12));
    }

    #[test]
    fn model_stops_at_a_red_line_and_goes_on_green() {
        let red_then_green = Signal {
            id: "J:0".into(),
            stop_line_m: 120.0,
            intervals: vec![
                SignalInterval {
                    start_s: 0.0,
                    end_s: 30.0,
                    state: SignalState::Red,
                },
                SignalInterval {
                    start_s: 30.0,
                    end_s: 100.0,
                    state: SignalState::Green,
                },
            ],
        };
        let mut l = lead(10.0, 0.0);
        l.signals = vec![red_then_green.clone()];
        let p = model(&l, 0.0, 250, 0.1);
        let front: Vec<f64> = p.rear_m.iter().map(|r| r + 5.0).collect();
        // never past the line before the green at t = 30 s (k = 300 > n):
        assert!(
            front.iter().all(|&f| f <= 120.0 + 1e-6),
            "max {:?}",
            front.iter().cloned().fold(0.0, f64::max)
        );
        assert!(p.v_mps[250] < 0.5, "stopped at the line: {}", p.v_mps[250]);
        // with the green from t = 5 s it drives through
        let mut g = red_then_green;
        g.intervals[0].end_s = 5.0;
        g.intervals[1].start_s = 5.0;
        l.signals = vec![g];
        let p = model(&l, 0.0, 250, 0.1);
        assert!(p.rear_m[250] + 5.0 > 150.0);
    }
}
